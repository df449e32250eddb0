#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "core/errors.hpp"
#include "geometry/polygon.hpp"
#include "quadrature/cell_quadrature.hpp"
#include "quadrature/crack_quadrature.hpp"
#include "quadrature/exact_moments.hpp"
#include "quadrature/gauss_legendre.hpp"

using namespace pum;

namespace {

using Polyline = std::vector<Vec2>;


std::vector<QuadratureCell> cut(const std::vector<QuadratureCell>& cells, const Domain& domain,
                                const std::vector<Polyline>& cracks, int degree, CrackQuadratureReport* report = nullptr,
                                CrackQuadratureOptions o = {}) {
  o.degree = degree;
  return cut_cells_by_cracks(cells, domain, cracks, crack_tips(domain, cracks), o, report);
}

double distance_to_cracks(const Vec2& x, const std::vector<Polyline>& cracks) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& c : cracks)
    for (size_t k = 0; k + 1 < c.size(); ++k) d = std::min(d, project_to_segment(x, c[k], c[k + 1]).distance);
  return d;
}

// Every point off every crack (the side test sign(cross) ≠ 0 for each segment beside it), inside
// Ω, with a positive finite weight, inside its cell's bounds.
void check_points(const std::vector<QuadratureCell>& cells, const Domain& domain, const std::vector<Polyline>& cracks) {
  Index bad = 0;
  for (const auto& c : cells) {
    for (const auto& q : c.points) {
      bool ok = q.weight > 0.0 && std::isfinite(q.weight) && domain.contains(q.x) && c.bounds.contains(q.x) &&
                distance_to_cracks(q.x, cracks) > 0.0;
      for (const auto& crack : cracks)
        for (size_t k = 0; k + 1 < crack.size(); ++k) {
          // Beside the segment (not on its extension past a tip, where φ = 0 is no jump).
          const Vec2 e = crack[k + 1] - crack[k], r = q.x - crack[k];
          const double t = project_to_segment(q.x, crack[k], crack[k + 1]).t;
          if (t > 0.0 && t < 1.0) ok = ok && (e.x() * r.y() - e.y() * r.x()) != 0.0;
        }
      if (!ok) {
        UNSCOPED_INFO("bad point (" << q.x.x() << ", " << q.x.y() << ") w " << q.weight << " in Ω " << domain.contains(q.x)
                                    << " in bounds " << c.bounds.contains(q.x) << " distance " << distance_to_cracks(q.x, cracks));
      }
      bad += ok ? 0 : 1;
    }
  }
  CHECK(bad == 0);
}

// Worst relative error over the monomials (x − c)^a (y − c)^b, a + b ≤ degree, of the points that
// `keep` selects against the exact moments of `exact_region` (see test_cell_quadrature.cpp).
double worst_monomial_error(const std::vector<QuadratureCell>& cells, const std::function<bool(const Vec2&)>& keep,
                            const Domain& exact_region, const Vec2& c, int degree) {
  std::vector<std::vector<Vec2>> rings = exact_region.rings();
  for (auto& ring : rings)
    for (auto& p : ring) p -= c;
  const Domain centred = Domain::polygon(rings[0], {rings.begin() + 1, rings.end()});
  double worst = 0.0;
  for (int a = 0; a <= degree; ++a)
    for (int b = 0; a + b <= degree; ++b) {
      double sum = 0.0, magnitude = 0.0;
      for (const auto& cell : cells)
        for (const auto& q : cell.points) {
          if (!keep(q.x)) continue;
          const Vec2 y = q.x - c;
          sum += q.weight * std::pow(y.x(), a) * std::pow(y.y(), b);
          magnitude += q.weight * std::pow(std::abs(y.x()), a) * std::pow(std::abs(y.y()), b);
        }
      const double exact = test::domain_moment(centred, a, b);
      worst = std::max(worst, std::abs(sum - exact) / std::max(std::abs(exact), magnitude));
    }
  return worst;
}

