// The corner handbook function r^{2/3} sin(2θ/3) of the L-shape (−1,1)² \ [0,1)×(−1,0]: known
// values, derivatives against central differences, zero Laplacian, continuity where atan2 jumps
// (inside the domain), the branch cut outside, finite output at the corner, rotated corners.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "basis_checks.hpp"
#include "core/errors.hpp"
#include "enrichment/corner_singular_basis.hpp"

using namespace pum;
using std::numbers::pi;

namespace {
/// The L-shape's re-entrant corner at the origin, first edge along +x: domain θ ∈ (0, 3π/2).
const CornerSingularBasis l_corner(Vec2::Zero(), 0.0);

Vec2 polar_point(double r, double theta) { return r * Vec2(std::cos(theta), std::sin(theta)); }

/// Random points of the L-shape (−1,1)² \ [0,1)×(−1,0] with r ≥ r_min.
std::vector<Vec2> l_shape_points(int count, double r_min, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec2> x;
  while (static_cast<int>(x.size()) < count) {
    const Vec2 p(u(rng), u(rng));
    if ((p.x() >= 0.0 && p.y() <= 0.0) || p.norm() < r_min) continue;
    x.push_back(p);
  }
  return x;
}
}  // namespace

TEST_CASE("corner function: values at known points", "[enrichment][corner]") {
  CHECK(l_corner.size() == 2);
  CHECK(CornerSingularBasis(Vec2::Zero(), 0.0, 1.5 * pi, false).size() == 1);
  CHECK(l_corner.exponent() == Approx(2.0 / 3.0).epsilon(1e-15));
  BasisEvaluation e;
  l_corner.evaluate(polar_point(1.0, 0.75 * pi), Vec2(5, 5), 3.0, Derivatives::values, e);
  CHECK(e.values[0] == 1.0);
  CHECK(e.values[1] == Approx(1.0).epsilon(1e-14));  // sin(π/2)
  CHECK(l_corner.value(Vec2(0.0, 1.0)) == Approx(std::sqrt(3.0) / 2).epsilon(1e-14));  // θ = π/2: sin(π/3)
  CHECK(l_corner.value(Vec2(-8.0, 0.0)) == Approx(4.0 * std::sqrt(3.0) / 2).epsilon(1e-14));  // 8^{2/3} sin(2π/3)
  // Homogeneous on both edges of the corner: θ = 0 (+x) and θ = 3π/2 (−y).
  CHECK(std::abs(l_corner.value(Vec2(0.7, 0.0))) < 1e-15);
  CHECK(std::abs(l_corner.value(Vec2(0.0, -0.7))) < 1e-15);
  CHECK(l_corner.angle(Vec2(0.0, -1.0)) == Approx(1.5 * pi).epsilon(1e-15));
  // Independent of the node centre and scale.
  BasisEvaluation other;
  const Vec2 x(-0.3, 0.45);
  l_corner.evaluate(x, Vec2::Zero(), 1.0, Derivatives::hessians, e);
  l_corner.evaluate(x, Vec2(-0.5, 0.5), 0.25, Derivatives::hessians, other);
  CHECK((e.values - other.values).norm() == 0.0);
  CHECK((e.hessians - other.hessians).norm() == 0.0);
}

TEST_CASE("corner function: gradients and Hessians match central differences, zero Laplacian", "[enrichment][corner]") {
  const bool constant = GENERATE(true, false);
  const CornerSingularBasis basis(Vec2::Zero(), 0.0, 1.5 * pi, constant);
  double worst = 0.0, laplacian = 0.0;
  BasisEvaluation e;
  for (const Vec2& x : l_shape_points(40, 0.05, 21u)) {
    worst = std::max(worst, test::max_derivative_error(basis, x, Vec2::Zero(), 1.0, 1e-4));
    basis.evaluate(x, Vec2::Zero(), 1.0, Derivatives::hessians, e);
    const int k = basis.size() - 1;
    laplacian = std::max(laplacian, std::abs(e.hessians(k, 0) + e.hessians(k, 2)) /
                                        std::max(std::abs(e.hessians(k, 0)), std::abs(e.hessians(k, 2))));
  }
  INFO("worst = " << worst << ", laplacian = " << laplacian);
  CHECK(worst < 1e-6);
  CHECK(laplacian < 1e-10);
  // The Laplacian of the values themselves (5-point stencil), independent of the analytic Hessian.
  const double h = 1e-4;
  for (const Vec2& x : {Vec2(-0.5, 0.5), Vec2(0.3, 0.6), Vec2(-0.6, -0.4)}) {
    const double lap = (l_corner.value(x + Vec2(h, 0)) + l_corner.value(x - Vec2(h, 0)) + l_corner.value(x + Vec2(0, h)) +
                        l_corner.value(x - Vec2(0, h)) - 4 * l_corner.value(x)) / (h * h);
    BasisEvaluation ex;
    l_corner.evaluate(x, Vec2::Zero(), 1.0, Derivatives::hessians, ex);
    CHECK(std::abs(lap) < 1e-5 * ex.hessians.row(1).norm());
  }
}

