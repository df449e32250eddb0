#include "io/parse_sections.hpp"

#include "io/parse_helpers.hpp"

namespace pum::parse {

SolverOptions parse_solver(const json& value) {
  const Section s(value, "solver");
  SolverOptions o;
  o.kind = s.kind("kind", solver_kinds, o.kind);
  s.check_keys({{"kind", {}}, {"spqr_tolerance", {"automatic", "spqr"}}}, name_in(solver_kinds, o.kind));
  if (const json* v = s.get("spqr_tolerance"))
    o.spqr_tolerance = read_finite(*v, s.path("spqr_tolerance"));
  return o;
}

OutputSpec parse_output(const json& value) {
  const Section s(value, "output");
  s.check_keys({{"vtu", {}}, {"resolution", {}}, {"condition", {}}});
  OutputSpec o;
  if (const json* v = s.get("vtu")) o.vtu = read_bool(*v, s.path("vtu"));
  if (const json* v = s.get("resolution"))
    o.resolution = read_index_pair(*v, s.path("resolution"), "[nx, ny]", 2, 10'000);
  // Every sample holds ~14 numbers per part, written as ~20 characters each: 4·10⁶ samples are
  // ~1 GB of VTU text, built in memory before it is written.
  constexpr Index max_samples = 4'000'000;
  if (o.resolution[0] * o.resolution[1] > max_samples)
    throw InputError(s.path("resolution"), "[" + std::to_string(o.resolution[0]) + ", " +
                                               std::to_string(o.resolution[1]) + "] is " +
                                               std::to_string(o.resolution[0] * o.resolution[1]) +
                                               " samples, more than " + std::to_string(max_samples) +
                                               " (about 1 GB of VTU text, held in memory): e.g. [2000, 2000]");
  o.condition = s.kind("condition", condition_estimates, o.condition);
  return o;
}

json solver_json(const SolverOptions& spec) {
  json solver;
  solver["kind"] = name_in(solver_kinds, spec.kind);
  if (spec.kind == SolverKind::automatic || spec.kind == SolverKind::spqr) solver["spqr_tolerance"] = spec.spqr_tolerance;
  return solver;
}

json output_json(const OutputSpec& spec) {
  return {{"vtu", spec.vtu},
          {"resolution", json::array({spec.resolution[0], spec.resolution[1]})},
          {"condition", name_in(condition_estimates, spec.condition)}};
}

}  // namespace pum::parse