// Left of the polyline a → b → … (an edge-to-edge crack), by the segment whose x-range holds x.
bool above(const Vec2& x, const Polyline& crack) {
  for (size_t k = 0; k + 1 < crack.size(); ++k) {
    const Vec2 e = crack[k + 1] - crack[k], r = x - crack[k];
    if ((x.x() >= crack[k].x() && x.x() <= crack[k + 1].x()) || k + 2 == crack.size()) return e.x() * r.y() - e.y() * r.x() > 0.0;
  }
  return false;
}

const Box unit{Vec2(0.0, 0.0), Vec2(1.0, 1.0)};

// Cut cells of the unit square by an edge-to-edge crack from the left to the right side
// (x ascending): total weight, points off the crack, and every polynomial of degree ≤ 6 exact on
// the upper side, i.e. H(φ)·p(x) integrated exactly.
void check_edge_to_edge(const std::vector<QuadratureCell>& cells, const Polyline& crack, int degree,
                        const Domain& domain = Domain::rectangle(unit)) {
  CrackQuadratureReport report;
  const auto pieces = cut(cells, domain, {crack}, degree, &report);
  CHECK(report.cut_cells > 0);
  CHECK(report.dropped_pieces == 0);
  // Only rounding slivers (a crack end on a slanted boundary edge), never a real piece.
  CHECK(report.dropped_area <= 1e-15);
  CHECK(std::abs(total_weight(pieces) - domain.area()) <= 1e-13 * domain.area());
  check_points(pieces, domain, {crack});
  // The upper side as a polygon: the crack, then the domain's outer ring above it.
  std::vector<Vec2> upper = crack;
  const auto& outer = domain.outer();
  std::vector<Vec2> top;
  for (const Vec2& v : outer)
    if (above(v, crack)) top.push_back(v);
  std::sort(top.begin(), top.end(), [](const Vec2& a, const Vec2& b) { return a.x() > b.x(); });
  upper.insert(upper.end(), top.begin(), top.end());
  std::vector<std::vector<Vec2>> holes;  // the tests' holes lie wholly on one side
  for (Index h = 0; h < domain.hole_count(); ++h)
    if (above(domain.hole(h).front(), crack)) holes.push_back(domain.hole(h));
  const Domain side = Domain::polygon(upper, holes);
  const Vec2 c(0.5, 0.5);
  CHECK(worst_monomial_error(pieces, [&](const Vec2& x) { return above(x, crack); }, side, c, degree) < 1e-12);
  CHECK(worst_monomial_error(pieces, [](const Vec2&) { return true; }, domain, c, degree) < 1e-12);
}

}  // namespace

TEST_CASE("crack_tips: ends strictly inside the domain", "[crack_quadrature]") {
  const Domain d = Domain::rectangle(unit);
  const auto tips = crack_tips(d, {{Vec2(0.0, 0.5), Vec2(0.4, 0.5)}, {Vec2(0.2, 0.2), Vec2(0.3, 0.3), Vec2(0.6, 0.25)}});
  REQUIRE(tips.size() == 3);
  CHECK(tips[0] == Vec2(0.4, 0.5));
  CHECK(tips[1] == Vec2(0.2, 0.2));
  CHECK(tips[2] == Vec2(0.6, 0.25));
}

