#pragma once
// The convergence tests' one way to run a problem: as `pum run` does, without output files and
// without the condition estimate (not asserted here, and the largest cost on fine grids).
#include <nlohmann/json.hpp>

#include "io/problem_parser.hpp"
#include "io/runner.hpp"

namespace pum::test {

inline nlohmann::json solve(nlohmann::json problem) {
  problem["output"] = {{"vtu", false}, {"condition", "none"}};
  return run_problem(parse_problem(problem));
}

}  // namespace pum::test
