// Issue 15 item 4 on crack spaces built from problem files: the default global check (the Gram
// screen, then the dense greedy on the compressed rows or SPQR) removes exactly what SPQR on B
// removes — nothing for the edge crack with the cut-off tip functions (FE P1 and MLS 2), and the
// Heaviside × P1 duplicates when a linear polynomial enrichment overlaps the crack functions.
#include <catch2/catch.hpp>

#include "io/problem_parser.hpp"
#include "problem/build_problem.hpp"
#include "space/linear_dependency.hpp"

using namespace pum;
using nlohmann::json;

namespace {

json edge_crack(json pu, Index n, json functions) {
  return {{"domain", {{"kind", "rectangle"}, {"box", {{-1, -1}, {1, 1}}}}},
          {"nodes", {{"n", {n, n}}}},
          {"pu", pu},
          {"cracks", {{{"points", {{-1, 0}, {0, 0}}}}}},
          {"enrichment", {{"functions", functions}}},
          {"exact", {{"kind", "crack_antiplane"}, {"tip", {0, 0}}, {"direction", 0}, {"k_iii", 1}, {"mu", 1}}},
          {"output", {{"vtu", false}}}};
}

}  // namespace

TEST_CASE("issue 15: crack spaces, the fast global check against SPQR on B", "[io][dependency][crack]") {
  const json cutoff = {{{"kind", "heaviside"}, {"crack", 0}},
                       {{"kind", "crack_tip"}, {"crack", 0}, {"blending", "cutoff"}, {"cutoff_radii", {0, 1}}}};
  struct Case {
    const char* name;
    json problem;
    std::size_t dependent;
  };
  const Case c = GENERATE_COPY(
      Case{"FE P1, cut-off [0, 1]", edge_crack({{"kind", "fe_hats"}}, 8, cutoff), 0},
      Case{"MLS 2, cut-off [0, 1]", edge_crack({{"kind", "mls"}, {"order", 2}}, 6, cutoff), 0},
      Case{"FE P1, jump and tip, and P1 everywhere",
           edge_crack({{"kind", "fe_hats"}}, 6,
                      {{{"kind", "heaviside"}, {"crack", 0}}, {{"kind", "crack_tip"}, {"crack", 0}},
                       {{"kind", "polynomial"}, {"degree", 1}}}),
           3});
  INFO(c.name);
  const BuiltProblem built = build_problem(parse_problem(c.problem));
  const auto& space = *built.discretisation.space;
  const auto cells = built.discretisation.domain_rule();
  DependencyOptions old;
  old.screen = false;
  old.dense_limit = 0;
  old.compress_rows = false;
  const DependencyReport fast = detect_linear_dependencies(space, cells);
  const DependencyReport spqr = detect_linear_dependencies(space, cells, old);
  CHECK(fast.dependent_dofs() == spqr.dependent_dofs());
  CHECK(fast.dependent.size() >= c.dependent);
  if (c.dependent == 0) CHECK(fast.dependent.empty());
  for (std::size_t i = 0; i < fast.dependent.size() && i < spqr.dependent.size(); ++i) {
    const double a = fast.dependent[i].residual, b = spqr.dependent[i].residual;
    if (std::max(a, b) > 1e-10) CHECK(a == Approx(b).epsilon(1e-8));
    else CHECK(std::max(a, b) < 1e-10);
  }
}
