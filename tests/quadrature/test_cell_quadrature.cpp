#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "quadrature/cell_quadrature.hpp"
#include "quadrature/exact_moments.hpp"
#include "quadrature/gauss_legendre.hpp"
#include "quadrature/polygon_triangulation.hpp"

using namespace pum;

namespace {


double integrate(const std::vector<QuadratureCell>& cells, int a, int b, const Vec2& shift) {
  double s = 0.0;
  for (const auto& c : cells)
    for (const auto& q : c.points) s += q.weight * std::pow(q.x.x() - shift.x(), a) * std::pow(q.x.y() - shift.y(), b);
  return s;
}

Domain shifted(const Domain& d, const Vec2& shift) {
  std::vector<std::vector<Vec2>> rings = d.rings();
  for (auto& r : rings)
    for (auto& p : r) p -= shift;
  std::vector<std::vector<Vec2>> holes(rings.begin() + 1, rings.end());
  return Domain::polygon(rings[0], holes);
}

// Worst error over all monomials (x − c)^a (y − c)^b, a + b ≤ degree, centred at the bounding-box
// centre c, relative to ∫|(x − c)^a (y − c)^b| (by the rule itself), so that moments that nearly
// cancel by symmetry are still checked to the accuracy the sum can deliver.
double worst_monomial_error(const Domain& d, const std::vector<QuadratureCell>& cells, int degree) {
  const Box bb = d.bounding_box();
  const Vec2 c = 0.5 * (bb.lo + bb.hi);
  const Domain centred = shifted(d, c);
  double worst = 0.0;
  for (int a = 0; a <= degree; ++a) {
    for (int b = 0; a + b <= degree; ++b) {
      const double exact = test::domain_moment(centred, a, b);
      double magnitude = 0.0;
      for (const auto& cell : cells)
        for (const auto& q : cell.points)
          magnitude += q.weight * std::pow(std::abs(q.x.x() - c.x()), a) * std::pow(std::abs(q.x.y() - c.y()), b);
      const double scale = std::max(std::abs(exact), magnitude);
      worst = std::max(worst, std::abs(integrate(cells, a, b, c) - exact) / scale);
    }
  }
  return worst;
}

void check_points_inside(const Domain& d, const std::vector<QuadratureCell>& cells) {
  Index outside = 0, non_positive = 0, unbounded = 0;
  for (const auto& c : cells) {
    for (const auto& q : c.points) {
      outside += !d.contains(q.x);
      non_positive += !(q.weight > 0.0);
      const double pad = 1e-12 * (c.bounds.width() + c.bounds.height());
      unbounded += !(q.x.x() >= c.bounds.lo.x() - pad && q.x.x() <= c.bounds.hi.x() + pad &&
                     q.x.y() >= c.bounds.lo.y() - pad && q.x.y() <= c.bounds.hi.y() + pad);
    }
  }
  CHECK(outside == 0);
  CHECK(non_positive == 0);
  CHECK(unbounded == 0);
}

Domain square_with_diamond_hole() {
  return Domain::polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{2, 0.7}, {3.3, 2}, {2, 3.3}, {0.7, 2}}});
}

}  // namespace

TEST_CASE("background cells on a rectangle: whole cells, tensor Gauss", "[quadrature][cells]") {
  const Domain d = Domain::rectangle(Box{{0.0, -1.0}, {2.0, 1.5}});
  for (int degree : {1, 2, 5, 9}) {
    const auto cells = background_cell_quadrature(d, test::grid_options(7, 5, degree));
    REQUIRE(cells.size() == 35);
    const Index n = gauss_points_for_degree(degree);
    CHECK(total_points(cells) == 35 * n * n);
    CHECK(std::abs(total_weight(cells) - 5.0) < 1e-13 * 5.0);
    INFO("degree " << degree);
    CHECK(worst_monomial_error(d, cells, degree) < 1e-13);
    check_points_inside(d, cells);
  }
}

TEST_CASE("background cells: square with a rotated square hole", "[quadrature][cells]") {
  const Domain d = square_with_diamond_hole();
  const double area = 16.0 - 0.5 * 2.6 * 2.6;
  REQUIRE(d.area() == Approx(area).epsilon(1e-14));
  for (Index n : {1, 3, 8, 40}) {
    for (int degree : {1, 2, 4, 7, 10}) {
      INFO(n << " x " << n << " cells, degree " << degree);
      const auto cells = background_cell_quadrature(d, test::grid_options(n, n, degree));
      CHECK(std::abs(total_weight(cells) - area) < 1e-12 * area);
      CHECK(worst_monomial_error(d, cells, degree) < 1e-12);
      check_points_inside(d, cells);
    }
  }
}

