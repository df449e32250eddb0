// pum — the command-line driver.
//
// Sample runs:
//   pum run                                   # the bundled default problem (problems/default.json)
//   pum run problems/mls_patch_test.json --out out/patch
//   pum study problems/mls_h_convergence.json --out out/mls-h
//   pum run problems/l_shape.json --threads 2      # or PUM_THREADS=2 pum run ...
//   pum grow problems/growth_smoke.json --out out/grow      # crack growth, a few seconds
//   pum grow problems/growth_smoke.json --out out/grow --restart 2
//
// Description: `run` parses a problem file (docs/problem-format.md), solves it and writes
// DIR/result.json and DIR/solution.vtu; `study` runs a base problem under sweeps and writes
// results.csv, rates.md, convergence.png and front.png; `grow` runs the crack-growth loop of a
// problem with a "growth" section and writes path.csv, path.png, k_history.png and a VTU per
// step (io/growth_runner.hpp). Bad input: a message naming the JSON path, exit
// code 2, nothing written. Numerical failure: a message with its context, exit code 3.
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/memory.hpp"
#include "core/parallel.hpp"
#include "io/growth_runner.hpp"
#include "io/problem_parser.hpp"
#include "io/runner.hpp"
#include "io/study.hpp"

namespace {

constexpr const char* main_help = R"(usage: pum <command> [options]

commands:
  run [FILE.json] [--out DIR]    solve one problem (default: problems/default.json)
  study FILE.json [--out DIR]    run a convergence study (a base problem plus sweeps)
  grow FILE.json [--out DIR] [--restart STEP]
                                 grow the cracks of a problem with a "growth" section
  help [command]                 this text, or a command's help

options of run and study:
  --threads N    threads of the parallel loops (an integer >= 1; default: the environment
                 variable PUM_THREADS if set, else every hardware thread). Results do not
                 depend on N: result.json is the same with 1 or 64 threads.

Problem files: docs/problem-format.md. Exit codes: 0 success, 2 bad input, 3 numerical failure.
)";

constexpr const char* run_help = R"(usage: pum run [FILE.json] [--out DIR] [--threads N]

Parses FILE.json (default problems/default.json), fills in defaults, solves, and prints a
one-line summary. With --out, writes DIR/result.json (nodes, dofs, nonzeros, relative errors
{l2, h1, energy}, timings per stage in seconds, solver, condition estimate, resolved problem)
and DIR/solution.vtu (ParaView: u_h, grad u_h, exact solution, error). Without --out nothing
is written. --print-problem prints the resolved problem (all defaults) and exits.
--threads N (an integer >= 1, or the environment variable PUM_THREADS) sets the number of
threads; the results do not depend on it.
)";

constexpr const char* study_help = R"(usage: pum study FILE.json [--out DIR] [--threads N]

A study file holds a base problem, series of overrides addressed by JSON path and a list of
refinements (docs/problem-format.md, "Studies"). Prints one progress line per run and writes
DIR/results.csv, DIR/rates.md (fitted convergence rates, the speed–accuracy front),
DIR/convergence.png and DIR/front.png (error against wall time, the front ringed).
Default DIR: out/<study file name without .json>. --threads N as for run.
)";

constexpr const char* grow_help = R"(usage: pum grow FILE.json [--out DIR] [--restart STEP] [--threads N]

FILE.json is a plane-elasticity problem with cracks and a "growth" section (docs/problem-format.md,
"Crack growth"). Each step solves, computes K_I and K_II at every tip, turns each tip by the
direction criterion, extends it by its increment and rebuilds; one progress line per step. Stops
at growth.steps, growth.max_length, K_eq below growth.k_threshold, or when a tip would leave the
domain or meet another crack (the reason is printed and in growth.json: not an error).
Writes DIR/path.csv, costs.csv, path.png, k_history.png, step_NNNN.vtu with growth.pvd (when
output.vtu), and state/ for --restart STEP, which continues from that step of an earlier run
of the same problem in DIR (growth.steps, max_length and k_threshold may differ).
Default DIR: out/<problem file name without .json>. --threads N as for run.
)";

