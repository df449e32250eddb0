// Weight functions of Fries & Matthies 2004, §4.5: closed-form values, derivatives against
// finite differences, the limits at q = 0 and Δx = 0, and parameter validation.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/errors.hpp"
#include "pu/weight_function.hpp"

using namespace pum;

namespace {

WeightParams make(WeightKind kind, int k = 1, double c = 0.4) { return WeightParams{kind, k, c}; }

// Every kind with the parameters the PU tests use, plus a higher k for the k-dependent kinds.
std::vector<WeightParams> all_weights() {
  return {make(WeightKind::cubic_spline),     make(WeightKind::quartic_spline),
          make(WeightKind::spline_2k, 1),     make(WeightKind::spline_2k, 3),
          make(WeightKind::singular, 1),      make(WeightKind::singular, 3),
          make(WeightKind::exponential1, 1),  make(WeightKind::exponential1, 2, 0.7),
          make(WeightKind::exponential2, 1),  make(WeightKind::exponential2, 2, 3.0),
          make(WeightKind::exponential3)};
}

}  // namespace

TEST_CASE("weight functions: closed-form values", "[pu][weight]") {
  const double q = 0.3;
  CHECK(evaluate_weight(make(WeightKind::cubic_spline), 0.0).w == Approx(2.0 / 3.0).epsilon(1e-15));
  CHECK(evaluate_weight(make(WeightKind::cubic_spline), 0.5).w == Approx(1.0 / 6.0).epsilon(1e-15));
  CHECK(evaluate_weight(make(WeightKind::cubic_spline), 0.75).w == Approx(4.0 / 3.0 * std::pow(0.25, 3)).epsilon(1e-14));
  CHECK(evaluate_weight(make(WeightKind::quartic_spline), q).w ==
        Approx(1 - 6 * q * q + 8 * q * q * q - 3 * q * q * q * q).epsilon(1e-15));
  CHECK(evaluate_weight(make(WeightKind::spline_2k, 3), q).w == Approx(std::pow(1 - q * q, 3)).epsilon(1e-15));
  CHECK(evaluate_weight(make(WeightKind::singular, 2), q).w == Approx(1 / (q * q) - 1).epsilon(1e-15));
  CHECK(evaluate_weight(make(WeightKind::exponential1, 1, 0.4), q).w == Approx(std::exp(-std::pow(q / 0.4, 2))).epsilon(1e-15));
  const double e1 = std::exp(-std::pow(1 / 0.4, 2));
  CHECK(evaluate_weight(make(WeightKind::exponential2, 1, 0.4), q).w ==
        Approx((std::exp(-std::pow(q / 0.4, 2)) - e1) / (1 - e1)).epsilon(1e-14));
  CHECK(evaluate_weight(make(WeightKind::exponential3), q).w == Approx(std::exp(1 / (q * q - 1))).epsilon(1e-15));
  // exponential2 is normalised: w(0) = 1 and w → 0 at q = 1; exponential1 jumps at q = 1.
  CHECK(evaluate_weight(make(WeightKind::exponential2), 0.0).w == Approx(1.0).epsilon(1e-15));
  CHECK(std::abs(evaluate_weight(make(WeightKind::exponential2), 1.0 - 1e-12).w) < 1e-10);
  CHECK(evaluate_weight(make(WeightKind::exponential1), 1.0 - 1e-12).w == Approx(std::exp(-std::pow(2.5, 2))).epsilon(1e-9));
  // The singular weight is +inf on the node, never NaN.
  const WeightValue s0 = evaluate_weight(make(WeightKind::singular, 2), 0.0);
  CHECK(std::isinf(s0.w));
  CHECK(!std::isnan(s0.dw));
  for (const WeightParams& p : all_weights()) {
    INFO(to_string(p.kind) << " k=" << p.k);
    const WeightValue out = evaluate_weight(p, 1.0), far = evaluate_weight(p, 1.7);
    CHECK(out.w == 0.0);
    CHECK(out.dw == 0.0);
    CHECK(far.d2w == 0.0);
  }
}

