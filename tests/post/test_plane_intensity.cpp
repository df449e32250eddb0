// K_I, K_II and J by the interaction integral (post/stress_intensity.hpp, plane_intensity) on the
// exact Williams field alone: K back to 1e-10 (the issue asks 1e-6) for pure and mixed modes, a
// rotated tip, plane strain and plane stress, on every ring; J = (K_I² + K_II²)/E'.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "enrichment/crack_tip_enrichment.hpp"
#include "pu/fe_hats.hpp"
#include "space/approximation_space.hpp"
#include "post/stress_intensity.hpp"
#include "post/williams_field.hpp"
#include "space_fit.hpp"

using namespace pum;

namespace {

constexpr double pi = std::numbers::pi;

/// The Williams field plus a rigid rotation and a T-stress (σ₁₁ = T in the tip frame), the other
/// traction-free fields of the Williams expansion's r⁰ order: neither carries K (their mixed
/// terms with the auxiliary field integrate to 0 over a ring). A uniform σ₂₂ or σ₁₂ would load the
/// faces and is not admissible.
Eigen::Matrix2d gradient_with_extras(const WilliamsField& f, const Vec2& x, double t_stress) {
  const Eigen::Matrix2d g = evaluate_williams(f, x).gradient;
  const double e = f.material.youngs_modulus, nu = f.material.poisson_ratio;
  const bool strain = f.material.condition == PlaneCondition::strain;
  const double e11 = strain ? (1.0 - nu * nu) * t_stress / e : t_stress / e;
  const double e22 = strain ? -nu * (1.0 + nu) * t_stress / e : -nu * t_stress / e;
  Eigen::Matrix2d r, local;
  r.col(0) = f.direction;
  r.col(1) = Vec2(-f.direction.y(), f.direction.x());
  local << e11, -0.4 * t_stress, 0.4 * t_stress, e22;  // + a rigid rotation
  return g + r * local * r.transpose();
}

}  // namespace

TEST_CASE("the interaction integral recovers K_I and K_II of the Williams field on every ring", "[stress_intensity][plane]") {
  struct Case {
    double k_i, k_ii, angle;
    PlaneCondition condition;
  };
  for (const Case& c : {Case{1.0, 0.0, 0.0, PlaneCondition::strain}, Case{0.0, 1.0, 0.0, PlaneCondition::strain},
                        Case{1.0, 1.0, 0.0, PlaneCondition::strain}, Case{1.0, 1.0, pi / 6.0, PlaneCondition::strain},
                        Case{2.0, -0.5, pi / 6.0, PlaneCondition::stress}, Case{0.0, 1.0, -2.0, PlaneCondition::stress}}) {
    const WilliamsField f{Vec2(0.1, 0.2), Vec2(std::cos(c.angle), std::sin(c.angle)), c.k_i, c.k_ii,
                          {1.7, 0.3, c.condition}};
    const CrackTipFrame tip{f.tip, f.direction};
    InteractionIntegralOptions options;
    options.radii = {0.05, 0.3, 0.9};
    for (const double extras : {0.0, 0.8}) {
      INFO("K_I " << c.k_i << ", K_II " << c.k_ii << ", angle " << c.angle << ", T " << extras);
      const PlaneTipIntensity k = plane_intensity([&](const Vec2& x) { return gradient_with_extras(f, x, extras); }, tip,
                                                  f.material, options);
      REQUIRE(k.rings.size() == 3);
      for (const PlaneRingIntensity& ring : k.rings) {
        CHECK(ring.inner_radius == Approx(0.5 * ring.outer_radius));
        CHECK(std::abs(ring.k_i - c.k_i) < 1e-10);
        CHECK(std::abs(ring.k_ii - c.k_ii) < 1e-10);
      }
      CHECK(std::abs(k.k_i - c.k_i) < 1e-10);
      CHECK(std::abs(k.k_ii - c.k_ii) < 1e-10);
      CHECK(k.spread < 1e-10);
      const double e_prime = c.condition == PlaneCondition::strain ? 1.7 / (1.0 - 0.09) : 1.7;
      const double j = (c.k_i * c.k_i + c.k_ii * c.k_ii) / e_prime;
      CHECK(std::abs(k.j_from_k - j) < 1e-10 * j);
      // J by its own domain integral: the T-stress adds nothing either (its cross terms with the
      // Williams field integrate to 0 over a ring and its own term is that of a uniform field).
      CHECK(std::abs(k.j - j) < 1e-10 * j);
      for (const PlaneRingIntensity& ring : k.rings) CHECK(std::abs(ring.j - j) < 1e-10 * j);
    }
  }
}

