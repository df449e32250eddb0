#include "io/study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/errors.hpp"
#include "io/json_path.hpp"
#include "io/problem_parser.hpp"
#include "post/convergence_rate.hpp"

namespace pum {

using nlohmann::json;

namespace {

std::string got(const json& value) { return ", got " + describe_json(value); }

/// The message of an InputError without its "path: " prefix.
std::string message_of(const InputError& e) {
  const std::string what = e.what();
  if (!e.path().empty() && what.rfind(e.path() + ": ", 0) == 0) return what.substr(e.path().size() + 2);
  return what;
}

std::string join_path(const std::string& prefix, const std::string& path) {
  if (prefix.empty()) return path;
  return path.empty() ? prefix : prefix + "." + path;
}

/// p and q address the same value or one contains the other.
bool related(const std::string& p, const std::string& q) {
  const auto within = [](const std::string& inner, const std::string& outer) {
    return inner == outer || inner.rfind(outer + ".", 0) == 0;
  };
  return within(p, q) || within(q, p);
}

void check_keys(const json& object, const std::string& path, std::initializer_list<std::string_view> allowed) {
  for (const auto& [key, unused] : object.items()) {
    (void)unused;
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw InputError(join_path(path, key), "unknown key; allowed keys: " + list);
    }
  }
}

Refinement parse_refinement(const json& value, const std::string& path) {
  if (!value.is_object())
    throw InputError(path, "expected an object {\"json.path\": [value per step, ...], ...}" + got(value));
  Refinement r;
  for (const auto& [key, values] : value.items()) {
    const std::string entry_path = path + "." + key;
    split_json_path(key);  // rejects empty segments
    if (!values.is_array() || values.empty())
      throw InputError(entry_path, "expected a non-empty list of values, one per step" + got(values));
    if (!r.entries.empty() && values.size() != r.entries.front().values.size())
      throw InputError(entry_path, "expected " + std::to_string(r.entries.front().values.size()) +
                                       " values like " + path + "." + r.entries.front().path +
                                       ", got " + std::to_string(values.size()));
    r.entries.push_back({key, std::vector<json>(values.begin(), values.end())});
  }
  return r;
}

double number_at(const json& result, const std::string& path, const StudyRun& run) {
  const json* v = find_json_path(result, path);
  if (!v || !v->is_number())
    throw Error("study: the result of run \"" + run.label + "\" step " + std::to_string(run.step) +
                " has no number at \"" + path + "\"" + (v ? got(*v) : std::string()));
  return v->get<double>();
}

std::string norm_title(ErrorNorm norm) {
  switch (norm) {
    case ErrorNorm::l2: return "L2";
    case ErrorNorm::h1: return "H1";
    case ErrorNorm::energy: return "energy";
  }
  return "?";
}

std::string format(const char* fmt, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, value);
  return buffer;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// The rate in h of errors y against x (DOFs or h) through post's RateFit; false where the
/// data admit no fit (fewer than two points or all x equal).
bool fitted_rate(StudyAxis axis, const std::vector<double>& x, const std::vector<double>& y, double& rate) {
  if (x.size() < 2) return false;
  try {
    switch (axis) {
      case StudyAxis::dofs: rate = fit_dof_rate(x, y, 2).rate_h; break;
      case StudyAxis::h: rate = fit_rate(x, y); break;
      case StudyAxis::sqrt_dofs: rate = fit_exponential_rate(x, y); break;
      case StudyAxis::seconds: rate = -fit_rate(x, y); break;  // error ∝ seconds^−rate
    }
  } catch (const InputError&) {
    return false;
  }
  return std::isfinite(rate);
}

}  // namespace

std::string_view spec_name(StudyAxis axis) {
  switch (axis) {
    case StudyAxis::dofs: return "dofs";
    case StudyAxis::h: return "h";
    case StudyAxis::sqrt_dofs: return "sqrt_dofs";
    case StudyAxis::seconds: return "seconds";
  }
  return "?";
}