TEST_CASE("weight functions: w' and w'' against central differences", "[pu][weight]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.02, 0.9);
  for (const WeightParams& p : all_weights()) {
    INFO(to_string(p.kind) << " k=" << p.k << " c=" << p.c);
    for (int t = 0; t < 200; ++t) {
      const double q = u(rng), h = 1e-5;
      if (p.kind == WeightKind::cubic_spline && std::abs(q - 0.5) < 2 * h) continue;  // w'' kinks there
      const WeightValue v = evaluate_weight(p, q), vp = evaluate_weight(p, q + h), vm = evaluate_weight(p, q - h);
      const double scale = std::abs(v.w) + std::abs(v.dw) + std::abs(v.d2w);
      CHECK(std::abs((vp.w - vm.w) / (2 * h) - v.dw) <= 1e-6 * scale);
      CHECK(std::abs((vp.dw - vm.dw) / (2 * h) - v.d2w) <= 1e-6 * scale);
      CHECK(weight_slope_over_q(p, q) == Approx(v.dw / q).epsilon(1e-13));
    }
  }
}

TEST_CASE("weight functions: the cubic spline is C² at q = 1/2 and w'/q has the limit w''(0)", "[pu][weight]") {
  const WeightParams cubic = make(WeightKind::cubic_spline);
  const WeightValue a = evaluate_weight(cubic, 0.5), b = evaluate_weight(cubic, std::nextafter(0.5, 1.0));
  CHECK(b.w == Approx(a.w).epsilon(1e-14));
  CHECK(b.dw == Approx(a.dw).epsilon(1e-14));
  CHECK(b.d2w == Approx(a.d2w).epsilon(1e-14));
  for (const WeightParams& p : all_weights()) {
    if (p.kind == WeightKind::singular) continue;
    INFO(to_string(p.kind));
    const WeightValue w0 = evaluate_weight(p, 0.0);
    CHECK(w0.dw == 0.0);  // w'(0) = 0: smooth through the node and through Δx = 0
    CHECK(weight_slope_over_q(p, 0.0) == Approx(w0.d2w).epsilon(1e-14));
    CHECK(weight_slope_over_q(p, 1e-7) == Approx(w0.d2w).epsilon(1e-6).margin(1e-12));
  }
}

TEST_CASE("weight functions: 2D gradients and Hessians against central differences", "[pu][weight]") {
  const auto shape = GENERATE(SupportShape::circle, SupportShape::rectangle);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.95, 0.95);
  const double rho = 0.37;
  for (const WeightParams& p : all_weights()) {
    if (p.kind == WeightKind::singular && shape == SupportShape::rectangle) continue;
    INFO(to_string(p.kind) << " k=" << p.k << " shape=" << int(shape));
    const WeightFunction wf(p, shape);
    for (int t = 0; t < 200; ++t) {
      const Vec2 d = rho * Vec2(u(rng), u(rng));
      const double h = 1e-6 * rho;
      // Keep the stencil inside the support and away from the kinks of C⁰/C¹ weights.
      const double q = shape == SupportShape::circle ? d.norm() / rho : d.cwiseAbs().maxCoeff() / rho;
      if (q > 0.95 || q < 0.05) continue;
      if (p.kind == WeightKind::cubic_spline &&
          (std::abs(d.norm() / rho - 0.5) < 1e-4 || std::abs(std::abs(d.x()) / rho - 0.5) < 1e-4 ||
           std::abs(std::abs(d.y()) / rho - 0.5) < 1e-4))
        continue;
      const NodeWeight w = wf.evaluate(d, rho, Derivatives::hessians);
      const NodeWeight xp = wf.evaluate(d + Vec2(h, 0), rho, Derivatives::hessians);
      const NodeWeight xm = wf.evaluate(d - Vec2(h, 0), rho, Derivatives::hessians);
      const NodeWeight yp = wf.evaluate(d + Vec2(0, h), rho, Derivatives::hessians);
      const NodeWeight ym = wf.evaluate(d - Vec2(0, h), rho, Derivatives::hessians);
      const double gs = w.gradient.norm() + std::abs(w.value) / rho;
      const double hs = w.hessian.norm() + gs / rho;
      CHECK(std::abs((xp.value - xm.value) / (2 * h) - w.gradient.x()) <= 1e-6 * gs);
      CHECK(std::abs((yp.value - ym.value) / (2 * h) - w.gradient.y()) <= 1e-6 * gs);
      CHECK(std::abs((xp.gradient.x() - xm.gradient.x()) / (2 * h) - w.hessian(0)) <= 1e-6 * hs);
      CHECK(std::abs((yp.gradient.x() - ym.gradient.x()) / (2 * h) - w.hessian(1)) <= 1e-6 * hs);
      CHECK(std::abs((xp.gradient.y() - xm.gradient.y()) / (2 * h) - w.hessian(1)) <= 1e-6 * hs);
      CHECK(std::abs((yp.gradient.y() - ym.gradient.y()) / (2 * h) - w.hessian(2)) <= 1e-6 * hs);
    }
  }
}