TEST_CASE("cut cells: straight, rotated and kinked edge-to-edge cracks, per side exact", "[crack_quadrature]") {
  const auto cells = background_cell_quadrature(Domain::rectangle(unit), test::grid_options(5, 4, 6));
  SECTION("straight") { check_edge_to_edge(cells, {Vec2(0.0, 0.37), Vec2(1.0, 0.52)}, 6); }
  SECTION("rotated 30 degrees through the centre") {
    const double t = std::tan(std::numbers::pi / 6);
    check_edge_to_edge(cells, {Vec2(0.0, 0.5 - 0.5 * t), Vec2(1.0, 0.5 + 0.5 * t)}, 6);
  }
  SECTION("kinked, the kink inside a cell") {
    check_edge_to_edge(cells, {Vec2(0.0, 0.3), Vec2(0.45, 0.61), Vec2(1.0, 0.4)}, 6);
  }
  SECTION("through grid nodes, along cell diagonals") {
    const auto square = background_cell_quadrature(Domain::rectangle(unit), test::grid_options(4, 4, 6));
    check_edge_to_edge(square, {Vec2(0.0, 0.25), Vec2(0.75, 1.0)}, 6);
  }
  SECTION("along a grid line: nothing to cut on one side") {
    // y = 0.5 is a cell edge: the cells are not cut, and the points stay off the crack.
    CrackQuadratureReport report;
    const auto pieces = cut(cells, Domain::rectangle(unit), {{Vec2(0.0, 0.5), Vec2(1.0, 0.5)}}, 6, &report);
    CHECK(report.cut_cells == 0);
    CHECK(pieces.size() == cells.size());
  }
}

TEST_CASE("cut cells: FE triangles and quadrilaterals, clipped background cells", "[crack_quadrature]") {
  const Polyline crack{Vec2(0.0, 0.41), Vec2(0.53, 0.6), Vec2(1.0, 0.57)};
  SECTION("P1 triangles") {
    std::vector<std::array<Vec2, 3>> triangles;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        const Vec2 a(0.25 * i, 0.25 * j), b(0.25 * (i + 1), 0.25 * j), c(0.25 * (i + 1), 0.25 * (j + 1)),
            d(0.25 * i, 0.25 * (j + 1));
        triangles.push_back({a, b, c});
        triangles.push_back({a, d, c});  // clockwise on purpose
      }
    check_edge_to_edge(triangle_quadrature(triangles, 4), crack, 4);
  }
  SECTION("Q1 quadrilaterals") {
    std::vector<std::array<Vec2, 4>> quads;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        quads.push_back({Vec2(i / 3.0, j / 3.0), Vec2((i + 1) / 3.0, j / 3.0), Vec2((i + 1) / 3.0, (j + 1) / 3.0),
                         Vec2(i / 3.0, (j + 1) / 3.0)});
    check_edge_to_edge(quadrilateral_quadrature(quads, 4), crack, 4);
  }
  SECTION("background cells clipped by a hole and cut by the crack") {
    const Domain d = Domain::polygon({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)},
                                     {{Vec2(0.3, 0.62), Vec2(0.5, 0.62), Vec2(0.5, 0.85), Vec2(0.3, 0.85)}});
    const auto cells = background_cell_quadrature(d, test::grid_options(5, 4, 4));
    check_edge_to_edge(cells, {Vec2(0.0, 0.55), Vec2(1.0, 0.6)}, 4, d);
  }
  SECTION("background cells clipped by a slanted edge of a polygon") {
    // Pentagon with the edge (1, 0.7)–(0.6, 1); the crack y = 0.83 ends on it at x = 62/75.
    const Domain d = Domain::polygon({Vec2(0, 0), Vec2(1, 0), Vec2(1, 0.7), Vec2(0.6, 1), Vec2(0, 1)});
    const auto cells = background_cell_quadrature(d, test::grid_options(5, 5, 4));
    check_edge_to_edge(cells, {Vec2(0.0, 0.83), Vec2(62.0 / 75.0, 0.83)}, 4, d);
  }
}

