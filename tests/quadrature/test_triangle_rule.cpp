#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "core/errors.hpp"
#include "quadrature/cell_quadrature.hpp"
#include "quadrature/exact_moments.hpp"
#include "quadrature/triangle_rule.hpp"

using namespace pum;

namespace {

double integrate(const std::vector<QuadraturePoint>& pts, int a, int b) {
  double s = 0.0;
  for (const auto& q : pts) s += q.weight * std::pow(q.x.x(), a) * std::pow(q.x.y(), b);
  return s;
}

// ∫ |x^a y^b| by the rule itself: the condition of the sum, so that relative tolerances do not
// break down where the exact moment nearly cancels.
double magnitude(const std::vector<QuadraturePoint>& pts, int a, int b) {
  double s = 0.0;
  for (const auto& q : pts) s += q.weight * std::pow(std::abs(q.x.x()), a) * std::pow(std::abs(q.x.y()), b);
  return s;
}

}  // namespace

TEST_CASE("triangle rules: positive weights, interior points, published sizes", "[quadrature][triangle]") {
  const std::map<int, Index> points{{1, 1}, {2, 3}, {3, 6}, {4, 6}, {5, 7},  {6, 12},
                                    {7, 15}, {8, 16}, {9, 19}, {10, 25}};
  for (int d = 1; d <= 30; ++d) {
    INFO("degree " << d);
    const TriangleRule& r = triangle_rule(d);
    CHECK(r.degree >= d);
    if (d <= 10) CHECK(r.size() == points.at(d));
    double sum = 0.0;
    for (Index k = 0; k < r.size(); ++k) {
      CHECK(r.weights[k] > 0.0);
      const auto& l = r.barycentric[k];
      CHECK(std::abs(l[0] + l[1] + l[2] - 1.0) < 1e-15);
      for (double v : l) CHECK(v > 0.0);  // strictly interior
      sum += r.weights[k];
    }
    CHECK(std::abs(sum - 1.0) < 1e-14);
  }
  CHECK_THROWS_AS(triangle_rule(0), InputError);
  CHECK_THROWS_AS(triangle_rule(31), InputError);
}

TEST_CASE("triangle rules up to degree 10 are fully symmetric", "[quadrature][triangle]") {
  for (int d = 1; d <= 10; ++d) {
    INFO("degree " << d);
    const TriangleRule& r = triangle_rule(d);
    // Every permutation of every point's barycentric coordinates is a point with the same weight.
    for (Index k = 0; k < r.size(); ++k) {
      const auto& l = r.barycentric[k];
      const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
      for (const auto& p : perms) {
        bool found = false;
        for (Index m = 0; m < r.size() && !found; ++m) {
          const auto& o = r.barycentric[m];
          found = std::abs(o[0] - l[p[0]]) < 1e-15 && std::abs(o[1] - l[p[1]]) < 1e-15 &&
                  std::abs(o[2] - l[p[2]]) < 1e-15 && std::abs(r.weights[m] - r.weights[k]) < 1e-16;
        }
        CHECK(found);
      }
    }
  }
}

