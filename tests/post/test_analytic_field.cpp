#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "post/analytic_field.hpp"

using namespace pum;

namespace {

AnalyticFieldParams field(AnalyticFieldKind kind) {
  AnalyticFieldParams p;
  p.kind = kind;
  return p;
}

// Central differences of the value (-> gradient) and of the gradient (-> Hessian), O(h²).
void check_against_finite_differences(const AnalyticFieldParams& p, const Vec2& x) {
  const double h = 1e-5;
  const FieldValue f = evaluate(p, x);
  const Vec2 ex(h, 0.0), ey(0.0, h);
  const Vec2 fd_gradient((evaluate(p, x + ex).value - evaluate(p, x - ex).value) / (2 * h),
                         (evaluate(p, x + ey).value - evaluate(p, x - ey).value) / (2 * h));
  const Vec2 dgx = (evaluate(p, x + ex).gradient - evaluate(p, x - ex).gradient) / (2 * h);
  const Vec2 dgy = (evaluate(p, x + ey).gradient - evaluate(p, x - ey).gradient) / (2 * h);
  const Eigen::Vector3d fd_hessian(dgx.x(), 0.5 * (dgx.y() + dgy.x()), dgy.y());
  const double gradient_scale = std::max(1.0, f.gradient.norm());
  const double hessian_scale = std::max(1.0, f.hessian.norm());
  INFO("x = (" << x.x() << ", " << x.y() << ")");
  CHECK((f.gradient - fd_gradient).norm() <= 1e-6 * gradient_scale);
  CHECK((f.hessian - fd_hessian).norm() <= 1e-6 * hessian_scale);
  // The mixed derivative is symmetric: ∂(u_x)/∂y = ∂(u_y)/∂x.
  CHECK(std::abs(dgx.y() - dgy.x()) <= 1e-6 * hessian_scale);
}

}  // namespace

TEST_CASE("Analytic fields: gradients and Hessians match central differences", "[post]") {
  std::vector<AnalyticFieldParams> fields;
  for (int degree : {0, 1, 2, 5, 8}) {
    AnalyticFieldParams p = field(AnalyticFieldKind::polynomial);
    p.degree = degree;
    fields.push_back(p);
  }
  fields.push_back(field(AnalyticFieldKind::sin_sinh));
  fields.push_back(field(AnalyticFieldKind::exponential));
  AnalyticFieldParams off_centre = field(AnalyticFieldKind::exponential);
  off_centre.a = 3.0;
  off_centre.centre = Vec2(0.2, 0.9);
  fields.push_back(off_centre);
  fields.push_back(field(AnalyticFieldKind::linear));
  for (const auto& p : fields)
    for (const Vec2& x : {Vec2(0.3, 0.7), Vec2(0.81, 0.12), Vec2(0.55, 0.45), Vec2(0.0, 1.0)}) {
      INFO("kind " << static_cast<int>(p.kind) << ", degree " << p.degree);
      check_against_finite_differences(p, x);
    }
}

TEST_CASE("sin(πx) sinh(πy)/sinh(π) is harmonic and has the right boundary values", "[post]") {
  const AnalyticFieldParams p = field(AnalyticFieldKind::sin_sinh);
  for (const Vec2& x : {Vec2(0.3, 0.7), Vec2(0.9, 0.95), Vec2(0.5, 0.5), Vec2(0.123, 0.456)}) {
    const FieldValue f = evaluate(p, x);
    CHECK(std::abs(f.laplacian()) <= 1e-12 * std::abs(f.hessian[0]));
  }
  CHECK(evaluate(p, Vec2(0.5, 1.0)).value == Approx(1.0).epsilon(1e-15));  // top edge: sin(πx)
  CHECK(evaluate(p, Vec2(0.25, 1.0)).value == Approx(std::sin(std::numbers::pi / 4)).epsilon(1e-15));
  CHECK(evaluate(p, Vec2(0.4, 0.0)).value == 0.0);  // bottom edge
  CHECK(std::abs(evaluate(p, Vec2(1.0, 0.5)).value) <= 1e-16);  // right edge
  CHECK(std::abs(evaluate(p, Vec2(0.0, 0.5)).value) == 0.0);    // left edge
}

