// The dependency check on the Gram matrix the assembly sums (Assembler::collect_gram, issue 15
// item 4): the matrix is the lower triangle of BᵀB of the dependency check's own B, and the check
// decides exactly what it decides on B — the dependent set, the screen's outcome — while skipping
// B wherever the local check and a passing screen suffice.
#include <catch2/catch.hpp>

#include "assembly/assembler.hpp"
#include "enrichment/composite_basis.hpp"
#include "enrichment/polynomial_basis.hpp"
#include "geometry/domain.hpp"
#include "pu/fe_hats.hpp"
#include "pu/fe_quadrature.hpp"
#include "pu/shepard.hpp"
#include "quadrature/cell_quadrature.hpp"
#include "space/linear_dependency.hpp"

using namespace pum;

namespace {

const Box unit{Vec2(0, 0), Vec2(1, 1)};

ApproximationSpace uniform_space(std::shared_ptr<const PartitionOfUnity> pu, std::shared_ptr<const LocalBasis> basis) {
  return ApproximationSpace(pu, std::vector<std::shared_ptr<const LocalBasis>>(static_cast<std::size_t>(pu->node_count()), basis));
}

std::shared_ptr<const Shepard> shepard_pu() {
  const NodeCloud nodes = regular_grid(unit, 6, 6);
  return std::make_shared<const Shepard>(Supports{nodes, dilatation_from_spacing(nodes, 2.5, 0.2), SupportShape::circle},
                                         WeightParams{});
}

std::vector<QuadratureCell> background_cells() {
  IntegrationOptions o;
  o.cells_x = o.cells_y = 5;
  o.degree = 10;
  return background_cell_quadrature(Domain::rectangle(unit), o);
}

/// The Gram matrix as the pipeline sums it: an assembly pass over `cells` with collection on
/// (no terms: only the evaluations and the Gram blocks).
SparseMatrix assembled_gram(const ApproximationSpace& space, const std::vector<QuadratureCell>& cells) {
  Assembler<double> assembler(space, 1);
  assembler.collect_gram(true);
  assembler.integrate(cells, std::span<const Integrand<double>* const>{});
  return assembler.take_gram();
}

}  // namespace

TEST_CASE("the assembly's Gram matrix is the lower triangle of the dependency check's BᵀB", "[assembly][dependency]") {
  const ApproximationSpace space =
      uniform_space(shepard_pu(), std::make_shared<const PolynomialBasis>(2, PolynomialFamily::legendre, true));
  const auto cells = background_cells();
  const SparseMatrix m = assembled_gram(space, cells);
  Eigen::VectorXd norms;
  const SparseMatrix b = weighted_evaluation_matrix(space, cells, norms);
  const Eigen::MatrixXd reference = Eigen::MatrixXd(SparseMatrix(b.transpose() * b)).triangularView<Eigen::Lower>();
  REQUIRE(m.rows() == space.dof_count());
  const double scale = reference.cwiseAbs().maxCoeff();
  CHECK((Eigen::MatrixXd(m) - reference).cwiseAbs().maxCoeff() <= 1e-13 * scale);  // the lower triangle only
  CHECK((Eigen::VectorXd(m.diagonal()).cwiseSqrt() - norms).cwiseAbs().maxCoeff() <= 1e-13 * norms.maxCoeff());
  // Without collection, nothing is summed.
  Assembler<double> plain(space, 1);
  plain.integrate(cells, std::span<const Integrand<double>* const>{});
  CHECK(plain.take_gram().rows() == 0);
}

TEST_CASE("with the Gram matrix the check decides as on B, and skips B where it can", "[assembly][dependency]") {
  const auto cells = background_cells();
  DependencyOptions exact;
  exact.method = DependencyMethod::exact;
  SECTION("Shepard × {1, ξ, η}: the screen passes on the Gram matrix") {
    const ApproximationSpace space =
        uniform_space(shepard_pu(), std::make_shared<const PolynomialBasis>(1, PolynomialFamily::monomial, true));
    REQUIRE(gram_screen_applies(space, cells, exact));
    const SparseMatrix m = assembled_gram(space, cells);
    const DependencyReport on_b = detect_linear_dependencies(space, cells, exact);
    const DependencyReport on_gram = detect_linear_dependencies(space, cells, exact, &m);
    CHECK(on_b.screen == ScreenOutcome::passed);
    CHECK(on_gram.screen == ScreenOutcome::passed);
    CHECK(on_gram.dependent.empty());
    CHECK(on_gram.functions == space.dof_count());
  }
  SECTION("a constant in two bases: found by the local check on the Gram blocks, at every node") {
    const auto doubled = std::make_shared<const CompositeBasis>(std::vector<std::shared_ptr<const LocalBasis>>{
        std::make_shared<const PolynomialBasis>(1, PolynomialFamily::monomial, true), std::make_shared<const ConstantBasis>()});
    const ApproximationSpace space = uniform_space(shepard_pu(), doubled);
    const SparseMatrix m = assembled_gram(space, cells);
    const DependencyReport on_b = detect_linear_dependencies(space, cells, exact);
    const DependencyReport on_gram = detect_linear_dependencies(space, cells, exact, &m);
    REQUIRE(on_gram.dependent.size() == static_cast<std::size_t>(space.node_count()));
    CHECK(on_gram.dependent_dofs() == on_b.dependent_dofs());
    CHECK(on_gram.screen == on_b.screen);
    for (const DependentFunction& d : on_gram.dependent) {
      CHECK(d.found_by == DependencyCheck::local);
      CHECK(d.basis_index == 3);
      CHECK(d.residual < 1e-7);  // r² carries round-off ε: ~1e-8 at most (on B: ~1e-16)
    }
    DependencyOptions local_only = exact;
    local_only.global = false;
    CHECK(detect_linear_dependencies(space, cells, local_only, &m).dependent_dofs() == on_b.dependent_dofs());
  }
  SECTION("Shepard × degree 6: the screen fails on the Gram matrix and the QR on B decides") {
    const ApproximationSpace space =
        uniform_space(shepard_pu(), std::make_shared<const PolynomialBasis>(6, PolynomialFamily::legendre, true));
    const SparseMatrix m = assembled_gram(space, cells);
    DependencyOptions forced = exact;
    forced.screen = true;
    const DependencyReport on_b = detect_linear_dependencies(space, cells, forced);
    const DependencyReport on_gram = detect_linear_dependencies(space, cells, forced, &m);
    REQUIRE(on_b.screen == ScreenOutcome::failed);
    CHECK(on_gram.screen == ScreenOutcome::failed);
    CHECK(!on_gram.dependent.empty());
    CHECK(on_gram.dependent_dofs() == on_b.dependent_dofs());
  }
  SECTION("where the screen must fail or the closed form decides, no Gram matrix is asked for") {
    const auto p1 = std::make_shared<const FiniteElementHats>(unit, 4, 4, FeElement::p1_triangle);
    const auto p1_cells = element_quadrature(*p1, 4);
    const ApproximationSpace p1_linear =
        uniform_space(p1, std::make_shared<const PolynomialBasis>(1, PolynomialFamily::monomial, true));
    CHECK_FALSE(gram_screen_applies(p1_linear, p1_cells, DependencyOptions{}));  // closed form
    CHECK_FALSE(gram_screen_applies(p1_linear, p1_cells, exact));                // case (a)
    CHECK_FALSE(gram_screen_applies(ApproximationSpace(p1), p1_cells, exact));   // plain PU
    DependencyOptions local_only = exact;
    local_only.global = false;
    CHECK(gram_screen_applies(p1_linear, p1_cells, local_only));
  }
}
