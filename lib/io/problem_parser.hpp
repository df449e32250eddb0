#pragma once
// JSON problem files -> ProblemSpec, and back (docs/problem-format.md). The parser is the only
// place that reads problem JSON: it rejects unknown keys, wrong types, out-of-range values and
// keys that do not apply to the chosen kind, always with the JSON path (InputError::path()) and a
// message saying what was expected and what it got, e.g.
//   pu.order: expected an integer 0..3, got "two"
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "geometry/domain.hpp"
#include "problem/problem_spec.hpp"

namespace pum {

/// Parses and validates a problem, filling in every default (integration cells stay 0 only for
/// csv nodes, see ProblemSpec::integration). Checks the polygon and the boundary part names
/// against the domain and that the nodes.file of csv nodes can be opened.
/// Throws InputError(path, message).
ProblemSpec parse_problem(const nlohmann::json& problem);

/// The fully resolved problem: every section, every default, only the keys that apply to the
/// chosen kinds, so that parse_problem(to_json(spec)) reproduces spec exactly.
nlohmann::json to_json(const ProblemSpec& spec);

/// Reads a JSON file; // and /* */ comments are allowed (problem files start with a comment
/// block). Throws InputError(path, "line L, column C: ...") on a syntax error or if the file
/// cannot be read.
nlohmann::json load_json_file(const std::string& path);

/// The names used in problem files, e.g. spec_name(PuKind::fe_hats) == "fe_hats"
/// (for summaries and file names).
std::string_view spec_name(DomainKind kind);
std::string_view spec_name(NodesKind kind);
std::string_view spec_name(PuKind kind);
std::string_view spec_name(WeightKind kind);
std::string_view spec_name(SupportShape shape);
std::string_view spec_name(DilatationKind kind);
std::string_view spec_name(FeElement element);
std::string_view spec_name(PdeKind kind);
std::string_view spec_name(AnalyticFieldKind kind);
std::string_view spec_name(BoundaryKind kind);
std::string_view spec_name(EssentialMethod method);
std::string_view spec_name(SolverKind kind);
std::string_view spec_name(ConditionMode estimate);

}  // namespace pum