std::string_view spec_name(ErrorNorm norm) {
  switch (norm) {
    case ErrorNorm::l2: return "l2";
    case ErrorNorm::h1: return "h1";
    case ErrorNorm::energy: return "energy";
  }
  return "?";
}

StudySpec parse_study(const json& study, const std::string& base_dir) {
  if (!study.is_object()) throw InputError("", "a study must be a JSON object {...}" + got(study));
  check_keys(study, "", {"description", "base", "series", "refine", "x", "norms"});
  StudySpec spec;
  if (const auto it = study.find("description"); it != study.end()) {
    if (!it->is_string()) throw InputError("description", "expected a string" + got(*it));
    spec.description = it->get<std::string>();
  }

  const auto base = study.find("base");
  if (base == study.end())
    throw InputError("base", "required: a problem object {...} or a problem file name");
  if (base->is_string()) {
    const std::filesystem::path file = std::filesystem::path(base_dir) / base->get<std::string>();
    spec.base_file = file.string();
    try {
      spec.base = load_json_file(spec.base_file);
    } catch (const InputError& e) {
      throw InputError("base", e.what());
    }
  } else if (base->is_object()) {
    spec.base = *base;
  } else {
    throw InputError("base", "expected a problem object {...} or a problem file name" + got(*base));
  }
  try {
    parse_problem(spec.base);
  } catch (const InputError& e) {
    throw InputError(join_path("base", e.path()),
                     (spec.base_file.empty() ? "" : "in " + spec.base_file + ": ") + message_of(e));
  }

  if (const auto it = study.find("refine"); it != study.end()) spec.refine = parse_refinement(*it, "refine");

  if (const auto it = study.find("series"); it != study.end()) {
    if (!it->is_array() || it->empty())
      throw InputError("series", "expected a non-empty list of {\"label\": ..., \"set\": {...}}" + got(*it));
    for (size_t i = 0; i < it->size(); ++i) {
      const std::string path = "series." + std::to_string(i);
      const json& item = (*it)[i];
      if (!item.is_object()) throw InputError(path, "expected an object {\"label\": ..., \"set\": {...}}" + got(item));
      check_keys(item, path, {"label", "set", "refine"});
      StudySeries series;
      series.label = "series " + std::to_string(i);
      if (const auto label = item.find("label"); label != item.end()) {
        if (!label->is_string()) throw InputError(path + ".label", "expected a string" + got(*label));
        series.label = label->get<std::string>();
      }
      if (const auto set = item.find("set"); set != item.end()) {
        if (!set->is_object())
          throw InputError(path + ".set", "expected an object {\"json.path\": value, ...}" + got(*set));
        for (const auto& [key, value] : set->items()) {
          split_json_path(key);
          series.set.push_back({key, value});
        }
      }
      if (const auto refine = item.find("refine"); refine != item.end()) {
        series.has_refine = true;
        series.refine = parse_refinement(*refine, path + ".refine");
      }
      spec.series.push_back(std::move(series));
    }
  } else {
    StudySeries series;
    series.label = spec.description.empty() ? "base" : spec.description;
    spec.series.push_back(std::move(series));
  }

  if (const auto it = study.find("x"); it != study.end()) {
    if (*it == "dofs")
      spec.x = StudyAxis::dofs;
    else if (*it == "h")
      spec.x = StudyAxis::h;
    else if (*it == "sqrt_dofs")
      spec.x = StudyAxis::sqrt_dofs;
    else if (*it == "seconds")
      spec.x = StudyAxis::seconds;
    else
      throw InputError("x", "expected \"dofs\", \"h\", \"sqrt_dofs\" or \"seconds\"" + got(*it));
  }

  if (const auto it = study.find("norms"); it != study.end()) {
    if (!it->is_array() || it->empty())
      throw InputError("norms", "expected a non-empty list of \"l2\", \"h1\", \"energy\"" + got(*it));
    spec.norms.clear();
    for (size_t i = 0; i < it->size(); ++i) {
      const json& v = (*it)[i];
      const std::string path = "norms." + std::to_string(i);
      ErrorNorm norm;
      if (v == "l2")
        norm = ErrorNorm::l2;
      else if (v == "h1")
        norm = ErrorNorm::h1;
      else if (v == "energy")
        norm = ErrorNorm::energy;
      else
        throw InputError(path, "expected \"l2\", \"h1\" or \"energy\"" + got(v));
      for (ErrorNorm seen : spec.norms)
        if (seen == norm) throw InputError(path, "\"" + v.get<std::string>() + "\" is listed twice");
      spec.norms.push_back(norm);
    }
  }

  expand(spec);  // every generated problem must be valid before anything runs
  return spec;
}

