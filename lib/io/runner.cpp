#include "io/runner.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "io/problem_parser.hpp"
#include "io/vtu_writer.hpp"

namespace pum {

namespace {

/// The field-name suffixes of solution.vtu: one per scalar part.
std::vector<std::string> part_suffixes(const PipelineResult& s, PdeKind kind) {
  if (s.parts == 1) return {""};
  if (kind == PdeKind::elasticity) return {"_x", "_y"};
  if (s.components == 1) return {"_re", "_im"};
  return {"_0", "_1"};
}

nlohmann::json error_json(const std::optional<ErrorNorms>& e, bool absolute) {
  if (!e) return nullptr;
  if (absolute) return {{"l2", e->l2_absolute}, {"h1", e->h1_absolute}, {"energy", e->energy_absolute}};
  return {{"l2", e->l2}, {"h1", e->h1}, {"energy", e->energy}};
}

}  // namespace

nlohmann::json run_problem(const ProblemSpec& spec, const std::string& out_dir, const nlohmann::json* echo) {
  Stopwatch total;
  const ProblemSolution solution = solve_problem(spec);
  const BuiltProblem& built = solution.built;
  const PipelineResult& s = solution.result;
  const ApproximationSpace& space = *built.discretisation.space;
  nlohmann::json r;
  r["pu"] = space.pu().name();
  r["weak_form"] = s.weak_form;
  r["matrix_class"] = to_string(s.matrix_class);
  r["threads"] = s.threads;
  r["nodes"] = built.nodes;
  r["dofs"] = s.dofs;
  r["unknowns"] = s.unknowns;
  if (s.multipliers > 0) r["multipliers"] = {{"count", s.multipliers}, {"redundant_dropped", s.multipliers_dropped}};
  r["nonzeros"] = s.nonzeros;
  r["quadrature_points"] = s.quadrature_points;
  r["constrained_dofs"] = s.constrained_dofs;
  r["errors"] = error_json(s.errors, false);
  r["absolute_errors"] = error_json(s.errors, true);
  r["solution_l2"] = s.solution_l2;
  r["condition"] = s.condition ? nlohmann::json(*s.condition) : nlohmann::json(nullptr);
  r["condition_method"] = s.condition_method;
  if (s.nitsche_beta > 0) r["nitsche_beta"] = s.nitsche_beta;
  if (const auto& e = s.nitsche_estimate)
    r["nitsche_estimate"] = {{"patches", e->patches}, {"largest_patch", e->largest_patch},
                             {"beta_min", e->beta_min}, {"beta_max", e->beta_max}};
  std::vector<std::string> warnings = built.warnings;
  warnings.insert(warnings.end(), s.warnings.begin(), s.warnings.end());
  r["warnings"] = warnings;
  r["enriched_nodes"] = built.enriched_nodes;
  r["enrichment_degree"] = built.enrichment_degree;
  r["coefficient_ratio"] = s.coefficient_ratio;
  if (!spec.cracks.empty()) {
    const CrackQuadratureReport& c = built.crack_quadrature;
    r["crack_quadrature"] = {{"cut_cells", c.cut_cells},           {"tip_cells", c.tip_cells},
                             {"near_tip_cells", c.near_tip_cells},
                             {"pieces", c.pieces},                 {"dropped_pieces", c.dropped_pieces},
                             {"tip_points", c.tip_points},         {"near_tip_points", c.near_tip_points},
                             {"cut_points", c.cut_points},
                             {"dropped_triangles", c.dropped_triangles}, {"dropped_area", c.dropped_area}};
  }
  if (const auto& c = built.support_criterion) {
    nlohmann::json enlarged = nlohmann::json::array();
    for (const auto& [node, factor] : c->enlarged) enlarged.push_back({{"node", node}, {"factor", factor}});
    r["support_criterion"] = {{"criterion", c->criterion},         {"shadow_lines", c->shadow_lines},
                              {"failing_points", c->failing_points}, {"enlargement_rounds", c->rounds},
                              {"enlarged_nodes", c->enlarged.size()}, {"max_factor", c->max_factor},
                              {"enlarged", enlarged}};
  }
  if (s.dependencies.functions > 0) {
    nlohmann::json functions = nlohmann::json::array();
    for (const DependentFunction& d : s.dependencies.dependent)
      functions.push_back({{"node", d.node},
                           {"basis_index", d.basis_index},
                           {"dof", d.dof},
                           {"found_by", d.found_by == DependencyCheck::local ? "local" : "global"},
                           {"residual", d.residual}});
    // Not looked for ("perturb" with the stiffness screen): no count rather than a 0.
    const bool looked = s.dependencies.screen != ScreenOutcome::perturbed;
    const auto count = [looked](auto n) { return looked ? nlohmann::json(n) : nlohmann::json(nullptr); };
    r["dependencies"] = {{"dependent", count(s.dependencies.dependent.size())},
                         {"local", count(s.dependencies.local_count())},
                         {"global", count(s.dependencies.global_count())},
                         {"removed", s.removed_dofs},
                         {"tolerance", s.dependencies.tolerance},
                         {"screen", screen_outcome_name(s.dependencies.screen)},
                         {"method", s.dependencies.closed_form                         ? "closed_form"
                                    : s.dependencies.screen == ScreenOutcome::stiffness ? "stiffness"
                                    : looked                                            ? "exact"
                                                                                        : "none"},
                         {"treatment", s.perturbed ? "perturb" : "remove"},
                         {"functions", functions}};
    if (const auto& t = s.dependencies.stiffness) {
      nlohmann::json& j = r["dependencies"]["stiffness_screen"];
      j = {{"passed", t->passed},
           {"floor", t->floor},
           {"smallest_relative_pivot", std::isfinite(t->smallest_pivot) ? nlohmann::json(t->smallest_pivot)
                                                                        : nlohmann::json(nullptr)}};
      if (t->dof >= 0) {
        Index node = 0;  // the last node whose first DOF is at most t->dof
        while (node + 1 < space.node_count() && space.first_dof(node + 1) <= t->dof) ++node;
        j.update({{"dof", t->dof},
                  {"node", node},
                  {"basis_index", t->dof - space.first_dof(node)},
                  {"component", t->component}});
      }
      if (!t->reason.empty()) j["reason"] = t->reason;
    }
  }
  if (const auto& o = built.orthonormalisation)
    r["orthonormalisation"] = {{"threshold", o->threshold},
                               {"nodes", o->nodes},
                               {"functions_before", o->functions_before},
                               {"dropped", o->dropped},
                               {"nodes_with_drops", o->nodes_with_drops},
                               {"smallest_kept", o->smallest_kept},
                               {"largest_dropped", o->largest_dropped},
                               {"seconds", o->seconds}};
  if (!solution.stress_intensity.empty()) r["stress_intensity"] = stress_intensity_json(solution.stress_intensity);
  if (s.perturbed)
    r["perturbation"] = {{"iterations", s.perturbed->iterations},
                         {"epsilon", s.perturbed->epsilon},
                         {"energy_ratio", s.perturbed->energy_ratio}};
  r["solver"] = {{"name", s.solve.solver},           {"unknowns", s.solve.unknowns},
                 {"matrix_nonzeros", s.solve.matrix_nonzeros}, {"factor_nonzeros", s.solve.factor_nonzeros},
                 {"fill_ratio", s.solve.fill_ratio}, {"rank", s.solve.rank},
                 {"factor_seconds", s.solve.factor_seconds}, {"solve_seconds", s.solve.solve_seconds},
                 {"relative_residual", s.solve.relative_residual}};
  // The contract of a successful run: finite numbers. A NaN or an infinity here (an overflow
  // inside the computation that no range check caught) is a numerical failure, not a result.
  if (s.errors) {
    const ErrorNorms& e = *s.errors;
    for (const double v : {e.l2, e.h1, e.energy, e.l2_absolute, e.h1_absolute, e.energy_absolute})
      if (!std::isfinite(v))
        throw NumericalError("the error norms are not finite (relative l2 " + std::to_string(e.l2) + ", h1 " +
                             std::to_string(e.h1) + ", energy " + std::to_string(e.energy) + "; absolute l2 " +
                             std::to_string(e.l2_absolute) + "): the exact solution, the data or u_h overflows a "
                             "double; ||u_h||_L2 = " + std::to_string(s.solution_l2));
  }
  if (!std::isfinite(s.solution_l2) || !std::isfinite(s.coefficient_ratio))
    throw NumericalError("the solution is not finite (||u_h||_L2 = " + std::to_string(s.solution_l2) +
                         ", ||c||/||u_h|| = " + std::to_string(s.coefficient_ratio) +
                         "): the system or its data overflow a double");
  std::string vtu;
  if (!out_dir.empty() && spec.output.vtu) {
    Stopwatch watch;
    const std::vector<std::string> suffixes = part_suffixes(s, spec.pde.kind);
    vtu = solution_vtu(space, s.coefficients, suffixes, built.discretisation.domain, s.exact,
                       spec.output.resolution[0], spec.output.resolution[1],
                       spec.pde.kind == PdeKind::elasticity ? &spec.pde.material : nullptr, built.cracks);
    r["vtu_seconds"] = watch.seconds();
  }
  nlohmann::json t = {{"setup", built.setup_seconds}};
  for (const auto& [stage, seconds] : s.timings.all()) t[stage] = seconds;
  for (const char* stage : {"pu_eval", "assembly", "dependencies", "solve", "condition", "post"})
    if (!t.contains(stage)) t[stage] = 0.0;
  t["total"] = total.seconds();
  r["timings"] = t;
  r["problem"] = echo ? *echo : to_json(spec);
  // Circle holes: the polygon that cuts the cells and its geometric error (geometry/domain.hpp).
  const Domain& domain = built.discretisation.domain;
  for (Index k = 0; k < domain.hole_count(); ++k)
    if (const auto& c = domain.circle(k + 1))
      r["circle_holes"].push_back({{"hole", k},
                                   {"segments", c->segments},
                                   {"sagitta", c->sagitta()},
                                   {"area_defect", c->area_defect()},
                                   {"relative_area_defect", c->area_defect() / domain.area()}});
  if (!out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) throw InputError("--out", "cannot create the directory \"" + out_dir + "\": " + ec.message());
    // result.json last: a failure removes what this run wrote (a solution.vtu without its result
    // would pass for a result).
    if (!vtu.empty()) write_file_atomically(out_dir + "/solution.vtu", vtu);
    try {
      write_file_atomically(out_dir + "/result.json", r.dump(2) + "\n");
    } catch (const InputError&) {
      if (!vtu.empty()) std::filesystem::remove(out_dir + "/solution.vtu", ec);
      throw;
    }
  }
  return r;
}

