// PartitionOfUnity::support_geometry: the exact supports the crack node selection uses. FE P1
// hats: counter-clockwise polygons of the node's triangles (area = their number × hx·hy/2), the hat
// positive exactly inside; Q1 hats: the support box; Shepard/MLS: the circle or square of the node.
#include <catch2/catch.hpp>

#include <random>

#include "geometry/node_cloud.hpp"
#include "geometry/polygon.hpp"
#include "pu/fe_hats.hpp"
#include "pu/shepard.hpp"

using namespace pum;

namespace {

bool inside_polygon(const std::vector<Vec2>& ring, const Vec2& x) {
  bool in = false;
  for (std::size_t e = 0; e < ring.size(); ++e) {
    const Vec2& u = ring[e];
    const Vec2& v = ring[(e + 1) % ring.size()];
    if ((u.y() > x.y()) != (v.y() > x.y()) && x.x() < u.x() + (x.y() - u.y()) * (v.x() - u.x()) / (v.y() - u.y()))
      in = !in;
  }
  return in;
}

}  // namespace

TEST_CASE("support geometry: FE P1 hats are the polygons of their triangles", "[pu][support]") {
  const Box box{{-1.0, 0.0}, {1.0, 0.75}};
  const FiniteElementHats pu(box, 4, 3, FeElement::p1_triangle);
  const double triangle = 0.5 * 0.5 * 0.25;
  std::vector<int> triangles_at(static_cast<std::size_t>(pu.node_count()), 0);
  for (Index e = 0; e < pu.element_count(); ++e)
    for (Index v : pu.element_vertices(e)) ++triangles_at[static_cast<std::size_t>(v)];
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-1.0, 1.0), uy(0.0, 0.75);
  PuEvaluation ev;
  for (Index i = 0; i < pu.node_count(); ++i) {
    const SupportGeometry g = pu.support_geometry(i);
    REQUIRE(g.shape == SupportGeometry::Shape::polygon);
    INFO("node " << i);
    CHECK(signed_area(g.polygon) == Approx(triangles_at[static_cast<std::size_t>(i)] * triangle).epsilon(1e-14));
    for (int k = 0; k < 200; ++k) {
      const Vec2 x(ux(rng), uy(rng));
      pu.evaluate(x, Derivatives::values, ev);
      double value = 0.0;
      for (Index a = 0; a < ev.size(); ++a)
        if (ev.nodes[static_cast<std::size_t>(a)] == i) value = ev.values[a];
      CHECK((value > 1e-12) == inside_polygon(g.polygon, x));
    }
  }
  const FiniteElementHats q1(box, 4, 3, FeElement::q1_quadrilateral);
  CHECK(q1.support_geometry(6).shape == SupportGeometry::Shape::box);
  CHECK(q1.support_geometry(6).box.lo == q1.support_box(6).lo);
}

TEST_CASE("support geometry: Shepard supports are their circles or squares", "[pu][support]") {
  for (SupportShape shape : {SupportShape::circle, SupportShape::rectangle}) {
    NodeCloud nodes = regular_grid(Box{{0, 0}, {1, 1}}, 4, 4);
    const Shepard pu(Supports{nodes, std::vector<double>(16, 0.5), shape}, WeightParams{});
    const SupportGeometry g = pu.support_geometry(5);
    CHECK(g.shape == (shape == SupportShape::circle ? SupportGeometry::Shape::circle : SupportGeometry::Shape::box));
    CHECK(g.box.lo == pu.support_box(5).lo);
    CHECK(g.box.hi == pu.support_box(5).hi);
    if (shape == SupportShape::circle) {
      CHECK(g.centre == pu.node(5));
      CHECK(g.radius == 0.5);
    }
  }
}