std::vector<StudyRun> expand(const StudySpec& spec) {
  std::vector<StudyRun> runs;
  for (size_t i = 0; i < spec.series.size(); ++i) {
    const StudySeries& series = spec.series[i];
    const std::string series_path = "series." + std::to_string(i);
    const Refinement& refine = series.has_refine ? series.refine : spec.refine;
    const std::string refine_path = series.has_refine ? series_path + ".refine" : std::string("refine");
    for (Index step = 0; step < refine.steps(); ++step) {
      const std::string context =
          "run \"" + series.label + "\" step " + std::to_string(step) + ": ";
      json problem = spec.base;
      for (const StudyOverride& o : series.set) {
        try {
          set_json_path(problem, o.path, o.value);
        } catch (const InputError& e) {
          throw InputError(series_path + ".set." + o.path, context + message_of(e));
        }
      }
      for (const Refinement::Entry& entry : refine.entries) {
        try {
          set_json_path(problem, entry.path, entry.values[static_cast<size_t>(step)]);
        } catch (const InputError& e) {
          throw InputError(refine_path + "." + entry.path, context + message_of(e));
        }
      }
      ProblemSpec parsed;
      try {
        parsed = parse_problem(problem);
      } catch (const InputError& e) {
        // Name the override that put the offending value there: refinement values are applied
        // last, so they are checked first.
        for (const Refinement::Entry& entry : refine.entries)
          if (related(e.path(), entry.path)) throw InputError(refine_path + "." + entry.path, context + e.what());
        for (const StudyOverride& o : series.set)
          if (related(e.path(), o.path)) throw InputError(series_path + ".set." + o.path, context + e.what());
        // No override wrote that value: name one in the same section (nodes.kind for nodes.n),
        // else the series' set as a whole (e.g. a new pu.kind with the base's essential.method).
        const std::string section = split_json_path(e.path().empty() ? "-" : e.path()).front();
        for (const Refinement::Entry& entry : refine.entries)
          if (split_json_path(entry.path).front() == section)
            throw InputError(refine_path + "." + entry.path, context + e.what());
        for (const StudyOverride& o : series.set)
          if (split_json_path(o.path).front() == section)
            throw InputError(series_path + ".set." + o.path, context + e.what());
        throw InputError(series.set.empty() ? refine_path : series_path + ".set", context + e.what());
      }
      runs.push_back({static_cast<Index>(i), series.label, step, to_json(parsed)});
    }
  }
  return runs;
}