TEST_CASE("cut cells: interior, edge and several cracks; tips on a node and on an edge", "[crack_quadrature]") {
  const Domain d = Domain::rectangle(unit);
  const auto check_whole = [&](const std::vector<QuadratureCell>& cells, const std::vector<Polyline>& cracks,
                               Index tip_cells, CrackQuadratureOptions o = {}) {
    CrackQuadratureReport report;
    const auto pieces = cut(cells, d, cracks, 5, &report, o);
    CHECK(report.tip_cells == tip_cells);
    CHECK(report.dropped_pieces == 0);
    CHECK(std::abs(total_weight(pieces) - 1.0) <= 1e-13);
    check_points(pieces, d, cracks);
    CHECK(worst_monomial_error(pieces, [](const Vec2&) { return true; }, d, Vec2(0.5, 0.5), 5) < 1e-12);
  };
  const auto cells = background_cell_quadrature(d, test::grid_options(4, 5, 5));  // lines x = k/4, y = k/5
  SECTION("interior crack with two tips inside cells") { check_whole(cells, {{Vec2(0.13, 0.33), Vec2(0.71, 0.52)}}, 2); }
  SECTION("edge crack") { check_whole(cells, {{Vec2(0.0, 0.47), Vec2(0.61, 0.47)}}, 1); }
  SECTION("kinked interior crack and a second crack") {
    check_whole(cells, {{Vec2(0.1, 0.1), Vec2(0.3, 0.35), Vec2(0.45, 0.3)}, {Vec2(1.0, 0.9), Vec2(0.62, 0.71)}}, 3);
  }
  SECTION("tip on a node: the four cells around it") { check_whole(cells, {{Vec2(0.0, 0.3), Vec2(0.5, 0.4)}}, 4); }
  SECTION("tip on a cell edge: the two cells beside it") { check_whole(cells, {{Vec2(0.0, 0.3), Vec2(0.5, 0.5)}}, 2); }
  SECTION("the graded tip rule, tips inside cells and on a node") {
    CrackQuadratureOptions o;
    o.tip_rule = CrackTipRule::graded;
    check_whole(cells, {{Vec2(0.13, 0.33), Vec2(0.71, 0.52)}}, 2, o);
    check_whole(cells, {{Vec2(0.0, 0.3), Vec2(0.5, 0.4)}}, 4, o);
  }
}

TEST_CASE("cut cells: tiny cut fractions", "[crack_quadrature]") {
  const Domain d = Domain::rectangle(unit);
  const auto cells = background_cell_quadrature(d, test::grid_options(4, 4, 4));
  SECTION("a crack 1e-8 of a cell width from a cell edge is kept, exactly") {
    const double y = 0.5 + 1e-8 * 0.25;
    check_edge_to_edge(cells, {Vec2(0.0, y), Vec2(1.0, y)}, 4);
  }
  SECTION("a crack 1e-8 of a cell width from a cell edge with a tip just past a node") {
    const double y = 0.5 + 1e-8 * 0.25;
    const std::vector<Polyline> cracks{{Vec2(0.0, y), Vec2(0.5 + 2.5e-9, y)}};
    CrackQuadratureReport report;
    const auto pieces = cut(cells, d, cracks, 4, &report);
    CHECK(report.dropped_pieces == 0);
    CHECK(std::abs(total_weight(pieces) - 1.0) <= 1e-13);
    check_points(pieces, d, cracks);
  }
  SECTION("a crack 1e-15 of a cell width from a cell edge runs along it: nothing is cut") {
    const double y = 0.5 + 1e-15 * 0.25;
    CrackQuadratureReport report;
    const auto pieces = cut(cells, d, {{Vec2(0.0, y), Vec2(1.0, y)}}, 4, &report);
    CHECK(report.cut_cells == 0);
    check_points(pieces, d, {{Vec2(0.0, y), Vec2(1.0, y)}});
  }
  SECTION("below the threshold (1e-13 of a cell): the slivers are dropped and counted") {
    const double y = 0.5 + 1e-13 * 0.25;
    const std::vector<Polyline> cracks{{Vec2(0.0, y), Vec2(1.0, y)}};
    CrackQuadratureReport report;
    const auto pieces = cut(cells, d, cracks, 4, &report);
    CHECK(report.cut_cells == 4);
    CHECK(report.dropped_pieces == 4);
    CHECK(report.dropped_area <= 1e-13 * 0.25);
    CHECK(std::abs(total_weight(pieces) - 1.0) <= 1e-13);
    check_points(pieces, d, cracks);
  }
}

