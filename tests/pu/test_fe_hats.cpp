// FE hat functions as a PU (Fries & Matthies 2004, §4.1): Kronecker delta, exact linear (P1)
// and bilinear (Q1) reproduction, the mesh exposed for integration, and the errors.
#include <catch2/catch.hpp>
#include <random>

#include "core/errors.hpp"
#include "pu/fe_hats.hpp"

using namespace pum;

namespace {

const Box box{Vec2(-2.0, 1.0), Vec2(1.0, 3.0)};

std::vector<Vec2> random_points(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x;
  for (int i = 0; i < count; ++i) x.emplace_back(box.lo.x() + box.width() * u(rng), box.lo.y() + box.height() * u(rng));
  return x;
}

// u_h(x) = Σ φ_i(x) u(x_i) with its gradient and ∂xy.
struct Interpolant {
  double value = 0.0;
  Vec2 gradient = Vec2::Zero();
  double dxy = 0.0;
};

template <typename F>
Interpolant interpolate(const FiniteElementHats& pu, const Vec2& x, F&& u) {
  PuEvaluation ev;
  pu.evaluate(x, Derivatives::hessians, ev);
  Interpolant r;
  for (Index a = 0; a < ev.size(); ++a) {
    const double ui = u(pu.node(ev.nodes[static_cast<std::size_t>(a)]));
    r.value += ev.values(a) * ui;
    r.gradient += ev.gradients.row(a).transpose() * ui;
    r.dxy += ev.hessians(a, 1) * ui;
  }
  return r;
}

}  // namespace

TEST_CASE("FE hats: Kronecker delta at the nodes", "[pu][fe]") {
  const auto element = GENERATE(FeElement::p1_triangle, FeElement::q1_quadrilateral);
  const FiniteElementHats pu(box, 6, 4, element);
  REQUIRE(pu.node_count() == 7 * 5);
  CHECK(pu.is_interpolating());
  CHECK(pu.consistency_order() == 1);
  const NodeCloud grid = regular_grid(box, 7, 5);
  PuEvaluation ev;
  for (Index j = 0; j < pu.node_count(); ++j) {
    CHECK(pu.node(j) == grid.points[static_cast<std::size_t>(j)]);
    pu.evaluate(pu.node(j), Derivatives::values, ev);
    bool found = false;
    for (Index a = 0; a < ev.size(); ++a) {
      const bool self = ev.nodes[static_cast<std::size_t>(a)] == j;
      found = found || self;
      CHECK(std::abs(ev.values(a) - (self ? 1.0 : 0.0)) <= 1e-15);
    }
    CHECK(found);
  }
}

TEST_CASE("FE hats: exact linear (P1) and bilinear (Q1) reproduction", "[pu][fe]") {
  const auto element = GENERATE(FeElement::p1_triangle, FeElement::q1_quadrilateral);
  const FiniteElementHats pu(box, 9, 7, element);
  auto linear = [](const Vec2& y) { return 0.7 - 1.3 * y.x() + 2.1 * y.y(); };
  auto bilinear = [](const Vec2& y) { return 0.4 + y.x() - 0.5 * y.y() + 1.7 * y.x() * y.y(); };
  double e_lin = 0.0, e_lin_grad = 0.0, e_bil = 0.0, e_bil_grad = 0.0, e_bil_dxy = 0.0;
  for (const Vec2& x : random_points(1000, 3)) {
    const Interpolant l = interpolate(pu, x, linear);
    e_lin = std::max(e_lin, std::abs(l.value - linear(x)));
    e_lin_grad = std::max(e_lin_grad, (l.gradient - Vec2(-1.3, 2.1)).cwiseAbs().maxCoeff());
    const Interpolant b = interpolate(pu, x, bilinear);
    e_bil = std::max(e_bil, std::abs(b.value - bilinear(x)));
    e_bil_grad = std::max(e_bil_grad, (b.gradient - Vec2(1.0 + 1.7 * x.y(), -0.5 + 1.7 * x.x())).cwiseAbs().maxCoeff());
    e_bil_dxy = std::max(e_bil_dxy, std::abs(b.dxy - 1.7));
  }
  // |u| ≤ ~10 on the box: 1e-13 absolute is ~1e-14 relative.
  CHECK(e_lin <= 1e-13);
  CHECK(e_lin_grad <= 1e-12);
  if (element == FeElement::q1_quadrilateral) {
    CHECK(e_bil <= 1e-13);
    CHECK(e_bil_grad <= 1e-12);
    CHECK(e_bil_dxy <= 1e-12);
  } else {
    CHECK(e_bil > 1e-3);  // P1 does not reproduce xy: the checks above can fail
  }
}