TEST_CASE("Analytic fields: exact spot values", "[post]") {
  AnalyticFieldParams p = field(AnalyticFieldKind::polynomial);
  p.degree = 2;
  // 1 + x/2 + y/2 + x²/3 + xy/3 + y²/3 at (1, 2): 1 + 0.5 + 1 + 1/3 + 2/3 + 4/3
  const FieldValue q = evaluate(p, Vec2(1.0, 2.0));
  CHECK(q.value == Approx(1.0 + 0.5 + 1.0 + 1.0 / 3 + 2.0 / 3 + 4.0 / 3).epsilon(1e-15));
  CHECK(q.gradient.x() == Approx(0.5 + 2.0 / 3 + 2.0 / 3).epsilon(1e-15));  // 1/2 + 2x/3 + y/3
  CHECK(q.gradient.y() == Approx(0.5 + 1.0 / 3 + 4.0 / 3).epsilon(1e-15));  // 1/2 + x/3 + 2y/3
  CHECK(q.hessian[0] == Approx(2.0 / 3).epsilon(1e-15));
  CHECK(q.hessian[1] == Approx(1.0 / 3).epsilon(1e-15));
  CHECK(q.laplacian() == Approx(4.0 / 3).epsilon(1e-15));
  p.degree = 0;
  CHECK(evaluate(p, Vec2(7.0, -3.0)).value == 1.0);
  CHECK(evaluate(p, Vec2(7.0, -3.0)).gradient.norm() == 0.0);

  AnalyticFieldParams e = field(AnalyticFieldKind::exponential);  // a = 10, centre (0.5, 0.5)
  CHECK(evaluate(e, Vec2(0.5, 0.5)).value == 1.0);
  CHECK(evaluate(e, Vec2(0.5, 0.5)).laplacian() == Approx(-40.0).epsilon(1e-15));  // −4a
  CHECK(evaluate(e, Vec2(0.8, 0.1)).value == Approx(std::exp(-10.0 * 0.25)).epsilon(1e-15));

  AnalyticFieldParams l = field(AnalyticFieldKind::linear);  // 1 + 2x − 3y
  CHECK(evaluate(l, Vec2(0.25, 0.5)).value == Approx(1.0 + 0.5 - 1.5).margin(1e-16));
  CHECK(evaluate(l, Vec2(0.25, 0.5)).gradient == Vec2(2.0, -3.0));
  CHECK(evaluate(l, Vec2(0.25, 0.5)).hessian.norm() == 0.0);
}

TEST_CASE("Analytic field parameters are validated with their JSON path", "[post]") {
  AnalyticFieldParams p = field(AnalyticFieldKind::polynomial);
  for (int bad : {-1, 21}) {
    p.degree = bad;
    try {
      evaluate(p, Vec2(0.5, 0.5));
      FAIL("no exception");
    } catch (const InputError& e) {
      CHECK(e.path() == "exact.degree");
    }
  }
  p.degree = 20;
  CHECK(std::isfinite(evaluate(p, Vec2(0.9, 0.9)).value));
  AnalyticFieldParams e = field(AnalyticFieldKind::exponential);
  for (double bad : {0.0, -1.0, std::nan("")}) {
    e.a = bad;
    try {
      evaluate(e, Vec2(0.5, 0.5));
      FAIL("no exception");
    } catch (const InputError& error) {
      CHECK(error.path() == "exact.a");
    }
  }
  CHECK_THROWS_AS(evaluate(field(AnalyticFieldKind::sin_sinh), Vec2(std::nan(""), 0.0)), InputError);
  CHECK_THROWS_AS(evaluate(field(AnalyticFieldKind::sin_sinh), Vec2(0.3, 400.0)), InputError);
}