namespace {

// ∫_box 1/r dA for a rectangle with a corner at the tip and sides x, y > 0.
double inverse_r_corner(double x, double y) { return x * std::asinh(y / x) + y * std::asinh(x / y); }

// ∫ over [−1, 1]² of |∇(√r·sin(θ/2))|² = 1/(4r) about the tip t (inside the box).
double gradient_square_exact(const Vec2& t) {
  const double l = 1.0 + t.x(), r = 1.0 - t.x(), b = 1.0 + t.y(), u = 1.0 - t.y();
  return 0.25 * (inverse_r_corner(l, b) + inverse_r_corner(l, u) + inverse_r_corner(r, b) + inverse_r_corner(r, u));
}

// Crack from the left side of [−1, 1]² to the tip t, along y = t.y: θ about t measured from +x.
double branch_gradient_square(const Vec2& x, const Vec2& t) { return 0.25 / (x - t).norm(); }

// φ(x) ∂x(√r sin(θ/2)) = −φ sin(θ/2) / (2√r) with φ = (1 + x)(1 + y)/4 (a Q1 hat on the box).
double hat_times_gradient(const Vec2& x, const Vec2& t) {
  const Vec2 y = x - t;
  const double theta = std::atan2(y.y(), y.x());
  return -0.25 * (1 + x.x()) * (1 + x.y()) * std::sin(0.5 * theta) / (2.0 * std::sqrt(y.norm()));
}

// Its reference by the radial integral in closed form (powers r^{k+1/2}) and Gauss–Legendre in θ
// on the pieces between the corner directions and the crack (smooth there, 80 points each).
double hat_times_gradient_reference(const Vec2& t) {
  std::vector<double> cuts{-std::numbers::pi, std::numbers::pi};
  for (const Vec2& corner : {Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)})
    cuts.push_back(std::atan2(corner.y() - t.y(), corner.x() - t.x()));
  std::sort(cuts.begin(), cuts.end());
  const GaussRule1D g = gauss_legendre(80);
  double sum = 0.0;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double a = cuts[k], b = cuts[k + 1];
    for (Index i = 0; i < g.size(); ++i) {
      const double th = 0.5 * (a + b) + 0.5 * (b - a) * g.nodes[i];
      const double c = std::cos(th), s = std::sin(th);
      double R = std::numeric_limits<double>::infinity();
      if (c > 0) R = std::min(R, (1 - t.x()) / c);
      if (c < 0) R = std::min(R, (-1 - t.x()) / c);
      if (s > 0) R = std::min(R, (1 - t.y()) / s);
      if (s < 0) R = std::min(R, (-1 - t.y()) / s);
      // φ = (1 + t.x + r c)(1 + t.y + r s)/4 = (p0 + p1 r + p2 r²)/4; ∫0^R φ r^{1/2} dr
      const double ax = 1 + t.x(), ay = 1 + t.y();
      const double p0 = ax * ay, p1 = ax * s + ay * c, p2 = c * s;
      const double radial = p0 * std::pow(R, 1.5) / 1.5 + p1 * std::pow(R, 2.5) / 2.5 + p2 * std::pow(R, 3.5) / 3.5;
      sum += 0.5 * (b - a) * g.weights[i] * (-0.25 * std::sin(0.5 * th) / 2.0) * radial;
    }
  }
  return sum;
}

struct TipResult {
  double gradient_error = 0.0, product_error = 0.0;
  Index points = 0;
  CrackQuadratureReport report;
};

// [−1, 1]² on n × n background cells (default: one cell, the tip cell alone).
TipResult tip_errors(const Vec2& tip, const CrackQuadratureOptions& o, Index n = 1) {
  const Domain d = Domain::rectangle(Box{Vec2(-1, -1), Vec2(1, 1)});
  const std::vector<Polyline> cracks{{Vec2(-1, tip.y()), tip}};
  CrackQuadratureReport report;
  const auto cells =
      cut_cells_by_cracks(background_cell_quadrature(d, test::grid_options(n, n, o.degree)), d, cracks, {tip}, o, &report);
  double g = 0.0, p = 0.0;
  for (const auto& c : cells)
    for (const auto& q : c.points) {
      g += q.weight * branch_gradient_square(q.x, tip);
      p += q.weight * hat_times_gradient(q.x, tip);
    }
  return {std::abs(g - gradient_square_exact(tip)) / gradient_square_exact(tip),
          std::abs(p - hat_times_gradient_reference(tip)) / std::abs(hat_times_gradient_reference(tip)),
          total_points(cells), report};
}

}  // namespace

