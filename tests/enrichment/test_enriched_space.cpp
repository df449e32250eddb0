// An enriched space reproduces its enrichment functions (issue 5): FE hats × polynomials of
// degree 2 contain every quadratic, and FE hats with the corner function on the nodes around the
// L-shape's re-entrant corner contain r^{2/3} sin(2θ/3) wherever those nodes' hats sum to one.
// Checked by least-squares fits of the space's shape functions at many points; the unenriched
// space fails each fit by orders of magnitude, so the checks can fail.
#include <catch2/catch.hpp>
#include <Eigen/Dense>
#include <algorithm>
#include <functional>
#include <random>

#include "enrichment/corner_singular_basis.hpp"
#include "enrichment/harmonic_basis.hpp"
#include "enrichment/node_selection.hpp"
#include "enrichment/polynomial_basis.hpp"
#include "pu/fe_hats.hpp"
#include "space/approximation_space.hpp"
#include "space_fit.hpp"

using namespace pum;

namespace {

using test::fit_residual;

std::vector<Vec2> random_points(const Box& box, int count, unsigned seed, const std::function<bool(const Vec2&)>& keep) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x;
  while (static_cast<int>(x.size()) < count) {
    const Vec2 p(box.lo.x() + box.width() * u(rng), box.lo.y() + box.height() * u(rng));
    if (keep(p)) x.push_back(p);
  }
  return x;
}

}  // namespace

TEST_CASE("FE hats × PolynomialBasis(2) reproduce a quadratic exactly", "[enrichment][space]") {
  const auto element = GENERATE(FeElement::p1_triangle, FeElement::q1_quadrilateral);
  const auto family = GENERATE(PolynomialFamily::monomial, PolynomialFamily::legendre);
  const Box unit{Vec2(0.0, 0.0), Vec2(1.0, 1.0)};
  const auto pu = std::make_shared<const FiniteElementHats>(unit, 4, 4, element);
  const auto basis = std::make_shared<const PolynomialBasis>(2, family);
  const ApproximationSpace enriched(pu, assign_basis(pu->node_count(), nodes_inside_box(*pu, unit), basis));
  REQUIRE(enriched.dof_count() == 25 * 6);
  const ApproximationSpace plain(pu);
  const auto quadratic = [](const Vec2& x) {
    return 1.0 + 2.0 * x.x() - 3.0 * x.y() + x.x() * x.x() - 0.5 * x.x() * x.y() + 2.0 * x.y() * x.y();
  };
  const auto x = random_points(unit, 400, 17u, [](const Vec2&) { return true; });
  const double r_enriched = fit_residual(enriched, x, quadratic), r_plain = fit_residual(plain, x, quadratic);
  INFO("r_enriched = " << r_enriched << ", r_plain = " << r_plain);
  CHECK(r_enriched < 1e-10);
  CHECK(r_plain > 1e-3);
}

TEST_CASE("FE hats × HarmonicBasis(3) reproduce a harmonic cubic exactly", "[enrichment][space]") {
  const Box unit{Vec2(0.0, 0.0), Vec2(1.0, 1.0)};
  const auto pu = std::make_shared<const FiniteElementHats>(unit, 4, 4, FeElement::q1_quadrilateral);
  const ApproximationSpace enriched(
      pu, assign_basis(pu->node_count(), nodes_inside_box(*pu, unit), std::make_shared<const HarmonicBasis>(3)));
  const auto harmonic = [](const Vec2& x) {  // Re z³ + Im z² + 2
    return x.x() * x.x() * x.x() - 3 * x.x() * x.y() * x.y() + 2 * x.x() * x.y() + 2.0;
  };
  const auto x = random_points(unit, 400, 19u, [](const Vec2&) { return true; });
  const double r = fit_residual(enriched, x, harmonic);
  INFO("r = " << r);
  CHECK(r < 1e-10);
}

TEST_CASE("corner-enriched FE hats reproduce r^{2/3} sin(2θ/3) where the enriched hats sum to one", "[enrichment][space]") {
  const auto element = GENERATE(FeElement::p1_triangle, FeElement::q1_quadrilateral);
  // The L-shape (−1,1)² \ [0,1)×(−1,0] inside the meshed square; nodes of the removed quadrant stay
  // in the PU (a fit only sees points of the L).
  const Box square{Vec2(-1.0, -1.0), Vec2(1.0, 1.0)};
  const auto pu = std::make_shared<const FiniteElementHats>(square, 4, 4, element);
  const auto corner = std::make_shared<const CornerSingularBasis>(Vec2::Zero(), 0.0);
  const auto g = [&corner](const Vec2& x) { return corner->value(x); };
  const auto near = nodes_inside_circle(*pu, Vec2::Zero(), 0.75);  // the 9 nodes of [−0.5, 0.5]²
  REQUIRE(near.size() == 9);
  const ApproximationSpace enriched(pu, assign_basis(pu->node_count(), near, corner));
  REQUIRE(enriched.dof_count() == 25 + 9);
  const auto in_l = [](const Vec2& p) { return !(p.x() >= 0.0 && p.y() <= 0.0) && p.norm() > 1e-3; };
  const Box inner{Vec2(-0.5, -0.5), Vec2(0.5, 0.5)};
  const auto x = random_points(inner, 300, 23u, in_l);
  // The enriched hats sum to one on [−0.5, 0.5]²: every cell there has only enriched vertices.
  PuEvaluation ev;
  for (const Vec2& p : x) {
    pu->evaluate(p, Derivatives::values, ev);
    double sum = 0.0;
    for (Index a = 0; a < ev.size(); ++a)
      if (std::binary_search(near.begin(), near.end(), ev.nodes[static_cast<std::size_t>(a)])) sum += ev.values[a];
    REQUIRE(sum == Approx(1.0).epsilon(1e-14));
  }
  const double r_enriched = fit_residual(enriched, x, g);
  const double r_plain = fit_residual(ApproximationSpace(pu), x, g);
  // Outside that region the enriched space only approximates g.
  const double r_whole = fit_residual(enriched, random_points(square, 600, 29u, in_l), g);
  INFO("r_enriched = " << r_enriched << ", r_plain = " << r_plain << ", r_whole = " << r_whole);
  CHECK(r_enriched < 1e-10);
  CHECK(r_plain > 1e-3);
  CHECK(r_whole > 1e-4);
}
