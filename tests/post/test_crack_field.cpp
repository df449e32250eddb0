// The antiplane crack-tip field: closed form at known points, Δu = 0 by finite differences (of the
// values, independent of the analytic Hessian), ∂u/∂n = 0 on both faces, the jump 2(K_III/μ)√(2r/π)
// across them, the next term, finite at the tip, and its parameters validated.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "post/analytic_field.hpp"

using namespace pum;

namespace {

constexpr double pi = std::numbers::pi;

AnalyticFieldParams crack_field(double direction, double next_term) {
  AnalyticFieldParams p;
  p.kind = AnalyticFieldKind::crack_antiplane;
  p.tip = Vec2(0.2, -0.1);
  p.direction = direction;
  p.k_iii = 1.7;
  p.mu = 0.8;
  p.next_term = next_term;
  return p;
}

Vec2 at(const AnalyticFieldParams& p, double r, double theta) {
  return p.tip + r * Vec2(std::cos(p.direction + theta), std::sin(p.direction + theta));
}

}  // namespace

TEST_CASE("crack_antiplane: closed form, harmonic, traction-free faces", "[post][crack]") {
  const double direction = GENERATE(0.0, pi / 6, -2.5);
  const double next = GENERATE(0.0, 0.4);
  const AnalyticFieldParams p = crack_field(direction, next);
  const double c = p.k_iii / p.mu * std::sqrt(2.0 / pi);
  for (double theta : {-2.9, -1.2, 0.0, 0.7, 2.2, 3.0}) {
    const double r = 0.3;
    const Vec2 x = at(p, r, theta);
    const FieldValue f = evaluate(p, x);
    CHECK(f.value == Approx(c * std::sqrt(r) * std::sin(theta / 2) + next * std::pow(r, 1.5) * std::sin(1.5 * theta)).margin(1e-14));
    // Five-point Laplacian of the values: O(h²) ≈ 1e-6 relative at r = 0.3.
    const double h = 1e-4;
    const double lap = (evaluate(p, x + Vec2(h, 0)).value + evaluate(p, x - Vec2(h, 0)).value +
                        evaluate(p, x + Vec2(0, h)).value + evaluate(p, x - Vec2(0, h)).value - 4 * f.value) /
                       (h * h);
    CHECK(std::abs(lap) < 1e-5 * f.hessian.cwiseAbs().maxCoeff());
    CHECK(std::abs(f.laplacian()) < 1e-13 * f.hessian.cwiseAbs().maxCoeff());
    // The analytic gradient against central differences.
    const Vec2 fd((evaluate(p, x + Vec2(h, 0)).value - evaluate(p, x - Vec2(h, 0)).value) / (2 * h),
                  (evaluate(p, x + Vec2(0, h)).value - evaluate(p, x - Vec2(0, h)).value) / (2 * h));
    CHECK((fd - f.gradient).norm() < 1e-7 * f.gradient.norm());
  }
  // The faces θ → ±π: zero normal derivative, the jump 2c√r (+ the next term's 2·next·r^{3/2}·(−1)).
  const Vec2 normal(-std::sin(direction), std::cos(direction));
  for (double r : {0.05, 0.4}) {
    const FieldValue upper = evaluate(p, at(p, r, pi - 1e-12)), lower = evaluate(p, at(p, r, -pi + 1e-12));
    CHECK(std::abs(upper.gradient.dot(normal)) < 1e-9 * upper.gradient.norm());
    CHECK(std::abs(lower.gradient.dot(normal)) < 1e-9 * lower.gradient.norm());
    CHECK(upper.value - lower.value == Approx(2 * c * std::sqrt(r) - 2 * next * std::pow(r, 1.5)).epsilon(1e-9));
  }
  // At the tip: 0, finite derivatives.
  const FieldValue tip = evaluate(p, p.tip);
  CHECK(tip.value == 0.0);
  CHECK(tip.gradient.isZero(0.0));
  CHECK(tip.hessian.isZero(0.0));
}