TEST_CASE("K_I and K_II of a discrete field: the branch functions on every node reproduce the Williams field",
          "[stress_intensity][plane]") {
  // FE hats × the four elastic branch functions span Σ φ_i F_k = F_k: the Williams field is in the
  // space, its coefficients from least squares on sample points, and the space overload (the
  // gradients of u_h, threaded) returns its K.
  const double angle = pi / 6.0;
  const CrackTip frame{Vec2(0.05, -0.02), Vec2(std::cos(angle), std::sin(angle)), {}};
  const WilliamsField f{frame.point, frame.direction, 0.8, -0.6, {2.0, 0.25, PlaneCondition::strain}};
  auto pu = std::make_shared<FiniteElementHats>(Box{Vec2(-1.0, -1.0), Vec2(1.0, 1.0)}, 4, 4, FeElement::q1_quadrilateral);
  const auto basis = std::make_shared<CrackTipBasis>(frame, BranchFunctions::elastic);
  const ApproximationSpace space(pu, std::vector<std::shared_ptr<const LocalBasis>>(
                                         static_cast<std::size_t>(pu->node_count()), basis));
  const testing::SpaceFit fit = testing::fit_two_components(
      space, Box{Vec2(-1.0, -1.0), Vec2(1.0, 1.0)}, 23, 0.03, [&](const Vec2& x) { return evaluate_williams(f, x).displacement; });
  REQUIRE(fit.relative_residual < 1e-12);
  const Eigen::MatrixXd& c = fit.coefficients;
  InteractionIntegralOptions options;
  options.radii = {0.2, 0.5};
  const PlaneTipIntensity k = plane_intensity(space, c, CrackTipFrame{frame.point, frame.direction}, f.material, options);
  CHECK(std::abs(k.k_i - 0.8) < 1e-10);
  CHECK(std::abs(k.k_ii + 0.6) < 1e-10);
  CHECK(k.spread < 1e-10);
  CHECK_THROWS_AS(plane_intensity(space, c.leftCols(1), CrackTipFrame{frame.point, frame.direction}, f.material, options),
                  InputError);
}

TEST_CASE("plane interaction-integral options and material out of range are typed errors", "[stress_intensity][plane]") {
  const CrackTipFrame tip{Vec2(0.0, 0.0), Vec2(1.0, 0.0)};
  const auto g = [](const Vec2&) { return Eigen::Matrix2d::Identity().eval(); };
  InteractionIntegralOptions options;
  ElasticMaterial material;
  CHECK_THROWS_AS(plane_intensity(g, tip, material, options), InputError);  // no radii
  options.radii = {0.5};
  material.poisson_ratio = 0.5;
  CHECK_THROWS_WITH(plane_intensity(g, tip, material, options), Catch::Contains("nu"));
  material.poisson_ratio = 0.3;
  material.youngs_modulus = -1.0;
  CHECK_THROWS_WITH(plane_intensity(g, tip, material, options), Catch::Contains("E"));
  material.youngs_modulus = 1.0;
  CHECK_THROWS_AS(plane_intensity([](const Vec2&) { return Eigen::Matrix2d::Constant(std::nan("")).eval(); }, tip,
                                  material, options),
                  NumericalError);
}

TEST_CASE("a requested ring that crosses the boundary or another crack is reported", "[stress_intensity][plane]") {
  const Domain square = Domain::rectangle(Box{Vec2(-1.0, -1.0), Vec2(1.0, 1.0)});
  const CrackTipFrame tip{Vec2(0.5, 0.0), Vec2(1.0, 0.0)};
  const double clearance = ring_clearance(tip, square, 1.5, {});
  CHECK(clearance == Approx(0.5));
  CHECK_NOTHROW(check_ring_radii(default_ring_radii(clearance), clearance, tip));
  CHECK_THROWS_WITH(check_ring_radii({0.2, 0.6}, clearance, tip),
                    Catch::Contains("radii") && Catch::Contains("radius 0.6") && Catch::Contains("(at 0.5"));
  // Another crack 0.3 away.
  const double near_crack = ring_clearance(tip, square, 1.5, {{Vec2(0.5, 0.3), Vec2(0.2, 0.6)}});
  CHECK(near_crack == Approx(0.3));
  CHECK_THROWS_AS(check_ring_radii({0.35}, near_crack, tip), InputError);
}