struct Arguments {
  std::string command, file, out;
  std::optional<std::string> threads;  // --threads as given
  std::optional<std::string> restart;  // --restart as given
  bool print_problem = false, help = false;
};

/// An integer >= `least` as given on the command line or in the environment (`what` it counts).
int parse_count(const std::string& text, const std::string& name, int least, const std::string& what) {
  int n = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(first, last, n);
  if (text.empty() || ec != std::errc() || end != last || n < least)
    throw pum::InputError(name, "expected an integer >= " + std::to_string(least) + " (" + what + "), got \"" + text + "\"");
  return n;
}

/// A thread count as given on the command line or in PUM_THREADS: an integer >= 1.
int parse_thread_count(const std::string& text, const std::string& name) {
  return parse_count(text, name, 1, "the number of threads");
}

/// --threads wins over PUM_THREADS; both are validated before anything runs.
void set_threads(const Arguments& a) {
  if (const char* env = std::getenv("PUM_THREADS"))
    pum::set_thread_count(parse_thread_count(env, "PUM_THREADS"));
  if (a.threads) pum::set_thread_count(parse_thread_count(*a.threads, "--threads"));
}

Arguments parse_arguments(int argc, char** argv) {
  Arguments a;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& s = args[k];
    if (s == "--help" || s == "-h") a.help = true;
    else if (s == "--out") {
      if (k + 1 >= args.size()) throw pum::InputError("--out", "expected a directory after --out");
      a.out = args[++k];
    } else if (s == "--threads") {
      if (k + 1 >= args.size()) throw pum::InputError("--threads", "expected an integer >= 1 after --threads");
      a.threads = args[++k];
    } else if (s == "--restart") {
      if (k + 1 >= args.size()) throw pum::InputError("--restart", "expected a step number after --restart");
      a.restart = args[++k];
    } else if (s == "--print-problem") a.print_problem = true;
    else if (!s.empty() && s[0] == '-') throw pum::InputError(s, "unknown option (see pum --help)");
    else if (a.command.empty()) a.command = s;
    else if (a.file.empty()) a.file = s;
    else throw pum::InputError(s, "unexpected argument (see pum --help)");
  }
  return a;
}

int run(const Arguments& a) {
  const std::string file = a.file.empty() ? std::string(PUM_SOURCE_DIR) + "/problems/default.json" : a.file;
  const nlohmann::json input = pum::load_json_file(file);
  if (a.print_problem) {
    std::cout << pum::resolved_problem_json(input).dump(2) << "\n";
    return 0;
  }
  const pum::ProblemSpec spec = pum::parse_problem(input);
  // result.json's "problem" is the --print-problem echo: with a growth section for a growth file.
  const nlohmann::json echo = pum::resolved_problem_json(input);
  if (!a.out.empty()) pum::check_output_directory(a.out, {"result.json", "solution.vtu"});
  const nlohmann::json result = pum::run_problem(spec, a.out, &echo);
  std::cout << pum::summary_line(result) << "\n";
  for (const auto& w : result["warnings"]) std::cerr << "pum: warning: " << w.get<std::string>() << "\n";
  if (!a.out.empty()) std::cout << "wrote " << a.out << "/result.json" << (spec.output.vtu ? " and solution.vtu" : "") << "\n";
  return 0;
}