namespace {

/// |k − reference|/|reference|, or |k − reference|/|scale| for a vanishing reference (a mode the
/// exact field does not have: measured against the tip's K magnitude instead), |k| if both vanish.
double relative_error(double k, double reference, double scale) {
  const double d = std::abs(k - reference);
  if (reference != 0.0) return d / std::abs(reference);
  return scale != 0.0 ? d / std::abs(scale) : d;
}

nlohmann::json antiplane_json(const CrackTipIntensity& t) {
  const TipIntensity& k = t.intensity;
  nlohmann::json rings = nlohmann::json::array();
  for (const RingIntensity& ring : k.rings)
    rings.push_back({{"inner_radius", ring.inner_radius}, {"outer_radius", ring.outer_radius}, {"k_iii", ring.k}});
  nlohmann::json tip = {{"k_iii", k.k}, {"ring_spread", k.spread}, {"rings", rings}};
  if (t.reference) {
    tip["reference"] = *t.reference;
    tip["relative_error"] = relative_error(k.k, *t.reference, 0.0);
  }
  return tip;
}

nlohmann::json plane_json(const CrackTipIntensity& t) {
  const PlaneTipIntensity& k = t.plane;
  nlohmann::json rings = nlohmann::json::array();
  for (const PlaneRingIntensity& ring : k.rings)
    rings.push_back({{"inner_radius", ring.inner_radius},
                     {"outer_radius", ring.outer_radius},
                     {"k_i", ring.k_i},
                     {"k_ii", ring.k_ii},
                     {"j", ring.j}});
  nlohmann::json tip = {{"k_i", k.k_i},   {"k_ii", k.k_ii},          {"j", k.j},
                        {"j_from_k", k.j_from_k}, {"ring_spread", k.spread}, {"rings", rings}};
  if (t.plane_reference) {
    const PlaneFactors& ref = *t.plane_reference;
    const double magnitude = std::hypot(ref.k_i, ref.k_ii);
    tip["reference"] = {{"k_i", ref.k_i}, {"k_ii", ref.k_ii}};
    tip["relative_error"] = {{"k_i", relative_error(k.k_i, ref.k_i, magnitude)},
                             {"k_ii", relative_error(k.k_ii, ref.k_ii, magnitude)}};
  }
  return tip;
}

}  // namespace