StudyResult run_study(const StudySpec& spec, const std::function<json(const json& problem)>& run_one,
                      std::ostream& progress) {
  StudyResult out;
  out.description = spec.description;
  out.x = spec.x;
  out.norms = spec.norms;
  for (const StudySeries& s : spec.series) out.series_labels.push_back(s.label);
  const std::vector<StudyRun> runs = expand(spec);
  for (size_t k = 0; k < runs.size(); ++k) {
    StudyRunResult r;
    r.run = runs[k];
    const std::string head = "[" + std::to_string(k + 1) + "/" + std::to_string(runs.size()) + "] " +
                             r.run.label + ", step " + std::to_string(r.run.step) + ": ";
    try {
      r.result = run_one(r.run.problem);
    } catch (const NumericalError& e) {
      r.failed = true;
      r.failure = e.what();
      progress << head << "FAILED: " << r.failure << std::endl;
      out.runs.push_back(std::move(r));
      continue;
    }
    if (const json* errors = find_json_path(r.result, "errors"); errors && errors->is_null())
      throw InputError("exact", "run \"" + r.run.label + "\" step " + std::to_string(r.run.step) +
                                    " has no exact solution (\"exact\": null), so no errors to fit rates to: a "
                                    "study needs an exact solution");
    const double nodes = number_at(r.result, "nodes", r.run);
    const double dofs = number_at(r.result, "dofs", r.run);
    number_at(r.result, "nonzeros", r.run);
    for (const char* t : {"setup", "pu_eval", "assembly", "solve", "post", "total"})
      number_at(r.result, std::string("timings.") + t, r.run);
    for (const char* n : {"l2", "h1", "energy"}) number_at(r.result, std::string("errors.") + n, r.run);
    if (const json* h = find_json_path(r.result, "h"); h && h->is_number()) {
      r.h = h->get<double>();
    } else {
      const double area = domain_area(parse_problem(r.run.problem).domain);
      r.h = nodes > 0 ? std::sqrt(area / nodes) : 0.0;
    }
    std::ostringstream line;
    line << head << "nodes " << static_cast<long long>(nodes) << ", dofs "
         << static_cast<long long>(dofs);
    for (ErrorNorm norm : spec.norms)
      line << ", " << norm_title(norm) << " "
           << format("%.3e", number_at(r.result, "errors." + std::string(spec_name(norm)), r.run));
    line << ", " << format("%.3g", number_at(r.result, "timings.total", r.run)) << " s";
    progress << line.str() << std::endl;
    out.runs.push_back(std::move(r));
  }
  return out;
}

std::vector<SeriesRate> fit_rates(const StudyResult& result) {
  std::vector<SeriesRate> rates;
  for (size_t s = 0; s < result.series_labels.size(); ++s) {
    for (ErrorNorm norm : result.norms) {
      SeriesRate rate;
      rate.series = static_cast<Index>(s);
      rate.label = result.series_labels[s];
      rate.norm = norm;
      std::vector<double> x, y;
      for (const StudyRunResult& r : result.runs) {
        if (r.run.series != static_cast<Index>(s) || r.failed) continue;
        const double abscissa = result.x == StudyAxis::h         ? r.h
                                : result.x == StudyAxis::seconds ? r.result.at("timings").at("total").get<double>()
                                                                 : r.result.at("dofs").get<double>();
        const double error = r.result.at("errors").at(std::string(spec_name(norm))).get<double>();
        if (abscissa > 0.0 && error > 0.0 && std::isfinite(error)) {
          x.push_back(abscissa);
          y.push_back(error);
        }
      }
      rate.points = static_cast<Index>(x.size());
      rate.valid = fitted_rate(result.x, x, y, rate.rate_all);
      if (x.size() >= 2) {
        const std::vector<double> x2(x.end() - 2, x.end()), y2(y.end() - 2, y.end());
        rate.valid_last_two = fitted_rate(result.x, x2, y2, rate.rate_last_two);
      }
      rates.push_back(rate);
    }
  }
  return rates;
}

std::vector<size_t> pareto_front(const std::vector<double>& seconds, const std::vector<double>& errors) {
  if (seconds.size() != errors.size())
    throw Error("pareto_front: " + std::to_string(seconds.size()) + " times but " + std::to_string(errors.size()) +
                " errors");
  std::vector<size_t> order(seconds.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (seconds[a] != seconds[b]) return seconds[a] < seconds[b];
    if (errors[a] != errors[b]) return errors[a] < errors[b];
    return a < b;
  });
  // In this order a point is dominated exactly when an earlier point has a smaller error, or an
  // equal error at a smaller time (equal time and equal error: a tie, not a domination).
  std::vector<size_t> front;
  double best = 0.0;
  for (size_t k = 0; k < order.size(); ++k) {
    const size_t i = order[k];
    if (!front.empty()) {
      const size_t last = front.back();
      const bool tie = seconds[last] == seconds[i] && errors[last] == errors[i];
      if (!tie && errors[i] >= best) continue;
    }
    front.push_back(i);
    best = errors[i];
  }
  return front;
}

