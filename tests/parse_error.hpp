#pragma once
// The message of the InputError that parse_problem throws for a problem, or "" when it parses:
// for tests that check what bad input is told (the JSON path first, then what was expected).
#include <string>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "io/problem_parser.hpp"

namespace pum::testing {

inline std::string parse_error_message(const nlohmann::json& problem) {
  try {
    parse_problem(problem);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace pum::testing
