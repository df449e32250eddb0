// P1 hats on unstructured triangle meshes (Fries & Matthies 2004, §4.1) of an L-shape and a
// holed square: partition of unity, linear reproduction, Kronecker delta, the element search,
// the support polygons and the element quadrature.
#include <catch2/catch.hpp>
#include <random>

#include "core/errors.hpp"
#include "geometry/gmsh_reader.hpp"
#include "geometry/mesh_generation.hpp"
#include "geometry/polygon.hpp"
#include "pu/triangle_mesh_hats.hpp"
#include "quadrature/cell_quadrature.hpp"

using namespace pum;

namespace {

Domain l_shape() { return Domain::polygon({{-1, -1}, {0, -1}, {0, 0}, {1, 0}, {1, 1}, {-1, 1}}); }

Domain holed_square() {
  return Domain::polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}},
                         {{{0.2, 0.2}, {0.45, 0.2}, {0.45, 0.45}, {0.2, 0.45}}, {{0.6, 0.6}, {0.8, 0.9}, {0.85, 0.6}}});
}

TriangleMeshHats hats(const Domain& d, double size) {
  MeshGenerationOptions o;
  o.size = size;
  o.refine_near = {{d.outer()[2], size / 8, 0.3}};
  return TriangleMeshHats(generate_mesh(d, o), "test");
}

std::vector<Vec2> random_points_in(const Domain& d, int count, unsigned seed) {
  std::mt19937 rng(seed);
  const Box b = d.bounding_box();
  std::uniform_real_distribution<double> ux(b.lo.x(), b.hi.x()), uy(b.lo.y(), b.hi.y());
  std::vector<Vec2> x;
  while (static_cast<int>(x.size()) < count)
    if (const Vec2 p(ux(rng), uy(rng)); d.contains(p)) x.push_back(p);
  return x;
}