TEST_CASE("background cells: a hole wholly inside one cell", "[quadrature][cells]") {
  // Unit square, 2 × 2 cells; a non-convex (C-shaped) hole and a triangle inside cell (0, 0).
  const std::vector<Vec2> c_hole{{0.1, 0.1}, {0.4, 0.1}, {0.4, 0.2}, {0.2, 0.2}, {0.2, 0.3}, {0.4, 0.3},
                                 {0.4, 0.4}, {0.1, 0.4}};
  const std::vector<Vec2> tri_hole{{0.3, 0.22}, {0.45, 0.25}, {0.32, 0.28}};
  const Domain d = Domain::polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {c_hole, tri_hole});
  const double area = 1.0 - (0.09 - 0.02) - 0.5 * std::abs(0.15 * 0.06 - 0.03 * 0.02);
  REQUIRE(d.area() == Approx(area).epsilon(1e-14));
  for (int degree : {1, 3, 6, 10, 13}) {
    INFO("degree " << degree);
    const auto cells = background_cell_quadrature(d, test::grid_options(2, 2, degree));
    REQUIRE(cells.size() == 4);
    CHECK(std::abs(total_weight(cells) - area) < 1e-12 * area);
    CHECK(worst_monomial_error(d, cells, degree) < 1e-12);
    check_points_inside(d, cells);
    // The three other cells are whole and keep the tensor rule.
    const Index n = gauss_points_for_degree(degree);
    CHECK(Index(cells[1].points.size()) == n * n);
    CHECK(Index(cells[3].points.size()) == n * n);
  }
}

TEST_CASE("background cells: L-shape, re-entrant corner inside a cell and on grid lines", "[quadrature][cells]") {
  const Domain d = Domain::polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  // nx = 2, ny = 4: the re-entrant corner and two edges lie on grid lines.
  for (Index nx : {2, 3, 7}) {
    for (int degree : {2, 5, 8}) {
      INFO(nx << " cells, degree " << degree);
      const auto cells = background_cell_quadrature(d, test::grid_options(nx, nx + 2, degree));
      CHECK(std::abs(total_weight(cells) - 3.0) < 1e-12 * 3.0);
      CHECK(worst_monomial_error(d, cells, degree) < 1e-12);
      check_points_inside(d, cells);
      // Cells wholly in the missing quadrant are dropped.
      for (const auto& c : cells) CHECK_FALSE((c.bounds.lo.x() > 1.0 && c.bounds.lo.y() > 1.0));
    }
  }
}

TEST_CASE("background cells: invariance under scaling by 1e-6 and 1e6", "[quadrature][cells]") {
  for (double scale : {1e-6, 1e6}) {
    std::vector<Vec2> outer{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
    std::vector<Vec2> hole{{2, 0.7}, {3.3, 2}, {2, 3.3}, {0.7, 2}};
    for (auto& p : outer) p *= scale;
    for (auto& p : hole) p *= scale;
    const Domain d = Domain::polygon(outer, {hole});
    const auto cells = background_cell_quadrature(d, test::grid_options(5, 5, 6));
    INFO("scale " << scale);
    CHECK(std::abs(total_weight(cells) - d.area()) < 1e-12 * d.area());
    CHECK(worst_monomial_error(d, cells, 6) < 1e-12);
  }
}

TEST_CASE("ear clipping covers non-convex simple polygons", "[quadrature][cells]") {
  // A comb with collinear vertices and a duplicate, clockwise.
  std::vector<Vec2> comb{{0, 0}, {0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 2}, {3, 2}, {3, 1}, {3, 0}, {3, 0}, {1.5, 0}};
  const auto tris = triangulate_simple_polygon(comb);
  double area = 0.0;
  for (const auto& t : tris) {
    const double a = 0.5 * ((t[1] - t[0]).x() * (t[2] - t[0]).y() - (t[1] - t[0]).y() * (t[2] - t[0]).x());
    CHECK(a > 0.0);  // counter-clockwise, non-degenerate
    area += a;
  }
  CHECK(std::abs(area - 5.0) < 1e-14);
  CHECK(triangulate_simple_polygon({{0, 0}, {1, 1}, {2, 2}}).empty());
  CHECK_THROWS_AS(triangulate_simple_polygon({{0, 0}, {2, 2}, {2, 0}, {0, 3}}), NumericalError);  // bow tie
}

TEST_CASE("integration options are validated", "[quadrature][cells]") {
  const Domain d = Domain::rectangle(Box{});
  auto message = [&](const IntegrationOptions& o) -> std::string {
    try {
      background_cell_quadrature(d, o);
    } catch (const InputError& e) {
      return e.what();
    }
    return "<no InputError>";
  };
  CHECK(message(test::grid_options(4, 4, 0)) == "integration.degree: expected an integer 1..30, got 0");
  CHECK(message(test::grid_options(4, 4, 31)) == "integration.degree: expected an integer 1..30, got 31");
  CHECK(message(test::grid_options(0, 4, 2)) == "integration.cells_x: expected an integer >= 1, got 0");
  CHECK(message(test::grid_options(4, -1, 2)) == "integration.cells_y: expected an integer >= 1, got -1");
  IntegrationOptions o = test::grid_options(4, 4, 2);
  o.boundary_subdivisions = 0;
  CHECK(message(o) == "integration.boundary_subdivisions: expected an integer >= 1, got 0");
  o = test::grid_options(4, 4, 2);
  o.boundary_degree = 40;
  CHECK(message(o) == "integration.boundary_degree: expected an integer 0..30, got 40");
}

TEST_CASE("background cells: area exact on every grid up to 40 x 41", "[quadrature][cells]") {
  // Grid lines through polygon vertices, along edges and through corners of holes are the
  // degenerate cases of clipping; every grid must still give the area to rounding, with positive
  // weights (no fallback to signed fans).
  const std::vector<Domain> domains{
      square_with_diamond_hole(),
      Domain::polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}},
                      {{{0.2, 0.2}, {0.6, 0.2}, {0.6, 0.6}, {0.2, 0.6}}}),
      Domain::polygon({{0, 0}, {1, 0}, {0.5, 0.5}, {1, 1}, {0, 1}}, {{{0.1, 0.1}, {0.3, 0.1}, {0.2, 0.3}}})};
  for (size_t k = 0; k < domains.size(); ++k) {
    const Domain& d = domains[k];
    double worst = 0.0;
    Index negative = 0;
    for (Index n = 1; n <= 40; ++n) {
      for (Index m : {n, n + 1}) {
        const auto cells = background_cell_quadrature(d, test::grid_options(n, m, 1));
        worst = std::max(worst, std::abs(total_weight(cells) - d.area()) / d.area());
        for (const auto& c : cells)
          for (const auto& q : c.points) negative += q.weight < 0.0;
      }
    }
    INFO("domain " << k << ": worst relative area error " << worst);
    CHECK(worst < 1e-14);
    CHECK(negative == 0);
  }
}