TEST_CASE("crack_antiplane: parameters are validated with their JSON path", "[post][crack]") {
  const auto path_of = [](AnalyticFieldParams p) {
    try {
      evaluate(p, Vec2(0.5, 0.5));
    } catch (const InputError& e) {
      return e.path();
    }
    return std::string("none");
  };
  AnalyticFieldParams p = crack_field(0.0, 0.0);
  CHECK(path_of(p) == "none");
  p.mu = 0.0;
  CHECK(path_of(p) == "exact.mu");
  p = crack_field(0.0, 0.0);
  p.k_iii = std::nan("");
  CHECK(path_of(p) == "exact.k_iii");
  p = crack_field(std::numeric_limits<double>::infinity(), 0.0);
  CHECK(path_of(p) == "exact.direction");
  p = crack_field(0.0, 0.0);
  p.tip = Vec2(std::nan(""), 0.0);
  CHECK(path_of(p) == "exact.tip");
}

TEST_CASE("crack_antiplane_interior: harmonic, traction-free faces, far field, jump, tip field", "[post][crack]") {
  const double direction = GENERATE(0.0, pi / 6);
  AnalyticFieldParams p;
  p.kind = AnalyticFieldKind::crack_antiplane_interior;
  p.centre = Vec2(0.1, -0.2);
  p.direction = direction;
  p.half_length = 0.5;
  p.tau = 1.5;
  p.mu = 0.6;
  const Vec2 e(std::cos(direction), std::sin(direction)), n(-e.y(), e.x());
  const auto local = [&](double xi, double eta) { return Vec2(p.centre + xi * e + eta * n); };
  const double h = 1e-4;
  for (const Vec2& x : {local(0.7, 0.3), local(-0.2, -0.4), local(0.45, 0.05), local(-1.3, 0.8)}) {
    const FieldValue f = evaluate(p, x);
    const Vec2 dx(h, 0.0), dy(0.0, h);
    const Vec2 fd((evaluate(p, x + dx).value - evaluate(p, x - dx).value) / (2 * h),
                  (evaluate(p, x + dy).value - evaluate(p, x - dy).value) / (2 * h));
    CHECK((f.gradient - fd).norm() < 1e-6 * (1.0 + f.gradient.norm()));
    const Vec2 gx = (evaluate(p, x + dx).gradient - evaluate(p, x - dx).gradient) / (2 * h);
    const Vec2 gy = (evaluate(p, x + dy).gradient - evaluate(p, x - dy).gradient) / (2 * h);
    CHECK(std::abs(f.hessian(0) - gx.x()) < 1e-5 * (1.0 + f.hessian.norm()));
    CHECK(std::abs(f.hessian(1) - gx.y()) < 1e-5 * (1.0 + f.hessian.norm()));
    CHECK(std::abs(f.hessian(2) - gy.y()) < 1e-5 * (1.0 + f.hessian.norm()));
    CHECK(std::abs(f.hessian(0) + f.hessian(2)) < 1e-10 * (1.0 + f.hessian.norm()));  // Δu = 0
  }
  // Faces: ∂u/∂η = 0 on both sides, and the jump 2(τ/μ)√(a² − ξ²).
  for (const double xi : {-0.4, 0.0, 0.3}) {
    const FieldValue above = evaluate(p, local(xi, 1e-13)), below = evaluate(p, local(xi, -1e-13));
    CHECK(std::abs(above.gradient.dot(n)) < 1e-6);
    CHECK(std::abs(below.gradient.dot(n)) < 1e-6);
    CHECK(above.value - below.value == Approx(2.0 * p.tau / p.mu * std::sqrt(0.25 - xi * xi)).epsilon(1e-9));
  }
  // Far away u → (τ/μ)·η; ahead of the crack (η = 0, |ξ| > a) u = 0.
  const FieldValue far = evaluate(p, local(30.0, 40.0));
  CHECK(far.value == Approx(p.tau / p.mu * 40.0).epsilon(1e-3));
  CHECK(std::abs(evaluate(p, local(0.8, 0.0)).value) < 1e-15);
  // Near a tip the field is the tip field with K_III = τ√(πa): u ≈ (K/μ)√(2r/π) sin(θ/2).
  const double k = p.tau * std::sqrt(pi * p.half_length), r = 1e-6, theta = 2.0;
  const Vec2 tip = local(0.5, 0.0);
  const double u = evaluate(p, tip + r * (std::cos(theta) * e + std::sin(theta) * n)).value;
  CHECK(u == Approx(k / p.mu * std::sqrt(2.0 * r / pi) * std::sin(theta / 2)).epsilon(1e-5));
  // Finite at the tips themselves.
  CHECK(evaluate(p, tip).gradient.norm() == 0.0);
  AnalyticFieldParams bad = p;
  bad.half_length = 0.0;
  CHECK_THROWS_AS(evaluate(bad, tip), InputError);
}
