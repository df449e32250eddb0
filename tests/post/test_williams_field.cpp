// The Williams near-tip field (post/williams_field.hpp) against its own defining properties:
// equilibrium, traction-free faces, the opening and sliding jumps, the K normalisation ahead of
// the tip, and its derivatives against finite differences; in plane strain and plane stress, in
// a rotated frame.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "post/analytic_field.hpp"
#include "post/williams_field.hpp"

using namespace pum;

namespace {

constexpr double pi = std::numbers::pi;

WilliamsField field(double k_i, double k_ii, double angle, PlaneCondition condition) {
  return {Vec2(0.2, -0.1), Vec2(std::cos(angle), std::sin(angle)), k_i, k_ii, {2.5, 0.3, condition}};
}

/// The point at polar (r, θ) in the field's tip frame.
Vec2 at(const WilliamsField& f, double r, double theta) {
  const Vec2 e1 = f.direction.normalized(), e2(-e1.y(), e1.x());
  return f.tip + r * (std::cos(theta) * e1 + std::sin(theta) * e2);
}

}  // namespace

TEST_CASE("Williams field: div sigma = 0 by central differences of the stress and from its Hessians", "[williams]") {
  for (const PlaneCondition condition : {PlaneCondition::strain, PlaneCondition::stress})
    for (const double angle : {0.0, pi / 6.0})
      for (const auto& [k_i, k_ii] : {std::pair{1.0, 0.0}, std::pair{0.0, 1.0}, std::pair{1.3, -0.7}}) {
        const WilliamsField f = field(k_i, k_ii, angle, condition);
        for (const double theta : {-2.5, -1.0, 0.3, 1.7, 2.9}) {
          const Vec2 x = at(f, 0.4, theta);
          const double h = 1e-5;
          Vec2 divergence = Vec2::Zero();
          for (int j = 0; j < 2; ++j) {
            const Vec2 step = h * Vec2::Unit(j);
            const Eigen::Matrix2d ds =
                (evaluate_williams(f, x + step).stress - evaluate_williams(f, x - step).stress) / (2.0 * h);
            divergence += ds.col(j);
          }
          // Relative to the stress gradient's size, |σ|/r.
          const WilliamsValue w = evaluate_williams(f, x);
          const double scale = w.stress.norm() / 0.4;
          CHECK(divergence.norm() < 1e-6 * scale);
          // Navier from the closed-form Hessians (what a source −div σ derived from the field
          // uses): (λ* + μ)∇(div u) + μΔu = 0 to rounding.
          const double lambda = f.material.lame_lambda(), mu = f.material.shear_modulus();
          const Eigen::Vector3d &h0 = w.hessian[0], &h1 = w.hessian[1];
          const Vec2 grad_div(h0[0] + h1[1], h0[1] + h1[2]), laplacian(h0[0] + h0[2], h1[0] + h1[2]);
          CHECK(((lambda + mu) * grad_div + mu * laplacian).norm() < 1e-12 * scale);
        }
      }
}

TEST_CASE("Williams field: the crack faces are traction-free and the jumps have the sign of K", "[williams]") {
  for (const PlaneCondition condition : {PlaneCondition::strain, PlaneCondition::stress}) {
    const WilliamsField f = field(1.3, -0.7, pi / 6.0, condition);
    const Vec2 e1 = f.direction, e2(-e1.y(), e1.x());
    const double mu = f.material.shear_modulus(), kappa = f.material.kolosov();
    for (const double r : {0.01, 0.3, 2.0}) {
      // Just above and just below the crack line (a point on it, after the rotation, could round
      // to either side).
      const Vec2 upper = at(f, r, pi - 1e-13), lower = at(f, r, -pi + 1e-13);
      const WilliamsValue a = evaluate_williams(f, upper), b = evaluate_williams(f, lower);
      const double scale = a.stress.norm();
      CHECK((a.stress * e2).norm() < 1e-9 * scale);
      CHECK((b.stress * e2).norm() < 1e-9 * scale);
      // [[u]] = (κ + 1)/μ · √(r/2π) · (K_II e1 + K_I e2): opening with K_I > 0, the + face sliding
      // forward with K_II > 0.
      const Vec2 jump = a.displacement - b.displacement;
      const double c = (kappa + 1.0) / mu * std::sqrt(r / (2.0 * pi));
      CHECK(std::abs(jump.dot(e2) - c * 1.3) < 1e-9 * c);
      CHECK(std::abs(jump.dot(e1) - c * -0.7) < 1e-9 * c);
    }
  }
  const WilliamsField opening = field(1.0, 0.0, 0.0, PlaneCondition::strain);
  CHECK((evaluate_williams(opening, at(opening, 0.1, pi)).displacement.y() >
         evaluate_williams(opening, at(opening, 0.1, -pi + 1e-13)).displacement.y()));
}

