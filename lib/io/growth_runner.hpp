#pragma once
// `pum grow`: the "growth" section of a problem file (docs/problem-format.md, "Crack growth")
// parsed into fracture's GrowthSpec, and the growth loop (fracture/crack_growth.hpp) run with its
// output files in one directory:
//   path.csv       one row per tip and step: step, crack, end, x, y, a (crack length), K_I, K_II,
//                  θ (degrees), K_eq, the next Δa, cycles N, DOFs, seconds of the step
//   costs.csv      one row per step: DOFs, the solves of the step (1 + the local-symmetry inner
//                  solves) and the seconds of every stage summed over them (setup = build, then
//                  the pipeline's pu_eval, assembly, nitsche_beta, …, stress_intensity), total = the
//                  step's seconds; a restart keeps the rows before its step in these columns
//   step_NNNN.vtu  the solution of every configuration (with output.vtu), growth.pvd the series
//   state/step_NNNN.json  what a restart from that step needs; problem.json the resolved problem
//   growth.json    the outline, the reference path and the stop reason (for the plot script)
//   path.png, k_history.png   drawn by scripts/plot_growth.py
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "fracture/crack_growth.hpp"
#include "io/study.hpp"

namespace pum {

/// A problem file with a growth section.
struct GrowthProblem {
  ProblemSpec problem;        ///< the initial configuration
  GrowthSpec growth;
  nlohmann::json file;        ///< the problem without "growth": re-parsed for every configuration
};

/// Parses the "growth" object of a problem file (path "growth..."): criterion, da (> 0), paris
/// {C > 0, m > 0}, steps, max_length, k_threshold, reference_path. Throws InputError.
GrowthSpec parse_growth(const nlohmann::json& value);
nlohmann::json growth_json(const GrowthSpec& spec);

/// `pum run --print-problem`: the resolved problem (to_json(parse_problem(file))) and, when the
/// file has one, its resolved "growth" section (growth_json, all defaults), so that the echo of a
/// growth file is itself a valid input that echoes to the same.
nlohmann::json resolved_problem_json(const nlohmann::json& file);

/// The whole file: parse_problem without the growth key, and parse_growth of it (InputError
/// "growth" when it is missing, or when the problem is not plane elasticity with a crack tip).
GrowthProblem parse_growth_problem(const nlohmann::json& file);

/// Runs the loop, writing the files above into `out_dir` (checked and created by the caller's
/// check_output_directory) and a progress line per step to `progress`. `restart_step` ≥ 0:
/// continue from the state written at that step in out_dir (InputError("--restart") when out_dir
/// holds another problem or no such step). Returns the outcome; a plot failure goes to `warning`.
GrowthOutcome run_growth(const GrowthProblem& problem, const std::string& out_dir, std::ostream& progress,
                         std::optional<Index> restart_step, std::string& warning, const PlotOptions& plot = {});

/// The output files' names that check_output_directory needs to see are free.
std::vector<std::string> growth_output_files();

}  // namespace pum