std::vector<FrontRun> speed_accuracy_front(const StudyResult& result) {
  if (result.norms.empty()) return {};
  const std::string norm(spec_name(result.norms.front()));
  std::vector<const StudyRunResult*> runs;
  std::vector<double> seconds, errors;
  for (const StudyRunResult& r : result.runs) {
    if (r.failed) continue;
    const json* t = find_json_path(r.result, "timings.total");
    const json* e = find_json_path(r.result, "errors." + norm);
    if (!t || !e || !t->is_number() || !e->is_number()) continue;
    const double time = t->get<double>(), error = e->get<double>();
    if (!std::isfinite(time) || !std::isfinite(error)) continue;
    runs.push_back(&r);
    seconds.push_back(time);
    errors.push_back(error);
  }
  std::vector<FrontRun> front;
  for (size_t i : pareto_front(seconds, errors))
    front.push_back({runs[i]->run.series, runs[i]->run.label, runs[i]->run.step, seconds[i], errors[i]});
  return front;
}

std::string write_study_outputs(const StudyResult& result, const std::string& out_dir, const PlotOptions& plot) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError("--out", "cannot create the output directory \"" + out_dir + "\": " + ec.message());
  const auto open = [&](const std::string& name) {
    const std::string path = (fs::path(out_dir) / name).string();
    std::ofstream file(path);
    if (!file) throw InputError("--out", "cannot write \"" + path + "\"");
    return file;
  };

  {
    std::ofstream csv = open("results.csv");
    csv << "series,label,step,status,nodes,dofs,nonzeros,h,l2,h1,energy,condition,"
           "setup,pu_eval,assembly,solve,post,total,degree,dependent,coefficient_ratio,dependencies_time,"
           "condition_time,nitsche_time,orthonormalised_dropped\n";
    const auto number = [](const json* v) {
      if (!v || !v->is_number()) return std::string();
      if (v->is_number_integer()) return v->dump();
      return format("%.12g", v->get<double>());
    };
    // "condition" is the estimate, so the times of the diagnostic stages (and of the Nitsche β
    // estimate) carry a suffix.
    static constexpr const char* columns[] = {
        "errors.l2",        "errors.h1",          "errors.energy",      "condition",     "timings.setup",
        "timings.pu_eval",  "timings.assembly",   "timings.solve",      "timings.post",  "timings.total",
        "enrichment_degree", "dependencies.dependent", "coefficient_ratio", "timings.dependencies",
        "timings.condition", "timings.nitsche_beta", "orthonormalisation.dropped"};
    for (const StudyRunResult& r : result.runs) {
      csv << r.run.series << "," << csv_field(r.run.label) << "," << r.run.step << ","
          << (r.failed ? "failed" : "ok");
      if (r.failed) {
        csv << std::string(4 + std::size(columns), ',') << "\n";  // nodes, dofs, nonzeros, h, columns
        continue;
      }
      const json& j = r.result;
      csv << "," << number(find_json_path(j, "nodes")) << "," << number(find_json_path(j, "dofs")) << ","
          << number(find_json_path(j, "nonzeros")) << "," << format("%.12g", r.h);
      for (const char* n : columns) csv << "," << number(find_json_path(j, n));
      csv << "\n";
    }
    if (!csv) throw InputError("--out", "writing results.csv in \"" + out_dir + "\" failed");
  }

  const std::vector<SeriesRate> rates = fit_rates(result);
  const std::vector<FrontRun> front = speed_accuracy_front(result);
  {
    std::ofstream md = open("rates.md");
    md << "# " << (result.description.empty() ? "Convergence study" : result.description) << "\n\n";
    md << (result.x == StudyAxis::dofs ? "Rates in h: −2 × the least-squares slope of log(error) against log(DOFs)"
           : result.x == StudyAxis::h
               ? "Rates in h: the least-squares slope of log(error) against log(h)"
           : result.x == StudyAxis::seconds
               ? "Rates in time, error ∝ seconds^−rate: −the least-squares slope of log(error) against "
                 "log(total seconds)"
               : "Exponential rates b of error ≈ C·exp(−b·√DOFs): −the least-squares slope of ln(error) against √DOFs")
       << ", over all steps and over the last two.\n\n| series |";
    for (ErrorNorm norm : result.norms) md << " " << norm_title(norm) << " (all) | " << norm_title(norm) << " (last two) |";
    md << "\n|---|";
    for (size_t i = 0; i < result.norms.size(); ++i) md << "---:|---:|";
    md << "\n";
    const auto cell = [](bool valid, double value) { return valid ? format("%.2f", value) : std::string("–"); };
    for (size_t s = 0; s < result.series_labels.size(); ++s) {
      md << "| " << result.series_labels[s] << " |";
      for (const SeriesRate& r : rates)
        if (r.series == static_cast<Index>(s))
          md << " " << cell(r.valid, r.rate_all) << " | " << cell(r.valid_last_two, r.rate_last_two) << " |";
      md << "\n";
    }
    if (!result.norms.empty()) {
      md << "\nSpeed–accuracy front (" << norm_title(result.norms.front())
         << "): the runs that no other run beats in both time and error.\n\n"
            "| series | step | seconds | error |\n|---|---:|---:|---:|\n";
      for (const FrontRun& f : front)
        md << "| " << f.label << " | " << f.step << " | " << format("%.3g", f.seconds) << " | "
           << format("%.3e", f.error) << " |\n";
    }
    if (!md) throw InputError("--out", "writing rates.md in \"" + out_dir + "\" failed");
  }

  {
    json meta = {{"description", result.description},
                 {"x", spec_name(result.x)},
                 {"norms", json::array()},
                 {"series", result.series_labels},
                 {"rates", json::array()},
                 {"front", json::array()}};
    for (ErrorNorm norm : result.norms) meta["norms"].push_back(spec_name(norm));
    for (const SeriesRate& r : rates)
      meta["rates"].push_back({{"series", r.series},
                               {"label", r.label},
                               {"norm", spec_name(r.norm)},
                               {"all", r.valid ? json(r.rate_all) : json()},
                               {"last_two", r.valid_last_two ? json(r.rate_last_two) : json()}});
    for (const FrontRun& f : front)
      meta["front"].push_back({{"series", f.series},
                               {"label", f.label},
                               {"step", f.step},
                               {"seconds", f.seconds},
                               {"error", f.error}});
    std::ofstream file = open("study.json");
    file << meta.dump(2) << "\n";
    if (!file) throw InputError("--out", "writing study.json in \"" + out_dir + "\" failed");
  }

  return run_plot_script(plot, "plot_study.py", out_dir, {"convergence.png", "front.png"},
                         "results.csv and rates.md are in \"" + out_dir + "\"");
}