TEST_CASE("tip rule: the references", "[crack_quadrature]") {
  // Centred: 2·ln(1 + √2) for ∫ 1/(4r) over [−1, 1]².
  CHECK(gradient_square_exact(Vec2(0, 0)) == Approx(2.0 * std::log(1.0 + std::sqrt(2.0))).epsilon(1e-15));
  // The product reference against a high-order almost-polar rule (the reference uses no cut cells).
  CrackQuadratureOptions o;
  o.degree = 4;
  o.tip_radial_points = 8;
  o.tip_angular_points = 30;
  CHECK(tip_errors(Vec2(0.3, 0.1), o).product_error < 1e-13);
  CHECK(tip_errors(Vec2(0.0, 0.0), o).gradient_error < 1e-14);
}

TEST_CASE("tip rule: almost-polar convergence of |grad(sqrt(r) sin(theta/2))|^2 and the PU products",
          "[crack_quadrature]") {
  // The radial direction is exact for both integrands: the error is the angular one, exponential
  // in the angular points.
  for (const Vec2& tip : {Vec2(0.0, 0.0), Vec2(0.3, 0.1)}) {
    CrackQuadratureOptions o;
    o.degree = 4;
    std::vector<double> errors;
    for (int n : {4, 8, 12, 16}) {
      o.tip_angular_points = n;
      o.tip_radial_points = 6;
      const TipResult r = tip_errors(tip, o);
      errors.push_back(std::max(r.gradient_error, r.product_error));
    }
    CAPTURE(tip, errors[0], errors[1], errors[2], errors[3]);
    CHECK(errors[1] < 3e-5);
    CHECK(errors[3] < 1e-10);
    // Exponential: each 4 more angular points gain ≥ 2 digits.
    CHECK(errors[1] < 1e-2 * errors[0]);
    CHECK(errors[2] < 1e-2 * errors[1]);
  }
}

TEST_CASE("tip rule: the tip cell's neighbours get fans about their point nearest the tip", "[crack_quadrature]") {
  // [−1, 1]² on 8 × 8 cells, tip (0.3, 0.1) at 0.4 of a cell from the tip cell's lower edge: with
  // the default defaults (degree 4, near_tip_distance 1) both integrands to < 2e-7; without the
  // neighbours' fans the degree-4 rule there leaves ~1e-4 and ~1e-5.
  const Vec2 tip(0.3, 0.1);
  CrackQuadratureOptions o;
  o.degree = 4;
  const TipResult with = tip_errors(tip, o, 8);
  o.near_tip_distance = 0.0;
  const TipResult without = tip_errors(tip, o, 8);
  CAPTURE(with.gradient_error, with.product_error, without.gradient_error, without.product_error);
  CHECK(with.gradient_error < 2e-7);
  CHECK(with.product_error < 2e-7);
  CHECK(without.gradient_error > 100.0 * with.gradient_error);
  CHECK(without.product_error > 10.0 * with.product_error);
}