int study(const Arguments& a) {
  if (a.file.empty()) throw pum::InputError("study", "expected a study file (see pum study --help)");
  const std::filesystem::path path(a.file);
  const pum::StudySpec spec = pum::parse_study(pum::load_json_file(a.file), path.parent_path().string());
  const std::string out = a.out.empty() ? "out/" + path.stem().string() : a.out;
  pum::check_output_directory(out, {"results.csv", "rates.md", "study.json", "convergence.png", "front.png"});
  const pum::StudyResult result = pum::run_study(
      spec, [](const nlohmann::json& problem) { return pum::run_problem(pum::parse_problem(problem)); }, std::cout);
  pum::PlotOptions plot;
  plot.python = PUM_PYTHON;
  plot.script = std::string(PUM_SOURCE_DIR) + "/scripts/plot_study.py";
  const std::string plot_warning = pum::write_study_outputs(result, out, plot);
  if (!plot_warning.empty()) {
    std::cerr << "pum: warning: " << plot_warning << "\n";
    std::cout << "wrote " << out << "/results.csv, rates.md (no convergence.png, front.png)\n";
  } else {
    std::cout << "wrote " << out << "/results.csv, rates.md, convergence.png, front.png\n";
  }
  return 0;
}

int grow(const Arguments& a) {
  if (a.file.empty()) throw pum::InputError("grow", "expected a problem file (see pum grow --help)");
  const std::filesystem::path path(a.file);
  const pum::GrowthProblem problem = pum::parse_growth_problem(pum::load_json_file(a.file));
  std::optional<pum::Index> restart;
  if (a.restart) restart = parse_count(*a.restart, "--restart", 0, "a step written in the output directory");
  const std::string out = a.out.empty() ? "out/" + path.stem().string() : a.out;
  pum::check_output_directory(out, pum::growth_output_files());
  pum::PlotOptions plot;
  plot.python = PUM_PYTHON;
  plot.script = std::string(PUM_SOURCE_DIR) + "/scripts/plot_growth.py";
  std::string warning;
  const pum::GrowthOutcome outcome = pum::run_growth(problem, out, std::cout, restart, warning, plot);
  std::cout << "stopped: " << pum::growth_stop_name(outcome.stop) << " after step " << outcome.last.step << "\n";
  if (!warning.empty()) std::cerr << "pum: warning: " << warning << "\n";
  std::cout << "wrote " << out << "/path.csv, costs.csv" << (warning.empty() ? ", path.png, k_history.png" : "")
            << (problem.problem.output.vtu ? ", step_*.vtu, growth.pvd" : "") << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // A fixed heap policy for every command (core/memory.hpp): a stage's allocations reuse the
  // pages of the stages before it instead of mapping (and faulting in) fresh ones. glibc's
  // default (a 128 kB threshold that rises only as mmapped blocks are freed) made the solve's
  // speed depend on what ran before it: Shepard × P8's perturbed solve took 0.105 CPU-s after a
  // dependency check without the assembly's Gram sum and 0.045 with it (docs/benchmarks.md,
  // "the dense path's copies").
  pum::keep_freed_memory();
  try {
    const Arguments a = parse_arguments(argc, argv);
    if (a.command.empty() || a.command == "help") {
      const std::string& topic = a.file;
      std::cout << (topic == "run" ? run_help : topic == "study" ? study_help : topic == "grow" ? grow_help : main_help);
      return 0;
    }
    if (a.command == "run") {
      if (a.help) return std::cout << run_help, 0;
      set_threads(a);
      return run(a);
    }
    if (a.command == "study") {
      if (a.help) return std::cout << study_help, 0;
      set_threads(a);
      return study(a);
    }
    if (a.command == "grow") {
      if (a.help) return std::cout << grow_help, 0;
      set_threads(a);
      return grow(a);
    }
    throw pum::InputError(a.command, "unknown command; expected run, study, grow or help");
  } catch (const pum::InputError& e) {
    std::cerr << "pum: error: " << e.what() << "\n";
    return 2;
  } catch (const pum::NumericalError& e) {
    std::cerr << "pum: numerical failure: " << e.what() << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    // Sizes that can exceed the machine are estimated and refused before allocating (exit 2);
    // what is left is a size the estimates missed: say so as a numerical failure with context.
    std::cerr << "pum: numerical failure: out of memory (std::bad_alloc): the problem is too large for this "
                 "machine; reduce nodes, integration cells, output.resolution or use output.condition \"none\"\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "pum: internal error: " << e.what() << "\n";
    return 4;
  }
}