std::string run_plot_script(const PlotOptions& plot, const std::string& default_script, const std::string& out_dir,
                            const std::vector<std::string>& pngs, const std::string& written) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::string script = plot.script;
#ifdef PUM_SOURCE_DIR
  if (script.empty()) script = std::string(PUM_SOURCE_DIR) + "/scripts/" + default_script;
#endif
  if (script.empty() && fs::exists("scripts/" + default_script)) script = "scripts/" + default_script;  // run from the source tree
  std::string names;
  for (const std::string& png : pngs) names += (names.empty() ? "" : ", ") + png;
  if (script.empty()) return "no plot script given (PlotOptions::script), no " + names + "; " + written;
  for (const std::string& png : pngs) fs::remove(fs::path(out_dir) / png, ec);
  const std::string command =
      shell_quote(plot.python) + " " + shell_quote(script) + " " + shell_quote(out_dir) + " 2>&1";
  std::string output;
  int status = -1;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[512];
    while (size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
    status = pclose(pipe);
  }
  bool drawn = status == 0;
  for (const std::string& png : pngs) drawn = drawn && fs::exists(fs::path(out_dir) / png);
  if (!drawn) {
    if (output.size() > 2000) output = "..." + output.substr(output.size() - 2000);
    return "the plots failed (" + names + "; " + command + ", status " + std::to_string(status) + "):\n" + output +
           written;
  }
  return {};
}

}  // namespace pum