TEST_CASE("tip rule: the report counts the points of the tip, near-tip and cut cells; halving the angular "
          "points halves them and costs digits",
          "[crack_quadrature]") {
  // [−1, 1]² on 8 × 8 cells, degree 4 (tensor rule of the uncut cells), tip (0.3, 0.1): the
  // almost-polar rule gives radial × angular points to every fan triangle, so tip_points and
  // near_tip_points are multiples of 6 × 10 (the default counts at degree 4) and halve exactly with
  // angular 5; the plain rule's cells keep their points. The halved rule is not accurate enough:
  // the error of the PU × branch-gradient integrand grows from 1.3e-7 to 4.4e-6 (> 10×), which is
  // why the defaults keep 10 (docs/results-growth.md: the tip and near-tip cells
  // hold 3–9 % of a problem's points, so halving them saves at most 5 %).
  const Vec2 tip(0.3, 0.1);
  const Domain d = Domain::rectangle(Box{Vec2(-1, -1), Vec2(1, 1)});
  CrackQuadratureOptions o;
  o.degree = 4;
  const Index per_cell = total_points(background_cell_quadrature(d, test::grid_options(8, 8, o.degree))) / 64;
  const TipResult full = tip_errors(tip, o, 8);
  const CrackQuadratureReport& r = full.report;
  CAPTURE(r.tip_points, r.near_tip_points, r.cut_points, r.tip_cells, r.near_tip_cells, r.cut_cells, full.points);
  CHECK(r.tip_cells == 1);
  CHECK(r.near_tip_cells > 0);
  CHECK(r.tip_points > 0);
  CHECK(r.tip_points % 60 == 0);
  CHECK(r.near_tip_points % 60 == 0);
  CHECK(r.cut_points > 0);
  // Every point is in a cell the crack rules made or in an untouched cell (which keeps its outline
  // and its grid rule; the pieces have none).
  const auto cells = cut_cells_by_cracks(background_cell_quadrature(d, test::grid_options(8, 8, o.degree)), d,
                                         {{Vec2(-1, tip.y()), tip}}, {tip}, o);
  Index untouched = 0, untouched_points = 0;
  for (const auto& c : cells)
    if (!c.outline.empty()) ++untouched, untouched_points += static_cast<Index>(c.points.size());
  CHECK(untouched_points == untouched * per_cell);
  CHECK(untouched < 64 - r.tip_cells - r.near_tip_cells);
  CHECK(full.points == r.tip_points + r.near_tip_points + r.cut_points + untouched_points);
  o.tip_angular_points = 5;
  const TipResult half = tip_errors(tip, o, 8);
  CAPTURE(full.gradient_error, full.product_error, half.gradient_error, half.product_error);
  CHECK(2 * half.report.tip_points == r.tip_points);
  CHECK(2 * half.report.near_tip_points == r.near_tip_points);
  CHECK(half.report.cut_points == r.cut_points);
  CHECK(std::max(full.gradient_error, full.product_error) < 2e-7);
  CHECK(std::max(half.gradient_error, half.product_error) > 10.0 * std::max(full.gradient_error, full.product_error));
}

