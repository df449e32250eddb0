#include "io/growth_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <ostream>
#include <sstream>

#include "core/errors.hpp"
#include "io/parse_helpers.hpp"
#include "io/problem_parser.hpp"
#include "io/runner.hpp"
#include "io/vtu_writer.hpp"

namespace pum {

using nlohmann::json;
using namespace parse;

namespace {

inline constexpr Named<DirectionCriterion> criteria[] = {
    {"max_hoop_stress", DirectionCriterion::max_hoop_stress},
    {"max_energy_release_rate", DirectionCriterion::max_energy_release_rate},
    {"local_symmetry", DirectionCriterion::local_symmetry}};

inline constexpr Named<StepRule> step_rules[] = {{"explicit", StepRule::explicit_step},
                                                 {"predictor_corrector", StepRule::predictor_corrector}};

/// Keys of the growth section that only say when to stop: a restart may change them.
constexpr const char* stop_keys[] = {"steps", "max_length", "k_threshold", "reuse"};

std::string step_name(Index step) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "step_%04lld", static_cast<long long>(step));
  return buffer;
}

std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.12g", v);
  return buffer;
}

json state_json(const GrowthState& s) {
  json cracks = json::array();
  for (const auto& c : s.cracks) cracks.push_back(ring_json(c));
  return {{"step", s.step}, {"cracks", cracks}, {"cycles", s.cycles}, {"lead", s.lead},
          {"lead_increment", s.lead_increment}, {"lead_rate", s.lead_rate}};
}

GrowthState parse_state(const json& j, const std::string& path) {
  try {
    GrowthState s;
    s.step = j.at("step").get<Index>();
    for (const json& c : j.at("cracks")) {
      std::vector<Vec2> points;
      for (const json& p : c) points.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
      s.cracks.push_back(std::move(points));
    }
    s.cycles = j.at("cycles").get<double>();
    s.lead = j.at("lead").get<Index>();
    s.lead_increment = j.at("lead_increment").get<double>();
    s.lead_rate = j.at("lead_rate").get<double>();
    return s;
  } catch (const json::exception& e) {
    throw InputError("--restart", "\"" + path + "\" is not a growth state: " + e.what());
  }
}

/// The problem document without the keys a restart may change.
json comparable(json doc) {
  if (doc.is_object() && doc.contains("growth") && doc["growth"].is_object())
    for (const char* key : stop_keys) doc["growth"].erase(key);
  return doc;
}

/// The problem.json of an earlier run parsed again, so that keys added since it was written compare
/// as their defaults (a run written before `growth.step_rule` existed restarts as "explicit").
json resolved_run_json(const json& stored, const std::string& path) {
  try {
    return {{"problem", to_json(parse_problem(stored.at("problem")))}, {"growth", growth_json(parse_growth(stored.at("growth")))}};
  } catch (const InputError& e) {
    throw InputError("--restart", "\"" + path + "\" is not the problem of a growth run: " + e.what());
  } catch (const json::exception& e) {
    throw InputError("--restart", "\"" + path + "\" is not the problem of a growth run: " + e.what());
  }
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

/// Rows of a CSV file written by an earlier run whose first field (the step) is below `step`, in
/// the columns of `header`: a column the earlier run did not write (a file of an older pum) is
/// left empty, one this run does not write is dropped.
std::vector<std::string> rows_before(const std::string& file, Index step, const std::string& header) {
  std::vector<std::string> rows;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> stored = fields(line), wanted = fields(header);
  std::vector<std::ptrdiff_t> from(wanted.size());
  for (std::size_t c = 0; c < wanted.size(); ++c) {
    const auto at = std::find(stored.begin(), stored.end(), wanted[c]);
    from[c] = at == stored.end() ? -1 : at - stored.begin();
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    long long at = 0;
    try {
      at = std::stoll(line.substr(0, line.find(',')));
    } catch (const std::exception&) {
      throw InputError("--restart", "\"" + file + "\" is not a file of pum grow (a row starts with \"" +
                                        line.substr(0, 20) + "\", not a step)");
    }
    if (at >= step) continue;
    const std::vector<std::string> values = fields(line);
    std::string row;
    for (std::size_t c = 0; c < wanted.size(); ++c) {
      if (c > 0) row += ',';
      if (from[c] >= 0 && static_cast<std::size_t>(from[c]) < values.size()) row += values[static_cast<std::size_t>(from[c])];
    }
    rows.push_back(row);
  }
  return rows;
}

std::string joined(const std::string& header, const std::vector<std::string>& rows) {
  std::string out = header + "\n";
  for (const std::string& r : rows) out += r + "\n";
  return out;
}

constexpr const char* path_header = "step,crack,end,x,y,a,K_I,K_II,theta_deg,K_eq,da,cycles,dofs,seconds";
constexpr const char* cost_stages[] = {"setup",     "pu_eval", "assembly", "nitsche_beta",    "dependencies",
                                       "solve",     "condition", "post",     "stress_intensity"};

std::string cost_header() {
  std::string h = "step,dofs,solves";
  for (const char* s : cost_stages) h += std::string(",") + s;
  return h + ",total";
}

}  // namespace