nlohmann::json stress_intensity_json(const std::vector<CrackTipIntensity>& tips) {
  nlohmann::json out = nlohmann::json::array();
  for (const CrackTipIntensity& t : tips) {
    const bool plane = t.mode == IntensityMode::plane;
    const CrackTipFrame& frame = plane ? t.plane.tip : t.intensity.tip;
    const std::vector<double> factors =
        plane ? std::vector<double>{t.plane.k_i, t.plane.k_ii, t.plane.j} : std::vector<double>{t.intensity.k};
    for (const double v : factors)
      if (!std::isfinite(v))
        throw NumericalError(std::string(plane ? "K_I, K_II or J" : "K_III") + " at the tip (" +
                             std::to_string(frame.point.x()) + ", " + std::to_string(frame.point.y()) + ") of crack " +
                             std::to_string(t.crack) + " is not finite");
    nlohmann::json tip = {{"crack", t.crack},
                          {"end", t.end == CrackEnd::start ? "start" : "end"},
                          {"point", {frame.point.x(), frame.point.y()}}};
    tip.update(plane ? plane_json(t) : antiplane_json(t));
    out.push_back(tip);
  }
  return out;
}

std::string summary_line(const nlohmann::json& r) {
  std::ostringstream s;
  s.precision(3);
  s << r.value("pu", std::string("?")) << "  dofs=" << r["dofs"].get<Index>() << "  nnz=" << r["nonzeros"].get<Index>()
    << std::scientific;
  if (r["errors"].is_null()) s << "  ||u_h||=" << r["solution_l2"].get<double>();
  else s << "  l2=" << r["errors"]["l2"].get<double>() << "  h1=" << r["errors"]["h1"].get<double>();
  if (!r["condition"].is_null()) s << "  cond=" << r["condition"].get<double>();
  if (const auto it = r.find("stress_intensity"); it != r.end())
    for (const auto& tip : *it) {
      s << std::defaultfloat << std::setprecision(6);
      if (tip.contains("k_iii")) s << "  K_III=" << tip["k_iii"].get<double>();
      else s << "  K_I=" << tip["k_i"].get<double>() << " K_II=" << tip["k_ii"].get<double>();
      if (const auto e = tip.find("relative_error"); e != tip.end()) {
        s << " (err " << std::scientific << std::setprecision(2);
        if (e->is_number()) s << e->get<double>();
        else s << (*e)["k_i"].get<double>() << ", " << (*e)["k_ii"].get<double>();
        s << ")";
      }
      s << std::scientific << std::setprecision(3);
    }
  s << std::defaultfloat << "  solver=" << r["solver"]["name"].get<std::string>()
    << "  total=" << r["timings"]["total"].get<double>() << " s";
  return s.str();
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string partial = path + ".partial";
  std::error_code ec;
  {
    std::ofstream out(partial, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      std::filesystem::remove(partial, ec);
      throw InputError(path, "cannot write the output file");
    }
  }
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    std::filesystem::remove(partial, ec);
    throw InputError(path, "cannot rename the output file: " + reason);
  }
}

void check_output_directory(const std::string& dir, const std::vector<std::string>& names) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path root(dir);
  if (fs::exists(root, ec) && !fs::is_directory(root, ec))
    throw InputError("--out", "\"" + dir + "\" exists and is not a directory");
  for (const std::string& name : names)
    if (fs::is_directory(root / name, ec))
      throw InputError("--out", "\"" + (root / name).string() + "\" is a directory; the output file " + name +
                                    " cannot be written there");
  // The outermost directory that does not exist yet: created for the test, removed after it.
  fs::path created;
  for (fs::path p = root; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created = p;
    if (p == p.parent_path()) break;
  }
  fs::create_directories(root, ec);
  if (ec) throw InputError("--out", "cannot create the directory \"" + dir + "\": " + ec.message());
  const fs::path probe = root / ".pum-write-test.partial";
  bool writable = false;
  {
    std::ofstream out(probe, std::ios::binary);
    out << "x";
    out.close();
    writable = static_cast<bool>(out);
  }
  fs::remove(probe, ec);
  if (!created.empty()) fs::remove_all(created, ec);
  if (!writable) throw InputError("--out", "cannot write files in \"" + dir + "\"");
}

}  // namespace pum