TEST_CASE("triangle rules integrate every monomial up to their degree exactly", "[quadrature][triangle]") {
  const std::array<Vec2, 3> reference{Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
  const std::array<Vec2, 3> mapped{Vec2(0.3, -0.4), Vec2(1.2, 0.1), Vec2(-0.2, 0.9)};
  for (int d = 1; d <= 30; ++d) {
    const TriangleRule& r = triangle_rule(d);
    for (const auto& t : {reference, mapped}) {
      std::vector<QuadraturePoint> pts;
      append_triangle_rule(r, t, pts);
      double worst = 0.0;
      for (int a = 0; a <= r.degree; ++a) {
        for (int b = 0; a + b <= r.degree; ++b) {
          const double exact = test::triangle_moment(t[0], t[1], t[2], a, b);
          const double scale = std::max(std::abs(exact), magnitude(pts, a, b));
          worst = std::max(worst, std::abs(integrate(pts, a, b) - exact) / scale);
        }
      }
      INFO("degree " << d << " (" << r.source << "), worst relative error " << worst);
      CHECK(worst < 1e-13);
    }
  }
}

TEST_CASE("tabulated triangle rules are not exact beyond their degree", "[quadrature][triangle]") {
  // Guards against a table silently replaced by a higher-degree one (and shows the exactness test
  // above can fail): some monomial of degree + 1 is off by far more than rounding.
  const std::array<Vec2, 3> t{Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
  for (int d : {1, 2, 4, 5, 6, 7, 8, 9, 10}) {
    const TriangleRule& r = triangle_rule(d);
    REQUIRE(r.degree == d);
    std::vector<QuadraturePoint> pts;
    append_triangle_rule(r, t, pts);
    double worst = 0.0;
    for (int a = 0; a <= d + 1; ++a) {
      const int b = d + 1 - a;
      const double exact = test::triangle_moment(t[0], t[1], t[2], a, b);
      worst = std::max(worst, std::abs(integrate(pts, a, b) - exact) / exact);
    }
    INFO("degree " << d);
    CHECK(worst > 1e-8);
  }
}

TEST_CASE("triangle_quadrature: elements as cells", "[quadrature][triangle]") {
  const std::vector<std::array<Vec2, 3>> tris{{Vec2(0, 0), Vec2(2, 0), Vec2(0, 1)},
                                               {Vec2(2, 0), Vec2(0, 1), Vec2(2, 1)}};  // clockwise
  for (int d : {1, 3, 7, 10, 14}) {
    const auto cells = triangle_quadrature(tris, d);
    REQUIRE(cells.size() == 2);
    CHECK(cells[1].bounds.lo == Vec2(0, 0));
    CHECK(cells[1].bounds.hi == Vec2(2, 1));
    CHECK(std::abs(total_weight(cells) - 2.0) < 1e-14);
    for (int a = 0; a <= d; ++a) {
      for (int b = 0; a + b <= d; ++b) {
        double s = 0.0;
        for (const auto& c : cells) s += integrate(c.points, a, b);
        const double exact = std::pow(2.0, a + 1) / (a + 1) / (b + 1);
        INFO("degree " << d << " x^" << a << " y^" << b);
        CHECK(std::abs(s - exact) <= 1e-13 * exact);
      }
    }
  }
  CHECK_THROWS_AS(triangle_quadrature(tris, 0), InputError);
}

TEST_CASE("quadrilateral_quadrature: bilinear map integrates polynomials exactly", "[quadrature][quad]") {
  // A distorted convex quadrilateral (not a parallelogram: det J varies) and a square, clockwise.
  const std::vector<std::array<Vec2, 4>> quads{
      {Vec2(0, 0), Vec2(2, 0.2), Vec2(1.7, 1.5), Vec2(-0.3, 1.0)},
      {Vec2(3, 0), Vec2(3, 1), Vec2(4, 1), Vec2(4, 0)}};
  for (int d : {1, 2, 5, 8, 12}) {
    const auto cells = quadrilateral_quadrature(quads, d);
    REQUIRE(cells.size() == 2);
    for (int a = 0; a <= d; ++a) {
      for (int b = 0; a + b <= d; ++b) {
        const auto& v = quads[0];
        const double exact0 = test::triangle_moment(v[0], v[1], v[2], a, b) +
                              test::triangle_moment(v[0], v[2], v[3], a, b);
        const double exact1 = (std::pow(4.0, a + 1) - std::pow(3.0, a + 1)) / (a + 1) / (b + 1);
        INFO("degree " << d << " x^" << a << " y^" << b);
        CHECK(std::abs(integrate(cells[0].points, a, b) - exact0) <=
              1e-13 * std::max(std::abs(exact0), magnitude(cells[0].points, a, b)));
        CHECK(std::abs(integrate(cells[1].points, a, b) - exact1) <= 1e-13 * exact1);
      }
    }
  }
  const std::vector<std::array<Vec2, 4>> bow_tie{{Vec2(0, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1)}};
  const std::vector<std::array<Vec2, 4>> dart{{Vec2(0, 0), Vec2(2, 0), Vec2(0.5, 0.5), Vec2(0, 2)}};
  const std::vector<std::array<Vec2, 4>> flat{{Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(0, 1)}};
  CHECK_THROWS_AS(quadrilateral_quadrature(bow_tie, 2), InputError);
  CHECK_THROWS_AS(quadrilateral_quadrature(dart, 2), InputError);
  CHECK_THROWS_AS(quadrilateral_quadrature(flat, 2), InputError);
}