GrowthSpec parse_growth(const json& value) {
  if (!value.is_object()) throw InputError("growth", "expected an object {\"da\": ..., ...}" + got(value));
  const Section s(value, "growth");
  s.check_keys({{"criterion", {}}, {"da", {}}, {"paris", {}}, {"steps", {}}, {"max_length", {}},
                {"k_threshold", {}}, {"reference_path", {}}, {"straight_angle", {}}, {"reuse", {}},
                {"symmetry_iterations", {}}, {"step_rule", {}}, {"corrector_iterations", {}}});
  GrowthSpec g;
  g.criterion = s.kind("criterion", criteria, g.criterion);
  const json* da = s.get("da");
  if (!da) throw InputError("growth.da", "missing: the crack extension per step (length units, > 0)");
  g.da = read_positive(*da, s.path("da"));
  if (const json* v = s.get("paris")) {
    if (!v->is_object()) throw InputError(s.path("paris"), "expected {\"C\": ..., \"m\": ...}" + got(*v));
    const Section p(*v, s.path("paris"));
    p.check_keys({{"C", {}}, {"m", {}}});
    for (const char* key : {"C", "m"})
      if (!p.get(key)) throw InputError(p.path(key), "missing: Paris' law da/dN = C·ΔK^m needs C > 0 and m > 0");
    g.paris = ParisLaw{read_positive(*p.get("C"), p.path("C")), read_positive(*p.get("m"), p.path("m"))};
  }
  if (const json* v = s.get("steps")) g.max_steps = read_index(*v, s.path("steps"), 0, 100'000);
  if (const json* v = s.get("max_length")) g.max_length = read_positive(*v, s.path("max_length"));
  if (const json* v = s.get("k_threshold"))
    g.k_threshold = read_number(*v, s.path("k_threshold"), ">= 0", [](double k) { return k >= 0.0; });
  if (const json* v = s.get("reuse")) g.reuse = read_bool(*v, s.path("reuse"));
  if (const json* v = s.get("symmetry_iterations")) {
    if (g.criterion != DirectionCriterion::local_symmetry)
      throw InputError(s.path("symmetry_iterations"), "only with criterion \"local_symmetry\"");
    g.symmetry_iterations = read_index(*v, s.path("symmetry_iterations"), 1, 10);
  }
  g.step_rule = s.kind("step_rule", step_rules, g.step_rule);
  if (g.step_rule == StepRule::predictor_corrector && g.criterion == DirectionCriterion::local_symmetry)
    throw InputError(s.path("step_rule"), "\"predictor_corrector\" only with criterion \"max_hoop_stress\" or "
                                          "\"max_energy_release_rate\" (local_symmetry has its own inner solves)");
  if (const json* v = s.get("corrector_iterations")) {
    if (g.step_rule != StepRule::predictor_corrector)
      throw InputError(s.path("corrector_iterations"), "only with step_rule \"predictor_corrector\"");
    g.corrector_iterations = read_index(*v, s.path("corrector_iterations"), 1, 10);
  }
  if (const json* v = s.get("straight_angle"))
    g.straight_angle = read_number(*v, s.path("straight_angle"), "in [0, 10] (degrees)",
                                   [](double a) { return a >= 0.0 && a <= 10.0; }) * std::numbers::pi / 180.0;
  if (const json* v = s.get("reference_path")) {
    if (!v->is_array() || v->size() < 2)
      throw InputError(s.path("reference_path"), "expected a list of >= 2 points [[x, y], ...]" + got(*v));
    for (std::size_t k = 0; k < v->size(); ++k)
      g.reference_path.push_back(read_point((*v)[k], s.path("reference_path") + "." + std::to_string(k)));
  }
  return g;
}

json growth_json(const GrowthSpec& g) {
  json j = {{"criterion", name_in(criteria, g.criterion)}, {"da", g.da}, {"steps", g.max_steps},
            {"k_threshold", g.k_threshold}, {"straight_angle", g.straight_angle * 180.0 / std::numbers::pi}, {"reuse", g.reuse}};
  if (g.paris) j["paris"] = {{"C", g.paris->c}, {"m", g.paris->m}};
  if (g.criterion == DirectionCriterion::local_symmetry) j["symmetry_iterations"] = g.symmetry_iterations;
  j["step_rule"] = name_in(step_rules, g.step_rule);
  if (g.step_rule == StepRule::predictor_corrector) j["corrector_iterations"] = g.corrector_iterations;
  if (std::isfinite(g.max_length)) j["max_length"] = g.max_length;
  if (!g.reference_path.empty()) j["reference_path"] = ring_json(g.reference_path);
  return j;
}

json resolved_problem_json(const json& file) {
  json j = to_json(parse_problem(file));
  if (file.is_object() && file.contains("growth")) j["growth"] = growth_json(parse_growth(file.at("growth")));
  return j;
}

GrowthProblem parse_growth_problem(const json& file) {
  if (!file.is_object() || !file.contains("growth"))
    throw InputError("growth", "missing: pum grow needs a problem with a \"growth\" section (docs/problem-format.md)");
  json problem = file;
  problem.erase("growth");
  GrowthProblem p{parse_problem(problem), parse_growth(file.at("growth")), problem};
  if (p.problem.pde.kind != PdeKind::elasticity)
    throw InputError("pde.kind", "crack growth needs \"elasticity\" (K_I and K_II at the tips), got \"" +
                                     std::string(spec_name(p.problem.pde.kind)) + "\"");
  if (p.problem.cracks.empty()) throw InputError("cracks", "crack growth needs a crack");
  if (!p.problem.output.stress_intensity.enabled)
    throw InputError("output.stress_intensity", "crack growth needs the stress intensity factors: remove false");
  return p;
}

std::vector<std::string> growth_output_files() {
  return {"path.csv", "costs.csv", "path.png", "k_history.png", "growth.pvd", "growth.json", "problem.json"};
}

GrowthOutcome run_growth(const GrowthProblem& p, const std::string& out_dir, std::ostream& progress,
                         std::optional<Index> restart_step, std::string& warning, const PlotOptions& plot) {
  namespace fs = std::filesystem;
  const fs::path dir(out_dir);
  const json doc = {{"problem", to_json(p.problem)}, {"growth", growth_json(p.growth)}};
  GrowthState state = initial_growth_state(p.problem);
  std::vector<std::string> path_rows, cost_rows;
  if (restart_step) {
    const std::string stored = (dir / "problem.json").string();
    if (!fs::exists(stored))
      throw InputError("--restart", "\"" + out_dir + "\" holds no growth run (no problem.json)");
    const json before = comparable(resolved_run_json(load_json_file(stored), stored)), now = comparable(doc);
    if (before != now) {
      const json patch = json::diff(before, now);
      throw InputError("--restart", "\"" + out_dir + "\" holds a run of another problem (problem.json differs at " +
                                        patch.at(0).at("path").get<std::string>() +
                                        "; only growth.steps, max_length, k_threshold and reuse may change)");
    }
    const std::string file = (dir / "state" / (step_name(*restart_step) + ".json")).string();
    if (!fs::exists(file))
      throw InputError("--restart", "\"" + out_dir + "\" holds no state of step " + std::to_string(*restart_step));
    state = parse_state(load_json_file(file), file);
    path_rows = rows_before((dir / "path.csv").string(), *restart_step, path_header);
    cost_rows = rows_before((dir / "costs.csv").string(), *restart_step, cost_header());
  }
  std::error_code ec;
  fs::create_directories(dir / "state", ec);
  if (ec) throw InputError("--out", "cannot create \"" + (dir / "state").string() + "\": " + ec.message());
  write_file_atomically((dir / "problem.json").string(), doc.dump(1) + "\n");
  if (!restart_step)
    write_file_atomically((dir / "state" / (step_name(0) + ".json")).string(), state_json(state).dump() + "\n");

  const bool vtu = p.problem.output.vtu;
  const auto on_step = [&](const GrowthStepReport& r) {
    const ProblemSolution& s = *r.solution;
    const Index step = r.tips.at(0).step;
    std::ostringstream line;
    line << "step " << step << ":";
    for (const GrowthTipRecord& t : r.tips) {
      const double theta = t.theta * 180.0 / std::numbers::pi;
      path_rows.push_back(std::to_string(t.step) + "," + std::to_string(t.crack) + "," +
                          (t.end == CrackEnd::start ? "start" : "end") + "," + number(t.point.x()) + "," +
                          number(t.point.y()) + "," + number(t.length) + "," + number(t.k_i) + "," + number(t.k_ii) +
                          "," + number(theta) + "," + number(t.k_eq) + "," + number(t.increment) + "," +
                          number(t.cycles) + "," + std::to_string(t.dofs) + "," + number(t.seconds));
      char buffer[200];
      std::snprintf(buffer, sizeof buffer, " crack %lld %s a = %.5g K_I = %.5g K_II = %.4g theta = %.3f deg;",
                    static_cast<long long>(t.crack), t.end == CrackEnd::start ? "start" : "end", t.length, t.k_i,
                    t.k_ii, theta);
      line << buffer;
    }
    const GrowthTipRecord& t0 = r.tips.front();
    if (p.growth.paris) line << " N = " << number(t0.cycles) << ";";
    char tail[120];
    std::snprintf(tail, sizeof tail, " dofs %lld, %.2f s (setup %.2f s)", static_cast<long long>(t0.dofs), t0.seconds,
                  r.timings.get("setup"));
    line << tail;
    if (r.stop) line << "; stop: " << growth_stop_name(*r.stop);
    progress << line.str() << std::endl;

    std::string cost = std::to_string(step) + "," + std::to_string(t0.dofs) + "," + std::to_string(r.solves);
    for (const char* stage : cost_stages) {
      // Two appends, not `"," + number(...)`: GCC 12's -Wrestrict misreads that operator+ here.
      cost += ',';
      cost += number(r.timings.get(stage));
    }
    cost_rows.push_back(cost + "," + number(t0.seconds));
    if (vtu) {
      const std::vector<std::string> suffixes{"_x", "_y"};
      const ProblemSpec& spec = *r.spec;
      write_file_atomically((dir / (step_name(step) + ".vtu")).string(),
                            solution_vtu(*s.built.discretisation.space, s.result.coefficients, suffixes,
                                         s.built.discretisation.domain, s.result.exact, spec.output.resolution[0],
                                         spec.output.resolution[1], &spec.pde.material, s.built.cracks));
      std::string pvd = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
      for (Index k = 0; k <= step; ++k)
        if (fs::exists(dir / (step_name(k) + ".vtu")))
          pvd += "    <DataSet timestep=\"" + std::to_string(k) + "\" file=\"" + step_name(k) + ".vtu\"/>\n";
      write_file_atomically((dir / "growth.pvd").string(), pvd + "  </Collection>\n</VTKFile>\n");
    }
    write_file_atomically((dir / "path.csv").string(), joined(path_header, path_rows));
    write_file_atomically((dir / "costs.csv").string(), joined(cost_header(), cost_rows));
    if (r.next)
      write_file_atomically((dir / "state" / (step_name(r.next->step) + ".json")).string(),
                            state_json(*r.next).dump() + "\n");
  };
  // Every configuration is the problem file with the new polylines, parsed again: the parser
  // resolves what depends on the cracks (tip enrichments, singular points, validation).
  const ConfigurationSpec configuration = [&](const std::vector<std::vector<Vec2>>& cracks) {
    json file = p.file;
    for (std::size_t k = 0; k < cracks.size(); ++k) file["cracks"][k]["points"] = ring_json(cracks[k]);
    return parse_problem(file);
  };
  const GrowthOutcome outcome = grow_cracks(configuration, p.growth, state, on_step);

  const Domain domain = make_domain(p.problem.domain);
  json rings = json::array();
  for (const auto& ring : domain.rings()) rings.push_back(ring_json(ring));
  json initial = json::array();
  for (const CrackSpec& c : p.problem.cracks) initial.push_back(ring_json(c.points));
  json meta = {{"description", p.problem.description}, {"rings", rings}, {"initial_cracks", initial},
               {"criterion", name_in(criteria, p.growth.criterion)}, {"stop", growth_stop_name(outcome.stop)},
               {"paris", static_cast<bool>(p.growth.paris)}};
  if (!p.growth.reference_path.empty()) meta["reference_path"] = ring_json(p.growth.reference_path);
  write_file_atomically((dir / "growth.json").string(), meta.dump(1) + "\n");
  warning = run_plot_script(plot, "plot_growth.py", out_dir, {"path.png", "k_history.png"},
                            "path.csv and the VTU files are in \"" + out_dir + "\"");
  return outcome;
}

}  // namespace pum