TEST_CASE("graded cells towards a singular point integrate r^(-2/3) to 1e-8", "[quadrature][cells]") {
  // ∫_[0,1]² r^{−2/3} dA = 2 ∫_0^{π/4} ∫_0^{1/cos θ} r^{1/3} dr dθ = 1.5 ∫_0^{π/4} cos^{−4/3} θ dθ:
  // the |∇(r^{2/3})|² integrand of the L-shape, singular at the corner (0, 0).
  const GaussRule1D g = gauss_legendre(40);
  double reference = 0.0;
  for (Index i = 0; i < g.size(); ++i) {
    const double theta = std::numbers::pi / 8 * (g.nodes[i] + 1.0);
    reference += std::numbers::pi / 8 * g.weights[i] * 1.5 * std::pow(std::cos(theta), -4.0 / 3.0);
  }
  const Domain d = Domain::rectangle(Box{{0, 0}, {1, 1}});
  IntegrationOptions o;
  o.cells_x = o.cells_y = 8;
  o.degree = 8;
  const auto error = [&](int levels) {
    o.singular_points = {Vec2(0.0, 0.0)};
    o.singular_levels = levels;
    double sum = 0.0, area = 0.0, moment = 0.0;
    for (const QuadratureCell& c : background_cell_quadrature(d, o))
      for (const QuadraturePoint& q : c.points) {
        sum += q.weight * std::pow(q.x.norm(), -2.0 / 3.0);
        area += q.weight;
        moment += q.weight * std::pow(q.x.x(), 3) * std::pow(q.x.y(), 5);
      }
    // The graded rule stays exact for polynomials of the degree.
    CHECK(std::abs(area - 1.0) < 1e-14);
    CHECK(std::abs(moment - 1.0 / 24.0) < 1e-14);
    return std::abs(sum - reference) / reference;
  };
  const double plain = error(0), graded = error(10);
  INFO("relative error: plain " << plain << ", 10 levels " << graded);
  CHECK(plain > 1e-5);  // measured 3.7e-5 (10 levels: 4.2e-9)
  CHECK(graded < 1e-8);
  CHECK(graded < 1e-3 * plain);
  // A point outside every cell changes nothing.
  o.singular_points = {Vec2(5.0, 5.0)};
  o.singular_levels = 6;
  CHECK(total_points(background_cell_quadrature(d, o)) == 64 * 25);
  o.singular_levels = 31;
  CHECK_THROWS_AS(background_cell_quadrature(d, o), InputError);
}
