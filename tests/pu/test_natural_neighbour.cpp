// Sibson and Laplace natural-neighbour PUs: reproduction properties, analytic values on a
// cocircular grid, gradients against finite differences, nodes, hull, outside, errors.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>
#include <thread>

#include "core/errors.hpp"
#include "pu/central_differences.hpp"
#include "pu/natural_neighbour.hpp"

using namespace pum;

namespace {

const Box unit_box{Vec2(0.0, 0.0), Vec2(1.0, 1.0)};

struct NodeSet {
  const char* name;
  NodeCloud nodes;
};

std::vector<NodeSet> node_sets() {
  return {{"regular 11x11 (cocircular)", regular_grid(unit_box, 11, 11)},
          {"perturbed 11x11, 0.4", perturbed_grid(unit_box, 11, 11, 0.4, 5)},
          {"halton 100 + 8 per edge", halton_points(unit_box, 100, 8)}};
}

double value_of(const PuEvaluation& e, Index node) {
  const auto it = std::find(e.nodes.begin(), e.nodes.end(), node);
  return it == e.nodes.end() ? 0.0 : e.values[it - e.nodes.begin()];
}

// Residuals of the reproduction properties at one evaluation.
struct Residuals {
  double unity = 0, linear = 0, nullity = 0, gradient_linear = 0, min_value = 1;
};

Residuals residuals(const PartitionOfUnity& pu, const Vec2& x, const PuEvaluation& e) {
  Residuals r;
  Vec2 sum_x = Vec2::Zero(), sum_g = Vec2::Zero();
  Eigen::Matrix2d sum_gx = Eigen::Matrix2d::Zero();
  for (Index k = 0; k < e.size(); ++k) {
    const Vec2& xi = pu.node(e.nodes[static_cast<size_t>(k)]);
    sum_x += e.values[k] * xi;
    r.min_value = std::min(r.min_value, e.values[k]);
    if (e.gradients.rows() == e.size()) {
      const Vec2 g = e.gradients.row(k).transpose();
      sum_g += g;
      sum_gx += xi * g.transpose();  // Σ x_i ⊗ ∇φ_i = I
    }
  }
  r.unity = std::abs(e.values.sum() - 1.0);
  r.linear = (sum_x - x).norm();
  r.nullity = sum_g.norm();
  r.gradient_linear = (sum_gx - Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff();
  return r;
}

}  // namespace

TEST_CASE("natural neighbours: PU, linear precision, positivity, gradients at random points",
          "[pu][natural_neighbour]") {
  const auto kind = GENERATE(NaturalNeighbourKind::sibson, NaturalNeighbourKind::laplace);
  for (const NodeSet& set : node_sets()) {
    INFO(set.name);
    const NaturalNeighbour pu(set.nodes, kind);
    INFO(pu.name());
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    PuEvaluation e, ep, em;
    Residuals worst;
    double worst_fd = 0.0;
    int fd_checked = 0;
    for (int n = 0; n < 400; ++n) {
      const Vec2 x(u(rng), u(rng));
      pu.evaluate(x, Derivatives::gradients, e);
      const Residuals r = residuals(pu, x, e);
      worst.unity = std::max(worst.unity, r.unity);
      worst.linear = std::max(worst.linear, r.linear);
      worst.nullity = std::max(worst.nullity, r.nullity / e.gradients.cwiseAbs().maxCoeff());
      worst.gradient_linear = std::max(worst.gradient_linear, r.gradient_linear);
      worst.min_value = std::min(worst.min_value, r.min_value);
      // Central differences: skip a point whose stencil crosses a Delaunay circle or comes near one.
      const auto fd = central_differences(pu, x, e, ep, em);
      if (!fd) continue;
      ++fd_checked;
      worst_fd = std::max(
          worst_fd, (*fd - e.gradients).cwiseAbs().maxCoeff() / e.gradients.cwiseAbs().maxCoeff());
    }
    // Measured (Release): unity ≤ 4e-16, linear ≤ 4e-16, nullity ≤ 3e-14, Σx⊗∇φ − I ≤ 3.3e-13,
    // FD ≤ 1.2e-8 (the FD error itself), over ≥ 387 of 400 points.
    CHECK(worst.unity < 1e-13);
    CHECK(worst.linear < 1e-13);
    CHECK(worst.min_value >= 0.0);
    CHECK(worst.nullity < 1e-13);
    CHECK(worst.gradient_linear < 1e-12);
    CHECK(fd_checked > 300);
    CHECK(worst_fd < 1e-6);
  }
}

TEST_CASE("natural neighbours: analytic values on a cocircular grid", "[pu][natural_neighbour]") {
  // Grid spacing h = 0.1, node (i, j) = 11 j + i at (i h, j h). Every cell has four cocircular
  // corners, so CGAL splits it arbitrarily; the coordinates must not depend on the split.
  const NodeCloud grid = regular_grid(unit_box, 11, 11);
  const NaturalNeighbour sibson(grid, NaturalNeighbourKind::sibson);
  const NaturalNeighbour laplace(grid, NaturalNeighbourKind::laplace);
  PuEvaluation e;
  auto id = [](int i, int j) { return static_cast<Index>(11 * j + i); };

  // Midpoint of the grid edge (0.4,0.5)–(0.5,0.5): the conflict zone is the two cells above and
  // below; the cell of x is the hexagon (0.75,±0.5), (0.5,±0.625), (0.25,±0.5) (in units of h,
  // relative to (0.4, 0.5)). Sibson: stolen areas 1/4, 1/4 and 4 × 1/64 of 9/16 in total -> 4/9
  // and 1/36. Laplace: s/h = 1/0.25 = 4 for the edge ends and 0.2795/0.5590 = 1/2 for the four
  // others -> 4/10 and 1/20.
  const Vec2 x(0.45, 0.5);
  sibson.evaluate(x, Derivatives::gradients, e);
  REQUIRE(e.size() == 6);
  CHECK(value_of(e, id(4, 5)) == Approx(4.0 / 9.0).margin(1e-14));
  CHECK(value_of(e, id(5, 5)) == Approx(4.0 / 9.0).margin(1e-14));
  for (const Index n : {id(4, 4), id(5, 4), id(4, 6), id(5, 6)})
    CHECK(value_of(e, n) == Approx(1.0 / 36.0).margin(1e-14));
  laplace.evaluate(x, Derivatives::gradients, e);
  REQUIRE(e.size() == 6);
  CHECK(value_of(e, id(4, 5)) == Approx(0.4).margin(1e-14));
  CHECK(value_of(e, id(5, 5)) == Approx(0.4).margin(1e-14));
  for (const Index n : {id(4, 4), id(5, 4), id(4, 6), id(5, 6)})
    CHECK(value_of(e, n) == Approx(0.05).margin(1e-14));

  // Cell centre (on the diagonal CGAL chose, whichever it is): the four corners, 1/4 each; by
  // symmetry ∇φ of the lower-left corner is −g(1, 1) for some g > 0, the same for both kinds.
  for (const NaturalNeighbour* pu : {&sibson, &laplace}) {
    pu->evaluate(Vec2(0.45, 0.55), Derivatives::gradients, e);
    REQUIRE(e.size() == 4);
    for (const Index n : {id(4, 5), id(5, 5), id(4, 6), id(5, 6)})
      CHECK(value_of(e, n) == Approx(0.25).margin(1e-14));
    const Vec2 g = e.gradients.row(0).transpose();  // node id(4,5) is the smallest index
    CHECK(e.nodes[0] == id(4, 5));
    CHECK(g.x() < 0.0);
    CHECK(g.x() == Approx(g.y()).margin(1e-12));
  }
}

TEST_CASE("natural neighbours: Kronecker delta at the nodes, finite gradients",
          "[pu][natural_neighbour]") {
  const auto kind = GENERATE(NaturalNeighbourKind::sibson, NaturalNeighbourKind::laplace);
  for (const NodeSet& set : node_sets()) {
    INFO(set.name);
    const NaturalNeighbour pu(set.nodes, kind);
    PuEvaluation e;
    double worst_delta = 0.0, worst_nullity = 0.0, worst_linear = 0.0;
    for (Index i = 0; i < pu.node_count(); ++i) {
      pu.evaluate(pu.node(i), Derivatives::gradients, e);
      REQUIRE(e.gradients.allFinite());
      for (Index k = 0; k < e.size(); ++k)
        worst_delta = std::max(
            worst_delta, std::abs(e.values[k] - (e.nodes[static_cast<size_t>(k)] == i ? 1 : 0)));
      CHECK(value_of(e, i) == 1.0);
      const Residuals r = residuals(pu, pu.node(i), e);
      worst_nullity = std::max(worst_nullity, r.nullity / e.gradients.cwiseAbs().maxCoeff());
      worst_linear = std::max(worst_linear, r.gradient_linear);
    }
    CHECK(worst_delta == 0.0);
    // The gradient returned at a node is that of the P1 interpolant on an incident triangle.
    CHECK(worst_nullity < 1e-14);
    CHECK(worst_linear < 1e-13);
  }
}

TEST_CASE("natural neighbours: on Delaunay edges and at circumcentres", "[pu][natural_neighbour]") {
  const auto kind = GENERATE(NaturalNeighbourKind::sibson, NaturalNeighbourKind::laplace);
  for (const NodeSet& set : node_sets()) {
    INFO(set.name);
    const NaturalNeighbour pu(set.nodes, kind);
    const auto triangles = pu.delaunay_triangles();
    PuEvaluation e;
    Residuals worst;
    double area = 0.0;
    for (const auto& t : triangles) {
      const Vec2 &a = pu.node(t[0]), &b = pu.node(t[1]), &c = pu.node(t[2]);
      const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      REQUIRE(area2 > 0.0);  // counter-clockwise
      area += 0.5 * area2;
      // Edge points at 1/2 and 1/3 (hull edges included: there the 1D interpolant), centroid.
      for (const Vec2& x : {Vec2(0.5 * (a + b)), Vec2((2 * b + c) / 3), Vec2((c + 2 * a) / 3),
                            Vec2((a + b + c) / 3)}) {
        pu.evaluate(x, Derivatives::gradients, e);
        const Residuals r = residuals(pu, x, e);
        worst.unity = std::max(worst.unity, r.unity);
        worst.linear = std::max(worst.linear, r.linear);
        worst.min_value = std::min(worst.min_value, r.min_value);
        REQUIRE(e.gradients.allFinite());
      }
    }
    CHECK(area == Approx(1.0).margin(1e-13));
    CHECK(worst.unity < 1e-13);
    CHECK(worst.linear < 1e-13);
    CHECK(worst.min_value >= 0.0);
  }
  // Regular grid: 2 triangles per cell.
  CHECK(NaturalNeighbour(regular_grid(unit_box, 11, 7), kind).delaunay_triangles().size() == 120);
}

TEST_CASE("natural neighbours: on the hull, within its tolerance, and outside",
          "[pu][natural_neighbour]") {
  const auto kind = GENERATE(NaturalNeighbourKind::sibson, NaturalNeighbourKind::laplace);
  const NaturalNeighbour pu(regular_grid(unit_box, 11, 11), kind);
  PuEvaluation e;
  CHECK(pu.hull_tolerance() == Approx(1e-12 * std::sqrt(2.0)).epsilon(1e-14));
  // Bottom edge between nodes 4 (0.4, 0) and 5 (0.5, 0): exactly on it, and 5e-13 (< tolerance)
  // inside and outside: 1D linear interpolation, tangential gradient ±(10, 0).
  for (const double y : {0.0, 5e-13, -5e-13}) {
    pu.evaluate(Vec2(0.43, y), Derivatives::gradients, e);
    REQUIRE(e.size() == 2);
    CHECK(e.nodes == std::vector<Index>{4, 5});
    CHECK(e.values[0] == Approx(0.7).margin(1e-14));
    CHECK(e.values[1] == Approx(0.3).margin(1e-14));
    CHECK(e.gradients(0, 0) == Approx(-10.0).epsilon(1e-13));
    CHECK(e.gradients(1, 0) == Approx(10.0).epsilon(1e-13));
    CHECK(e.gradients.col(1).cwiseAbs().maxCoeff() == 0.0);
  }
  // Right edge, just outside a corner node's edge: x = 1 + 5e-13.
  pu.evaluate(Vec2(1.0 + 5e-13, 0.975), Derivatives::values, e);
  CHECK(e.nodes == std::vector<Index>{10 * 11 - 1, 11 * 11 - 1});
  CHECK(e.values[0] == Approx(0.25).margin(1e-12));
  // Outside beyond the tolerance, and far away: a typed error carrying the point.
  for (const Vec2& x :
       {Vec2(0.43, -1e-9), Vec2(1.5, 0.5), Vec2(-3.0, -3.0), Vec2(0.5, 1.0 + 1e-6)}) {
    try {
      pu.evaluate(x, Derivatives::gradients, e);
      FAIL("no PartitionOfUnityError outside the hull at " << x.transpose());
    } catch (const PartitionOfUnityError& error) {
      CHECK(error.point == x);
      CHECK(std::string(error.what()).find("outside the convex hull") != std::string::npos);
    }
  }
  CHECK_THROWS_AS(pu.evaluate(Vec2(std::nan(""), 0.5), Derivatives::values, e),
                  PartitionOfUnityError);
}

TEST_CASE("natural neighbours: accuracy close to the hull", "[pu][natural_neighbour]") {
  // At distance δ from a hull edge the cell of x reaches ~h²/δ away; the values stay accurate,
  // the gradients are differences of terms ~1/δ and lose digits ∝ 1/δ (measured
  // nullity ≈ 3e-17/δ, Σx⊗∇φ − I ≈ 3e-16/δ for h = 0.1). This asserts that error model.
  const auto kind = GENERATE(NaturalNeighbourKind::sibson, NaturalNeighbourKind::laplace);
  const NaturalNeighbour pu(perturbed_grid(unit_box, 11, 11, 0.4, 5), kind);
  PuEvaluation e;
  for (const double delta : {1e-3, 1e-5, 1e-7, 1e-9, 1e-11, 2e-12}) {
    INFO("delta " << delta);
    Residuals worst;
    for (int k = 0; k < 50; ++k) {
      const double s = 0.013 + 0.0197 * k;
      for (const Vec2& x :
           {Vec2(s, delta), Vec2(delta, s), Vec2(s, 1 - delta), Vec2(1 - delta, s)}) {
        pu.evaluate(x, Derivatives::gradients, e);
        const Residuals r = residuals(pu, x, e);
        worst.unity = std::max(worst.unity, r.unity);
        worst.linear = std::max(worst.linear, r.linear);
        worst.nullity = std::max(worst.nullity, r.nullity / e.gradients.cwiseAbs().maxCoeff());
        worst.gradient_linear = std::max(worst.gradient_linear, r.gradient_linear);
        worst.min_value = std::min(worst.min_value, r.min_value);
      }
    }
    CHECK(worst.unity < 1e-13);
    CHECK(worst.linear < 1e-13);
    CHECK(worst.min_value >= 0.0);
    CHECK(worst.nullity < std::max(1e-13, 1e-15 / delta));
    CHECK(worst.gradient_linear < std::max(1e-12, 1e-14 / delta));
  }
}

TEST_CASE("natural neighbours: invariant under scaling the nodes by 1e-6 and 1e6",
          "[pu][natural_neighbour]") {
  const auto kind = GENERATE(NaturalNeighbourKind::sibson, NaturalNeighbourKind::laplace);
  const double scale = GENERATE(1e-6, 1e6);
  const NodeCloud base = halton_points(unit_box, 60, 5);
  NodeCloud scaled = base;
  for (Vec2& p : scaled.points) p *= scale;
  const NaturalNeighbour a(base, kind), b(scaled, kind);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PuEvaluation ea, eb;
  for (int n = 0; n < 100; ++n) {
    const Vec2 x(u(rng), u(rng));
    a.evaluate(x, Derivatives::gradients, ea);
    b.evaluate(scale * x, Derivatives::gradients, eb);
    REQUIRE(ea.nodes == eb.nodes);
    CHECK((ea.values - eb.values).cwiseAbs().maxCoeff() < 1e-13);
    CHECK((ea.gradients - scale * eb.gradients).cwiseAbs().maxCoeff() <
          1e-12 * ea.gradients.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("natural neighbours: support boxes", "[pu][natural_neighbour]") {
  const auto kind = GENERATE(NaturalNeighbourKind::sibson, NaturalNeighbourKind::laplace);
  // Interior node of the regular grid: the union of the four cell circles (centres at ±h/2,
  // radius h/√2) has the box node ± (h/2 + h/√2).
  const NaturalNeighbour grid(regular_grid(unit_box, 11, 11), kind);
  const Box b = grid.support_box(5 * 11 + 5);
  CHECK(b.width() == Approx(0.1 + 0.1 * std::sqrt(2.0)).epsilon(1e-12));
  CHECK(b.height() == Approx(0.1 + 0.1 * std::sqrt(2.0)).epsilon(1e-12));
  CHECK(grid.support_box(0).lo == Vec2(0.0, 0.0));  // clipped to the hull's box
  // Every node with a non-zero value at x has x in its support box.
  const NaturalNeighbour pu(perturbed_grid(unit_box, 15, 15, 0.4, 9), kind);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PuEvaluation e;
  for (int n = 0; n < 1000; ++n) {
    const Vec2 x(u(rng), u(rng));
    pu.evaluate(x, Derivatives::values, e);
    for (Index k = 0; k < e.size(); ++k)
      if (e.values[k] > 0.0) REQUIRE(pu.support_box(e.nodes[static_cast<size_t>(k)]).contains(x));
  }
}

TEST_CASE("natural neighbours: concurrent evaluation equals serial", "[pu][natural_neighbour]") {
  const auto kind = GENERATE(NaturalNeighbourKind::sibson, NaturalNeighbourKind::laplace);
  const NaturalNeighbour pu(perturbed_grid(unit_box, 31, 31, 0.4, 2), kind);
  std::vector<Vec2> points;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 4000; ++n) points.emplace_back(u(rng), u(rng));
  std::vector<PuEvaluation> serial(points.size()), parallel(points.size());
  for (size_t n = 0; n < points.size(); ++n)
    pu.evaluate(points[n], Derivatives::gradients, serial[n]);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (size_t n = t; n < points.size(); n += 4)
        pu.evaluate(points[n], Derivatives::gradients, parallel[n]);
    });
  for (auto& t : threads) t.join();
  for (size_t n = 0; n < points.size(); ++n) {
    REQUIRE(serial[n].nodes == parallel[n].nodes);
    REQUIRE(serial[n].values == parallel[n].values);
    REQUIRE(serial[n].gradients == parallel[n].gradients);
  }
}

TEST_CASE("natural neighbours: contract and input errors", "[pu][natural_neighbour]") {
  const NaturalNeighbour pu(regular_grid(unit_box, 5, 5), NaturalNeighbourKind::laplace);
  CHECK(pu.is_interpolating());
  CHECK(pu.consistency_order() == 1);
  CHECK(pu.smoothness() == Derivatives::gradients);
  CHECK(pu.node_count() == 25);
  CHECK(pu.name() == "natural_neighbour(kind=laplace)");
  PuEvaluation e;
  CHECK_THROWS_AS(pu.evaluate(Vec2(0.3, 0.3), Derivatives::hessians, e), InputError);
  pu.evaluate(Vec2(0.3, 0.3), Derivatives::values, e);
  CHECK(e.gradients.rows() == 0);
  CHECK(e.hessians.rows() == 0);

  CHECK_THROWS_AS(
      NaturalNeighbour(NodeCloud{{Vec2(0, 0), Vec2(1, 0)}}, NaturalNeighbourKind::sibson),
      InputError);
  CHECK_THROWS_AS(NaturalNeighbour(NodeCloud{{Vec2(0, 0), Vec2(1, 1), Vec2(2, 2), Vec2(3, 3)}},
                                   NaturalNeighbourKind::sibson),
                  InputError);  // collinear
  try {
    NaturalNeighbour(NodeCloud{{Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(1, 0)}},
                     NaturalNeighbourKind::sibson);
    FAIL("duplicate nodes accepted");
  } catch (const InputError& error) {
    CHECK(error.path() == "nodes");
    CHECK(std::string(error.what()).find("nodes 1 and 3 coincide at (1, 0)") != std::string::npos);
  }
  CHECK_THROWS_AS(NaturalNeighbour(NodeCloud{{Vec2(0, 0), Vec2(1, 0), Vec2(0, std::nan(""))}},
                                   NaturalNeighbourKind::sibson),
                  InputError);
}

TEST_CASE("natural neighbours: accuracy close to a node", "[pu][natural_neighbour]") {
  // Like the hull: values accurate, gradient residuals ∝ 1/r (measured nullity ≈ 2e-17/r,
  // Σx⊗∇φ − I ≈ 2e-16/r for h = 0.1); within hull_tolerance() of a node its result is returned.
  const auto kind = GENERATE(NaturalNeighbourKind::sibson, NaturalNeighbourKind::laplace);
  const NaturalNeighbour pu(perturbed_grid(unit_box, 11, 11, 0.4, 5), kind);
  PuEvaluation e;
  for (const double r : {1e-4, 1e-7, 1e-10, 1e-13, 1e-15}) {
    INFO("r " << r);
    Residuals worst;
    for (const Index i : {12, 24, 36, 48, 60, 72, 84, 96, 16, 50}) {  // interior nodes
      for (const Vec2& dir : {Vec2(0.6, 0.8), Vec2(-1, 0), Vec2(0.3, -0.7)}) {
        const Vec2 x = pu.node(i) + r * dir;
        pu.evaluate(x, Derivatives::gradients, e);
        REQUIRE(e.gradients.allFinite());
        const Residuals q = residuals(pu, x, e);
        worst.unity = std::max(worst.unity, q.unity);
        worst.linear = std::max(worst.linear, q.linear);
        worst.nullity = std::max(worst.nullity, q.nullity / e.gradients.cwiseAbs().maxCoeff());
        worst.gradient_linear = std::max(worst.gradient_linear, q.gradient_linear);
      }
    }
    CHECK(worst.unity < 1e-13);
    CHECK(worst.linear < 1e-13 + (r <= pu.hull_tolerance() ? r : 0.0));  // r: the snap to the node
    CHECK(worst.nullity < std::max(1e-13, 1e-15 / r));
    CHECK(worst.gradient_linear < std::max(1e-12, 1e-14 / r));
  }
  // A node at the origin: offsets far below the rounding of its coordinates would make the
  // cotangents overflow; the node result is returned instead.
  const NaturalNeighbour centred(regular_grid(Box{Vec2(-1, -1), Vec2(1, 1)}, 5, 5), kind);
  for (const Vec2& x : {Vec2(1e-300, 0.0), Vec2(1e-200, -1e-200), Vec2(0.0, 1e-13)}) {
    centred.evaluate(x, Derivatives::gradients, e);
    REQUIRE(e.gradients.allFinite());
    CHECK(value_of(e, 12) == 1.0);
    CHECK(residuals(centred, x, e).gradient_linear < 1e-14);
  }
}