TEST_CASE("tip rule: almost-polar vs graded quadtree per point (docs/results-cracks.md)", "[.][crack_tip_study]") {
  std::printf("%-24s %-22s %8s %12s %12s\n", "tip", "rule", "points", "grad^2 err", "product err");
  for (const Vec2& tip : {Vec2(0.0, 0.0), Vec2(0.3, 0.1)}) {
    char name[32];
    std::snprintf(name, sizeof name, "(%.1f, %.1f)", tip.x(), tip.y());
    for (int n : {2, 3, 4, 6, 8, 10, 12, 16}) {
      CrackQuadratureOptions o;
      o.degree = 4;
      o.tip_angular_points = n;
      o.tip_radial_points = 6;
      const TipResult r = tip_errors(tip, o);
      char rule[32];
      std::snprintf(rule, sizeof rule, "polar 6x%d", n);
      std::printf("%-24s %-22s %8ld %12.3e %12.3e\n", name, rule, long(r.points), r.gradient_error, r.product_error);
    }
    for (int n : {2, 3, 4, 6}) {
      CrackQuadratureOptions o;
      o.degree = 4;
      o.tip_angular_points = n + 2;
      o.tip_radial_points = n;
      const TipResult r = tip_errors(tip, o);
      char rule[32];
      std::snprintf(rule, sizeof rule, "polar %dx%d", n, n + 2);
      std::printf("%-24s %-22s %8ld %12.3e %12.3e\n", name, rule, long(r.points), r.gradient_error, r.product_error);
    }
    // On n × n cells: the tip cell's neighbours matter (near_tip_distance 1 vs 0), and the
    // graded quadtree (8 levels) refines the tip cell only.
    for (Index n : {2, 4, 8, 16})
      for (int variant = 0; variant < 3; ++variant) {
        CrackQuadratureOptions o;
        o.degree = 4;
        if (variant == 1) o.near_tip_distance = 0.0;
        if (variant == 2) o.tip_rule = CrackTipRule::graded, o.graded_levels = 8;
        const TipResult r = tip_errors(tip, o, n);
        char rule[64];
        std::snprintf(rule, sizeof rule, "%s %ldx%ld cells", variant == 0 ? "polar+near" : variant == 1 ? "polar" : "graded L=8",
                      long(n), long(n));
        std::printf("%-24s %-22s %8ld %12.3e %12.3e\n", name, rule, long(r.points), r.gradient_error, r.product_error);
      }
    for (int degree : {4, 8, 12})
    for (int levels : {2, 4, 8, 12, 16}) {
      CrackQuadratureOptions o;
      o.degree = degree;
      o.tip_rule = CrackTipRule::graded;
      o.graded_levels = levels;
      const TipResult r = tip_errors(tip, o);
      char rule[32];
      std::snprintf(rule, sizeof rule, "graded d=%d L=%d", degree, levels);
      std::printf("%-24s %-22s %8ld %12.3e %12.3e\n", name, rule, long(r.points), r.gradient_error, r.product_error);
    }
  }
}

TEST_CASE("tip rule: a cell whose point nearest the tip lies next to one of its vertices keeps its fan",
          "[crack_quadrature]") {
  // The growth plate of docs/results-growth.md ("Conditioning of the growth plate"): a tip 1.4e-6
  // from a mesh node, so the near-tip cells around the node are fanned about a point projected onto
  // an edge within ~1e-7 of the node. That point lies off the edge by rounding (~1e-17); the side
  // test, relative to |a − p|·|b − p|, took it for outside, and the cell got the polynomial rule
  // (K_I moved by up to 6e-5 for tip moves of 1e-14). Here: one triangle, not axis-aligned (so
  // that the projection rounds), the tip outside it at 1.4e-6 from edge ab, its foot at distance
  // `along` from vertex a; every case must give the fan: two triangles (the edges bc and ca seen
  // from the foot; ab runs through it) of radial × angular points, weights summing to the area.
  const Vec2 a(0.2, 0.1), b(0.31, 0.13), c(0.25, 0.2);
  const Vec2 u = (b - a).normalized(), inward(-u.y(), u.x());
  const double area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  const Domain d = Domain::rectangle(Box{Vec2(0, 0), Vec2(1, 1)});
  CrackQuadratureOptions o;
  o.degree = 4;
  o.tip_radial_points = 6;
  o.tip_angular_points = 10;
  int cases = 0;
  for (const double along : {1e-9, 3e-9, 1e-8, 3e-8, 1e-7, 2e-7, 5e-7, 1e-6})
    for (const double off : {1.4e-6, 1.1e-6, 7e-7}) {
      const Vec2 tip = a + along * u - off * inward;
      QuadratureCell cell;
      cell.outline = {a, b, c};
      cell.bounds = Box{a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)};
      cell.points = {{(a + b + c) / 3.0, area}};
      CrackQuadratureReport r;
      const auto out = cut_cells_by_cracks({cell}, d, {{tip - 0.1 * inward, tip}}, {tip}, o, &r);
      double sum = 0.0;
      for (const auto& q : out.at(0).points) sum += q.weight;
      CAPTURE(along, off, r.near_tip_cells, r.near_tip_points, r.dropped_triangles);
      CHECK(r.near_tip_cells == 1);
      CHECK(r.near_tip_points == 2 * 6 * 10);
      CHECK(sum == Approx(area).epsilon(1e-12));
      ++cases;
    }
  CHECK(cases == 24);
}
