#pragma once
// The convergence tests' one way to run a problem: as `pum run` does, without output files and
// without the condition estimate (not asserted here, and the largest cost on fine grids).
//
// Every run is also a regression check (issue 9): tests/data/convergence_regression.jsonl holds
// the DOFs and errors each of these problems gave before the pipeline was made generic, and a
// recorded problem must give them again to 1e-10 relative. Problems added since are not recorded.
#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "io/problem_parser.hpp"
#include "io/runner.hpp"

namespace pum::test {

/// problem.dump() -> {"dofs", "errors"} as recorded.
inline const std::map<std::string, nlohmann::json>& recorded_results() {
  static const std::map<std::string, nlohmann::json> records = [] {
    std::map<std::string, nlohmann::json> m;
    std::ifstream in(std::string(PUM_SOURCE_DIR) + "/tests/data/convergence_regression.jsonl");
    std::string line;
    while (std::getline(in, line))
      if (!line.empty()) {
        const nlohmann::json r = nlohmann::json::parse(line);
        m[r["problem"].dump()] = r;
      }
    return m;
  }();
  return records;
}

inline nlohmann::json solve(nlohmann::json problem) {
  problem["output"] = {{"vtu", false}, {"condition", "none"}};
  nlohmann::json r = run_problem(parse_problem(problem));
  const auto& records = recorded_results();
  if (const auto it = records.find(problem.dump()); it != records.end() && !r["errors"].is_null()) {
    const nlohmann::json& before = it->second;
    INFO("regression of " << problem.dump());
    CHECK(r["dofs"] == before["dofs"]);
    for (const char* norm : {"l2", "h1", "energy"}) {
      const double now = r["errors"][norm].get<double>(), then = before["errors"][norm].get<double>();
      INFO(norm << ": " << now << ", recorded " << then);
      CHECK(std::abs(now - then) <= 1e-10 * std::abs(then) + 1e-11);  // + round-off floor (patch tests)
    }
  }
  return r;
}

}  // namespace pum::test