TEST_CASE("weight functions: smooth limits at the node and on the axes Δx = 0, Δy = 0", "[pu][weight]") {
  const double rho = 2.0;
  for (const WeightParams& p : all_weights()) {
    if (p.kind == WeightKind::singular) continue;
    INFO(to_string(p.kind) << " k=" << p.k);
    const WeightValue w0 = evaluate_weight(p, 0.0);
    // Circle at r = 0: ∇w = 0, ∇²w = w''(0)/ρ² I, and continuous from r = 1e-9 ρ.
    const WeightFunction circle(p, SupportShape::circle);
    const NodeWeight c0 = circle.evaluate(Vec2::Zero(), rho, Derivatives::hessians);
    const NodeWeight c1 = circle.evaluate(Vec2(0.6e-9, 0.8e-9) * rho, rho, Derivatives::hessians);
    CHECK(c0.value == Approx(w0.w).epsilon(1e-15));
    CHECK(c0.gradient.norm() == 0.0);
    CHECK(c0.hessian(0) == Approx(w0.d2w / (rho * rho)).epsilon(1e-14));
    CHECK(c0.hessian(1) == 0.0);
    CHECK(c0.hessian(2) == Approx(w0.d2w / (rho * rho)).epsilon(1e-14));
    CHECK((c1.hessian - c0.hessian).norm() <= 1e-7 * c0.hessian.norm() + 1e-12);
    // Rectangle on the axis Δx = 0: ∂x w = 0 and ∂xx w = w''(0) w(|Δy|/ρ)/ρ².
    const WeightFunction rect(p, SupportShape::rectangle);
    const Vec2 d(0.0, 0.3 * rho);
    const NodeWeight r = rect.evaluate(d, rho, Derivatives::hessians);
    const WeightValue wy = evaluate_weight(p, 0.3);
    CHECK(r.gradient.x() == 0.0);
    CHECK(r.gradient.y() == Approx(w0.w * wy.dw / rho).epsilon(1e-14));
    CHECK(r.hessian(0) == Approx(w0.d2w * wy.w / (rho * rho)).epsilon(1e-14));
    CHECK(r.hessian(1) == 0.0);
    CHECK(r.hessian(2) == Approx(w0.w * wy.d2w / (rho * rho)).epsilon(1e-14));
    // Outside the open support everything is zero.
    const NodeWeight o = rect.evaluate(Vec2(rho, 0.0), rho, Derivatives::hessians);
    CHECK(o.value == 0.0);
    CHECK(o.gradient.norm() == 0.0);
  }
}

TEST_CASE("weight functions: invalid parameters are input errors", "[pu][weight]") {
  CHECK_THROWS_AS(validate(make(WeightKind::spline_2k, 0)), InputError);
  CHECK_THROWS_AS(validate(make(WeightKind::singular, -1)), InputError);
  CHECK_THROWS_AS(validate(make(WeightKind::exponential1, 1, 0.0)), InputError);
  CHECK_THROWS_AS(validate(make(WeightKind::exponential2, 1, std::nan(""))), InputError);
  CHECK_NOTHROW(validate(make(WeightKind::cubic_spline, 0, -1.0)));  // k and c unused there
  try {
    validate(make(WeightKind::spline_2k, 0));
    FAIL("no throw");
  } catch (const InputError& e) {
    CHECK(e.path() == "pu.weight.k");
  }
  try {
    WeightFunction(make(WeightKind::singular, 2), SupportShape::rectangle);
    FAIL("no throw");
  } catch (const InputError& e) {
    CHECK(e.path() == "pu.weight.kind");
  }
  CHECK(weight_smoothness(make(WeightKind::exponential1)) == Derivatives::values);
  CHECK(weight_smoothness(make(WeightKind::spline_2k, 1)) == Derivatives::gradients);
  CHECK(weight_smoothness(make(WeightKind::cubic_spline)) == Derivatives::hessians);
}