// Winding-number test for a point strictly inside a simple counter-clockwise ring.
bool inside(const std::vector<Vec2>& ring, const Vec2& x) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 &a = ring[i], &b = ring[j];
    if ((a.y() > x.y()) != (b.y() > x.y()) && x.x() < (b.x() - a.x()) * (x.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

}  // namespace

TEST_CASE("mesh hats: partition of unity, linear reproduction, gradients", "[pu][fe][mesh]") {
  for (const Domain& d : {l_shape(), holed_square()}) {
    const TriangleMeshHats pu = hats(d, 0.1);
    CHECK(pu.is_interpolating());
    CHECK(pu.consistency_order() == 1);
    CHECK(pu.smoothness() == Derivatives::gradients);
    PuEvaluation ev;
    for (const Vec2& x : random_points_in(d, 2000, 7)) {
      pu.evaluate(x, Derivatives::hessians, ev);
      REQUIRE(ev.size() == 3);
      double sum = 0.0;
      Vec2 linear = Vec2::Zero(), grad_sum = Vec2::Zero();
      Eigen::Matrix2d grad_x = Eigen::Matrix2d::Zero();  // Σ ∇φ_i x_iᵀ = I
      for (Index a = 0; a < 3; ++a) {
        const Vec2& xi = pu.node(ev.nodes[static_cast<std::size_t>(a)]);
        sum += ev.values(a);
        linear += ev.values(a) * xi;
        grad_sum += ev.gradients.row(a).transpose();
        grad_x += xi * ev.gradients.row(a);
        CHECK(ev.values(a) >= -1e-14);
      }
      CHECK(std::abs(sum - 1.0) <= 1e-12);
      CHECK((linear - x).norm() <= 1e-12);
      CHECK(grad_sum.norm() <= 1e-12 * ev.gradients.norm());
      CHECK((grad_x - Eigen::Matrix2d::Identity()).norm() <= 1e-12);
      CHECK(ev.hessians.isZero(0.0));
    }
  }
}

TEST_CASE("mesh hats: Kronecker delta and the support polygons", "[pu][fe][mesh]") {
  const Domain d = holed_square();
  const TriangleMeshHats pu = hats(d, 0.15);
  const TriangleMesh& m = pu.mesh();
  PuEvaluation ev;
  for (Index j = 0; j < pu.node_count(); ++j) {
    pu.evaluate(pu.node(j), Derivatives::values, ev);
    for (Index a = 0; a < ev.size(); ++a)
      CHECK(std::abs(ev.values(a) - (ev.nodes[static_cast<std::size_t>(a)] == j ? 1.0 : 0.0)) <= 1e-14);
    // The support polygon is the union of the node's triangles: same area, counter-clockwise,
    // inside its box; the box is the triangles' box.
    const SupportGeometry g = pu.support_geometry(j);
    REQUIRE(g.shape == SupportGeometry::Shape::polygon);
    double star = 0.0;
    for (Index e : m.node_triangles(j)) star += m.area(e);
    CHECK(signed_area(g.polygon) == Approx(star).epsilon(1e-12));
    for (const Vec2& v : g.polygon) CHECK(g.box.contains(v));
    const Box b = pu.support_box(j);
    CHECK(b.lo == g.box.lo);
    CHECK(b.hi == g.box.hi);
  }
  // Where φ_i > 0, x is inside support i's polygon.
  for (const Vec2& x : random_points_in(d, 500, 3)) {
    pu.evaluate(x, Derivatives::values, ev);
    for (Index a = 0; a < 3; ++a)
      if (ev.values(a) > 1e-9) CHECK(inside(pu.support_geometry(ev.nodes[static_cast<std::size_t>(a)]).polygon, x));
  }
}

TEST_CASE("mesh hats: element search on shared edges and outside", "[pu][fe][mesh]") {
  const TriangleMeshHats pu = hats(l_shape(), 0.2);
  const TriangleMesh& m = pu.mesh();
  // Midpoints of interior edges belong to the lower-indexed of their two triangles.
  Index checked = 0;
  for (Index e = 0; e < m.triangle_count(); ++e)
    for (int k = 0; k < 3; ++k) {
      const auto& t = m.triangle(e);
      const Index a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      for (Index f : m.node_triangles(a)) {
        const auto& s = m.triangle(f);
        if (f <= e || std::find(s.begin(), s.end(), b) == s.end()) continue;
        CHECK(pu.locate(0.5 * (m.node(a) + m.node(b))) == e);
        CHECK(pu.locate(0.3 * m.node(a) + 0.7 * m.node(b)) == e);
        ++checked;
      }
    }
  CHECK(checked > 100);
  PuEvaluation ev;
  CHECK_THROWS_AS(pu.evaluate(Vec2(0.5, -0.5), Derivatives::values, ev), PartitionOfUnityError);
  CHECK_THROWS_AS(pu.evaluate(Vec2(1.0 + 1e-6, 0.5), Derivatives::values, ev), PartitionOfUnityError);
  CHECK(pu.locate(Vec2(1.0 + 1e-13, 0.5)) >= 0);  // within the tolerance of a file's digits
  CHECK(pu.locate(Vec2(-2.0, 0.0)) == -1);
}

TEST_CASE("mesh hats: element quadrature and the Gmsh mesh", "[pu][fe][mesh]") {
  for (const Domain& d : {l_shape(), holed_square()}) {
    const TriangleMeshHats pu = hats(d, 0.1);
    const auto cells = pu.element_quadrature(2);
    CHECK(static_cast<Index>(cells.size()) == pu.mesh().triangle_count());
    CHECK(std::abs(total_weight(cells) - d.area()) <= 1e-12 * d.area());
  }
  const TriangleMeshHats pu(read_gmsh_mesh(std::string(PUM_SOURCE_DIR) + "/tests/data/l_shape.msh"), "l_shape.msh");
  CHECK(pu.node_count() == 21);
  PuEvaluation ev;
  for (const Vec2& x : random_points_in(l_shape(), 200, 11)) {
    pu.evaluate(x, Derivatives::gradients, ev);
    Vec2 linear = Vec2::Zero();
    for (Index a = 0; a < 3; ++a) linear += ev.values(a) * pu.node(ev.nodes[static_cast<std::size_t>(a)]);
    CHECK((linear - x).norm() <= 1e-14);
  }
  // The re-entrant corner (0, 0) is a boundary node: its support closes through it.
  Index corner = -1;
  for (Index i = 0; i < pu.node_count(); ++i)
    if (pu.node(i) == Vec2(0.0, 0.0)) corner = i;
  REQUIRE(corner >= 0);
  const SupportGeometry g = pu.support_geometry(corner);
  REQUIRE(g.shape == SupportGeometry::Shape::polygon);
  CHECK(g.polygon.front() == Vec2(0.0, 0.0));
  CHECK(signed_area(g.polygon) == Approx(0.125 * double(pu.mesh().node_triangles(corner).size())));
  CHECK(pu.name().find("l_shape.msh") != std::string::npos);
}

TEST_CASE("mesh hats: invariant under scaling the domain by 1e-6 and 1e6", "[pu][fe][mesh]") {
  const double scale = GENERATE(1e-6, 1e6);
  const Domain unit_l = l_shape();
  std::vector<Vec2> outer;
  for (const Vec2& v : unit_l.outer()) outer.push_back(scale * v + Vec2(3.0 * scale, -2.0 * scale));
  const Domain d = Domain::polygon(outer);
  MeshGenerationOptions o;
  o.size = 0.1 * scale;
  o.refine_near = {{outer[2], 0.01 * scale, 0.3 * scale}};
  const TriangleMeshHats pu(generate_mesh(d, o));
  // About the same mesh as at scale 1: rounding of the scaled coordinates changes a few of the
  // mesher's insertions (1006 and 1007 nodes against 1002 measured).
  MeshGenerationOptions unit = o;
  unit.size = 0.1;
  unit.refine_near = {{Vec2(3.0, -2.0), 0.01, 0.3}};
  std::vector<Vec2> unit_outer;
  for (const Vec2& v : unit_l.outer()) unit_outer.push_back(v + Vec2(3.0, -2.0));
  const TriangleMesh reference = generate_mesh(Domain::polygon(unit_outer), unit);
  CHECK(std::abs(double(pu.node_count()) / double(reference.node_count()) - 1.0) < 0.02);
  CHECK(std::abs(pu.mesh().total_area() - d.area()) <= 1e-12 * d.area());
  PuEvaluation ev;
  for (const Vec2& x : random_points_in(d, 500, 5)) {
    pu.evaluate(x, Derivatives::gradients, ev);
    Vec2 linear = Vec2::Zero();
    Eigen::Matrix2d grad_x = Eigen::Matrix2d::Zero();
    for (Index a = 0; a < 3; ++a) {
      const Vec2& xi = pu.node(ev.nodes[static_cast<std::size_t>(a)]);
      linear += ev.values(a) * (xi - x);
      grad_x += xi * ev.gradients.row(a);
    }
    CHECK(std::abs(ev.values.sum() - 1.0) <= 1e-12);
    CHECK(linear.norm() <= 1e-12 * scale);
    CHECK((grad_x - Eigen::Matrix2d::Identity()).norm() <= 1e-10);
  }
}
