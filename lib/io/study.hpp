#pragma once
// Convergence studies as data (docs/problem-format.md, "Study files"): a base problem, series of
// overrides addressed by JSON path, and a refinement whose lists are zipped over the steps.
// This module expands and validates the runs, calls a runner for each through a callback (so it
// does not depend on how a problem is solved), and writes results.csv, rates.md and
// convergence.png.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/types.hpp"

namespace pum {

/// The abscissa of the rate fit and the plot.
enum class StudyAxis {
  dofs,  ///< error against DOFs; rates are reported in h: rate = −2 · slope (2D)
  h,     ///< error against h; rate = slope. h is result["h"] if present, else √(area / nodes)
  sqrt_dofs,  ///< error against √DOFs, semilog; rate = b of error ~ C exp(−b √DOFs) (p-refinement)
  seconds,    ///< error against the run's timings.total; rate = −slope of log error against log seconds
};

enum class ErrorNorm { l2, h1, energy };

/// One value set at a JSON path of the problem ("pu.order" = 2). A null value removes the key.
struct StudyOverride {
  std::string path;
  nlohmann::json value;
};

/// Lists of values zipped over the refinement steps: step s sets every path to its s-th value.
struct Refinement {
  struct Entry {
    std::string path;
    std::vector<nlohmann::json> values;
  };
  std::vector<Entry> entries;
  /// Number of steps (1 without entries: the base problem alone).
  Index steps() const { return entries.empty() ? 1 : static_cast<Index>(entries.front().values.size()); }
};

struct StudySeries {
  std::string label;
  std::vector<StudyOverride> set;
  bool has_refine = false;  ///< true: `refine` replaces the study's refinement for this series
  Refinement refine;
};

struct StudySpec {
  std::string description;
  nlohmann::json base;         ///< the base problem as written (object), not resolved
  std::string base_file;       ///< where "base" came from, if it was a file name
  std::vector<StudySeries> series;
  Refinement refine;
  StudyAxis x = StudyAxis::dofs;
  std::vector<ErrorNorm> norms{ErrorNorm::l2, ErrorNorm::h1, ErrorNorm::energy};
};

/// One problem to run: overrides of the series, then those of the refinement step, applied to
/// the base; `problem` is the resolved problem (to_json(parse_problem(...))).
struct StudyRun {
  Index series = 0;
  std::string label;
  Index step = 0;
  nlohmann::json problem;
};

struct StudyRunResult {
  StudyRun run;
  nlohmann::json result;  ///< what run_one returned; null if the run failed
  bool failed = false;
  std::string failure;    ///< the NumericalError's message
  double h = 0.0;         ///< result["h"], else √(domain area / nodes)
};

struct StudyResult {
  std::string description;
  StudyAxis x = StudyAxis::dofs;
  std::vector<ErrorNorm> norms;
  std::vector<std::string> series_labels;
  std::vector<StudyRunResult> runs;  ///< series-major, steps in order
};

/// A fitted rate in h: over all successful steps of a series, and over its last two.
/// NaN-free: `valid` is false (and the rates 0) where fewer than two positive errors exist.
struct SeriesRate {
  Index series = 0;
  std::string label;
  ErrorNorm norm = ErrorNorm::l2;
  bool valid = false;
  double rate_all = 0.0;
  bool valid_last_two = false;
  double rate_last_two = 0.0;
  Index points = 0;  ///< steps used in rate_all
};

/// Parses and validates a study (every generated problem is parsed, so a bad override fails here,
/// before anything runs). A string "base" is a problem file relative to `base_dir`.
/// Throws InputError whose path names the study key, e.g. "series.1.set.pu.order" or
/// "refine.integration.cells".
StudySpec parse_study(const nlohmann::json& study, const std::string& base_dir);

/// The runs of a study, series-major. Throws InputError naming the offending override path if a
/// generated problem is invalid.
std::vector<StudyRun> expand(const StudySpec& spec);

/// Runs every problem through `run_one`, which returns a result object with at least
/// "nodes", "dofs", "nonzeros", "errors" {"l2", "h1", "energy"}, "timings" {"setup", "pu_eval",
/// "assembly", "solve", "post", "total"} (seconds) and "condition" (number or null). A run that
/// throws NumericalError is recorded as failed and the study goes on; one progress line per run
/// goes to `progress`.
StudyResult run_study(const StudySpec& spec,
                      const std::function<nlohmann::json(const nlohmann::json& problem)>& run_one,
                      std::ostream& progress);

/// Least-squares rates of every series × norm of the study (see StudyAxis for the convention).
std::vector<SeriesRate> fit_rates(const StudyResult& result);

/// One run of the speed–accuracy front: no other successful run of the study is at least as
/// fast and at least as accurate (in the study's first norm) with one of the two strictly better.
struct FrontRun {
  Index series = 0;
  std::string label;
  Index step = 0;
  double seconds = 0.0;  ///< timings.total
  double error = 0.0;
};

/// Indices of the Pareto-optimal points of (seconds[i], errors[i]), sorted by seconds (ties by
/// error, then index): point i is kept unless some j has seconds[j] ≤ seconds[i] and
/// errors[j] ≤ errors[i] with one of them strictly smaller. Equal points are all kept. Throws
/// pum::Error if the sizes differ.
std::vector<size_t> pareto_front(const std::vector<double>& seconds, const std::vector<double>& errors);

/// The front over all successful runs of all series with a finite error in the study's first
/// norm, sorted by seconds.
std::vector<FrontRun> speed_accuracy_front(const StudyResult& result);

struct PlotOptions {
  std::string python = "/usr/bin/python3";  ///< needs matplotlib
  /// scripts/plot_study.py. Empty: PUM_SOURCE_DIR/scripts/plot_study.py if pum_io was compiled
  /// with that definition, else scripts/plot_study.py if it exists in the working directory,
  /// else the plot is skipped with a warning (after writing the CSV and the rates).
  std::string script;
};

/// Writes out_dir/results.csv (one row per run), out_dir/rates.md (series × norm table, then the
/// speed–accuracy front), out_dir/study.json (description, axis, rates, front: what the plot
/// script reads), out_dir/convergence.png and out_dir/front.png (by running the plot script).
/// Creates out_dir. Throws pum::InputError ("--out") if a file cannot be written. A plot that
/// fails is not an error of the study: the CSV and the rates are written first, and the returned
/// warning says why there is no convergence.png or front.png (empty when both were drawn).
std::string write_study_outputs(const StudyResult& result, const std::string& out_dir,
                         const PlotOptions& plot = {});

/// Runs `python script out_dir` (script: plot.script, else scripts/<default_script> of the source
/// tree) and checks that it drew every one of `pngs` in out_dir (removed first). Returns "" on
/// success, else a warning naming the missing plots, the command and its output, ending with
/// `written` (what is there without the plots).
std::string run_plot_script(const PlotOptions& plot, const std::string& default_script, const std::string& out_dir,
                            const std::vector<std::string>& pngs, const std::string& written);

std::string_view spec_name(StudyAxis axis);
std::string_view spec_name(ErrorNorm norm);

}  // namespace pum