TEST_CASE("FE hats: the mesh for integration", "[pu][fe]") {
  const auto element = GENERATE(FeElement::p1_triangle, FeElement::q1_quadrilateral);
  const Index nx = 5, ny = 3;
  const FiniteElementHats pu(box, nx, ny, element);
  const bool tri = element == FeElement::p1_triangle;
  REQUIRE(pu.element_count() == (tri ? 2 : 1) * nx * ny);
  double area = 0.0;
  for (Index e = 0; e < pu.element_count(); ++e) {
    const auto v = pu.element_vertices(e);
    REQUIRE(v.size() == (tri ? 3u : 4u));
    // Counter-clockwise: positive shoelace area.
    double a = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Vec2 &p = pu.node(v[i]), &q = pu.node(v[(i + 1) % v.size()]);
      a += 0.5 * (p.x() * q.y() - q.x() * p.y());
    }
    CHECK(a > 0.0);
    area += a;
    const Box b = pu.element_box(e);
    for (Index i : v) {
      CHECK(b.contains(pu.node(i)));
      const Box s = pu.support_box(i);
      CHECK(s.contains(b.lo));
      CHECK(s.contains(b.hi));
    }
    // The centroid is located in its own element.
    Vec2 c = Vec2::Zero();
    for (Index i : v) c += pu.node(i) / double(v.size());
    CHECK(pu.locate(c) == e);
  }
  CHECK(area == Approx(box.width() * box.height()).epsilon(1e-14));
}

TEST_CASE("FE hats: points on shared edges pick one element; outside the box is an error", "[pu][fe]") {
  const auto element = GENERATE(FeElement::p1_triangle, FeElement::q1_quadrilateral);
  const FiniteElementHats pu(box, 3, 2, element);
  const double hx = box.width() / 3, hy = box.height() / 2;
  // A point on the vertical edge between cells 0 and 1 (row 0) goes to the cell on its right;
  // the upper and right boundaries belong to the last cells.
  const Vec2 edge(box.lo.x() + hx, box.lo.y() + 0.25 * hy);
  const Index cell_right = 1, cell_top_right = (2 - 1) * 3 + 2;
  const Index e = pu.locate(edge);
  CHECK((element == FeElement::q1_quadrilateral ? e : e / 2) == cell_right);
  CHECK((element == FeElement::q1_quadrilateral ? pu.locate(box.hi) : pu.locate(box.hi) / 2) == cell_top_right);
  // Both sides agree on the shared edge (continuity), so the choice does not change φ.
  PuEvaluation on, left;
  pu.evaluate(edge, Derivatives::values, on);
  pu.evaluate(edge - Vec2(1e-14, 0.0), Derivatives::values, left);
  for (Index a = 0; a < on.size(); ++a)
    for (Index b = 0; b < left.size(); ++b)
      if (on.nodes[static_cast<std::size_t>(a)] == left.nodes[static_cast<std::size_t>(b)])
        CHECK(std::abs(on.values(a) - left.values(b)) <= 1e-13);
  CHECK(on.values.sum() == Approx(1.0).epsilon(1e-15));
  // Outside: typed error with the point.
  for (const Vec2& x : {Vec2(box.hi.x() + 1e-12, 2.0), Vec2(0.0, box.lo.y() - 1.0)}) {
    try {
      pu.evaluate(x, Derivatives::values, on);
      FAIL("no error");
    } catch (const PartitionOfUnityError& err) {
      CHECK(err.point == x);
      CHECK(err.neighbours == 0);
    }
  }
  CHECK_THROWS_AS(FiniteElementHats(box, 0, 2, element), InputError);
  CHECK_THROWS_AS(FiniteElementHats(Box{Vec2(0, 0), Vec2(0, 1)}, 2, 2, element), InputError);
}