TEST_CASE("Williams field: sigma_22 + i sigma_12 = (K_I + i K_II)/sqrt(2 pi r) ahead of the tip", "[williams]") {
  const WilliamsField f = field(1.3, -0.7, -2.0, PlaneCondition::stress);
  const Vec2 e1 = f.direction, e2(-e1.y(), e1.x());
  for (const double r : {1e-3, 0.5}) {
    const WilliamsValue w = evaluate_williams(f, f.tip + r * e1);
    const double c = std::sqrt(2.0 * pi * r);
    CHECK(std::abs(c * e2.dot(w.stress * e2) - 1.3) < 1e-12);
    CHECK(std::abs(c * e1.dot(w.stress * e2) + 0.7) < 1e-12);
    // σ₁₁ = σ₂₂ on θ = 0 for the leading term.
    CHECK(std::abs(c * e1.dot(w.stress * e1) - 1.3) < 1e-12);
  }
}

TEST_CASE("Williams field: the closed-form displacement matches the polar formula, its derivatives finite differences",
          "[williams]") {
  const WilliamsField f = field(1.3, -0.7, pi / 6.0, PlaneCondition::strain);
  const double mu = f.material.shear_modulus(), kappa = f.material.kolosov();
  const Vec2 e1 = f.direction, e2(-e1.y(), e1.x());
  for (const double theta : {-3.0, -0.4, 0.0, 1.1, 3.1}) {
    const double r = 0.7, c = std::sqrt(r / (2.0 * pi)) / (2.0 * mu), h = 0.5 * theta;
    const double u1 = c * (1.3 * std::cos(h) * (kappa - 1.0 + 2.0 * std::sin(h) * std::sin(h)) -
                           0.7 * std::sin(h) * (kappa + 1.0 + 2.0 * std::cos(h) * std::cos(h)));
    const double u2 = c * (1.3 * std::sin(h) * (kappa + 1.0 - 2.0 * std::cos(h) * std::cos(h)) +
                           0.7 * std::cos(h) * (kappa - 1.0 - 2.0 * std::sin(h) * std::sin(h)));
    const Vec2 x = at(f, r, theta);
    const WilliamsValue w = evaluate_williams(f, x);
    CHECK((w.displacement - (u1 * e1 + u2 * e2)).norm() < 1e-14);
    const double step = 1e-5;
    for (int j = 0; j < 2; ++j) {
      const Vec2 d = step * Vec2::Unit(j);
      const WilliamsValue p = evaluate_williams(f, x + d), m = evaluate_williams(f, x - d);
      CHECK(((p.displacement - m.displacement) / (2.0 * step) - w.gradient.col(j)).norm() < 1e-9);
      for (int i = 0; i < 2; ++i) {
        const Vec2 fd = (p.gradient.row(i) - m.gradient.row(i)).transpose() / (2.0 * step);
        const Eigen::Vector3d& hs = w.hessian[static_cast<std::size_t>(i)];
        const Vec2 exact = j == 0 ? Vec2(hs[0], hs[1]) : Vec2(hs[1], hs[2]);
        CHECK((fd - exact).norm() < 1e-8);
      }
    }
  }
  CHECK(evaluate_williams(f, f.tip).gradient.norm() == 0.0);
}

TEST_CASE("the williams analytic field gives one displacement component per part", "[williams][analytic_field]") {
  AnalyticFieldParams p;
  p.kind = AnalyticFieldKind::williams;
  p.tip = Vec2(0.2, -0.1);
  p.direction = 0.4;
  p.k_i = 1.1;
  p.k_ii = 0.6;
  p.material = {3.0, 0.25, PlaneCondition::stress};
  const std::vector<AnalyticFieldParams> parts = williams_components(p);
  REQUIRE(parts.size() == 2);
  const Vec2 x(0.5, 0.3);
  const WilliamsValue w = evaluate_williams(williams_of(p), x);
  for (int c = 0; c < 2; ++c) {
    const FieldValue f = evaluate(parts[static_cast<std::size_t>(c)], x);
    CHECK(f.value == w.displacement[c]);
    CHECK(f.gradient == Vec2(w.gradient.row(c).transpose()));
    CHECK(f.hessian == w.hessian[static_cast<std::size_t>(c)]);
  }
  p.component = 2;
  CHECK_THROWS_AS(evaluate(p, x), InputError);
  p.component = 0;
  p.material.poisson_ratio = 0.5;  // the one rule of ElasticMaterial::validate: −1 < ν < 1/2
  CHECK_THROWS_WITH(evaluate(p, x), Catch::Contains("exact.nu"));
  p.material.condition = PlaneCondition::strain;
  CHECK_THROWS_WITH(evaluate(p, x), Catch::Contains("exact.nu"));
  p.material.poisson_ratio = 0.3;
  p.material.youngs_modulus = 0.0;
  CHECK_THROWS_WITH(evaluate(p, x), Catch::Contains("exact.E"));
}