TEST_CASE("corner function: continuous across the negative x axis, branch cut outside the domain", "[enrichment][corner]") {
  // atan2 jumps on the negative x axis, which lies inside the L-shape (θ = π): g and ∇g must not.
  BasisEvaluation above, below;
  for (double x : {-0.01, -0.5, -1.0}) {
    l_corner.evaluate(Vec2(x, 1e-13), Vec2::Zero(), 1.0, Derivatives::hessians, above);
    l_corner.evaluate(Vec2(x, -1e-13), Vec2::Zero(), 1.0, Derivatives::hessians, below);
    CHECK(std::abs(above.values[1] - below.values[1]) < 1e-10);
    CHECK((above.gradients.row(1) - below.gradients.row(1)).norm() < 1e-9 * above.gradients.row(1).norm());
    CHECK((above.hessians.row(1) - below.hessians.row(1)).norm() < 1e-9 * above.hessians.row(1).norm());
  }
  // The cut is on the exterior bisector θ = 7π/4 (direction (1, −1)), in the removed quadrant.
  const double just_inside = l_corner.angle(polar_point(1.0, -0.25 * pi + 1e-9));
  const double across = l_corner.angle(polar_point(1.0, -0.25 * pi - 1e-9));
  CHECK(just_inside == Approx(-0.25 * pi).margin(1e-8));
  CHECK(across == Approx(1.75 * pi).margin(1e-8));
}

TEST_CASE("corner function: finite at the corner", "[enrichment][corner]") {
  BasisEvaluation e;
  for (const Vec2& x : {Vec2(0.0, 0.0), Vec2(1e-300, 0.0), Vec2(-1e-200, 1e-200)}) {
    l_corner.evaluate(x, Vec2::Zero(), 1.0, Derivatives::hessians, e);
    CHECK(e.values.allFinite());
    CHECK(e.gradients.allFinite());
    CHECK(e.hessians.allFinite());
    CHECK(e.values[1] == 0.0);
    CHECK(e.gradients.norm() == 0.0);
  }
  l_corner.evaluate(Vec2(1e-12, 1e-12), Vec2::Zero(), 1.0, Derivatives::hessians, e);
  CHECK(e.hessians.allFinite());
}

TEST_CASE("corner function: a rotated and translated corner, and the crack tip", "[enrichment][corner]") {
  // The same L-shape rotated by π/2 about the origin and moved to c = (0.5, 0.5): first edge along +y.
  const Vec2 c(0.5, 0.5);
  const CornerSingularBasis rotated(c, 0.5 * pi);
  for (const Vec2& x : l_shape_points(20, 0.01, 4u)) {
    const Vec2 y = c + Vec2(-x.y(), x.x());
    CHECK(rotated.value(y) == Approx(l_corner.value(x)).epsilon(1e-12).margin(1e-15));
  }
  double worst = 0.0;
  for (const Vec2& x : l_shape_points(20, 0.05, 8u)) worst = std::max(worst, test::max_derivative_error(rotated, c + Vec2(-x.y(), x.x()), c, 1.0, 1e-4));
  CHECK(worst < 1e-6);
  // ω = 2π: the crack-tip function r^{1/2} sin(θ/2), crack along the negative x axis when θ0 = −π.
  const CornerSingularBasis tip(Vec2::Zero(), -pi, 2 * pi);
  CHECK(tip.exponent() == Approx(0.5).epsilon(1e-15));
  CHECK(tip.value(Vec2(0.0, 4.0)) == Approx(2.0 * std::sin(0.75 * pi)).epsilon(1e-14));  // θ = 3π/2 from −x
  CHECK(tip.value(Vec2(4.0, 0.0)) == Approx(2.0).epsilon(1e-14));                          // θ = π
}

TEST_CASE("corner function: invalid input", "[enrichment][corner]") {
  CHECK_THROWS_AS(CornerSingularBasis(Vec2::Zero(), 0.0, 0.0), InputError);
  CHECK_THROWS_AS(CornerSingularBasis(Vec2::Zero(), 0.0, 7.0), InputError);
  CHECK_THROWS_AS(CornerSingularBasis(Vec2(std::nan(""), 0.0), 0.0), InputError);
}
