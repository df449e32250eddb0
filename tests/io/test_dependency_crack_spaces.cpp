// Issue 15 item 4 on crack spaces built from problem files: the default global check (the Gram
// screen, then the dense greedy on the compressed rows or SPQR) removes exactly what SPQR on B
// removes — nothing for the edge crack with the cut-off tip functions (FE P1 and MLS 2), and the
// Heaviside × P1 duplicates when a linear polynomial enrichment overlaps the crack functions.
// The Gram matrix the assembly sums for the check on these spaces (one symmetric product per cell,
// lower triangle) is BᵀB of the check's own B, and the check on it decides as on B.
#include <catch2/catch.hpp>

#include "assembly/assembler.hpp"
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

TEST_CASE("crack spaces: the assembly's Gram sum per cell is the lower triangle of BᵀB", "[io][dependency][crack]") {
  const json cutoff = {{{"kind", "heaviside"}, {"crack", 0}},
                       {{"kind", "crack_tip"}, {"crack", 0}, {"blending", "cutoff"}, {"cutoff_radii", {0, 1}}}};
  // MLS: several runs of points with different DOFs per cell (the sum forms one product over
  // their union); FE: one run per element, cut elements split into pieces.
  const json problem = GENERATE_COPY(edge_crack({{"kind", "mls"}, {"order", 2}}, 6, cutoff),
                                     edge_crack({{"kind", "fe_hats"}}, 8, cutoff));
  INFO(problem["pu"].dump());
  const BuiltProblem built = build_problem(parse_problem(problem));
  const auto& space = *built.discretisation.space;
  const auto& cells = built.discretisation.cells;
  Assembler<double> assembler(space, 1);
  assembler.collect_gram(true);
  assembler.integrate(cells, std::span<const Integrand<double>* const>{});
  const SparseMatrix m = assembler.take_gram();
  Eigen::VectorXd norms;
  const SparseMatrix b = weighted_evaluation_matrix(space, cells, norms);
  const SparseMatrix btb = SparseMatrix(b.transpose() * b).pruned();
  REQUIRE(m.rows() == space.dof_count());
  // The lower triangle only, with BᵀB's pattern there, and its values to 1e-12 relative.
  const SparseMatrix lower = btb.triangularView<Eigen::Lower>();
  CHECK(SparseMatrix(m.triangularView<Eigen::StrictlyUpper>()).nonZeros() == 0);
  CHECK(m.nonZeros() == lower.nonZeros());
  CHECK(SparseMatrix(m - lower).norm() <= 1e-12 * lower.norm());
  // The check on the lower triangle, on the full M and on B: the same dependent set (none) and a
  // passing screen.
  const SparseMatrix full = SparseMatrix(m.selfadjointView<Eigen::Lower>());
  const DependencyReport on_lower = detect_linear_dependencies(space, cells, DependencyOptions{}, &m);
  const DependencyReport on_full = detect_linear_dependencies(space, cells, DependencyOptions{}, &full);
  const DependencyReport on_b = detect_linear_dependencies(space, cells, DependencyOptions{});
  CHECK(on_lower.dependent.empty());
  CHECK(on_lower.screen == ScreenOutcome::passed);
  CHECK(on_full.screen == ScreenOutcome::passed);
  CHECK(on_b.screen == ScreenOutcome::passed);
  CHECK(on_full.dependent_dofs() == on_lower.dependent_dofs());
  CHECK(on_b.dependent_dofs() == on_lower.dependent_dofs());
}
