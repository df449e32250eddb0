// Unstructured triangle meshes: validation, CGAL's Delaunay mesher on polygons with holes (area,
// angle and size bounds, local refinement, determinism) and the Gmsh 4.1 ASCII reader.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <numbers>

#include "geometry/gmsh_reader.hpp"
#include "geometry/mesh_generation.hpp"
#include "geometry/polygon.hpp"
#include "geometry/triangle_mesh.hpp"

using namespace pum;

namespace {

Domain l_shape() {
  return Domain::polygon({{-1, -1}, {0, -1}, {0, 0}, {1, 0}, {1, 1}, {-1, 1}});
}

// The unit square with a square hole and a triangular hole (one given clockwise).
Domain holed_square() {
  return Domain::polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}},
                         {{{0.2, 0.2}, {0.45, 0.2}, {0.45, 0.45}, {0.2, 0.45}}, {{0.6, 0.6}, {0.8, 0.9}, {0.85, 0.6}}});
}

double min_angle(const TriangleMesh& m) {
  double a = 180.0;
  for (Index e = 0; e < m.triangle_count(); ++e) a = std::min(a, m.min_angle_degrees(e));
  return a;
}

double max_edge(const TriangleMesh& m) {
  double h = 0.0;
  for (Index e = 0; e < m.triangle_count(); ++e) h = std::max(h, m.longest_edge(e));
  return h;
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/pum_test_" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("TriangleMesh: validation names the element", "[geometry][mesh]") {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const TriangleMesh ok(square, {{0, 1, 2}, {0, 2, 3}});
  CHECK(ok.total_area() == Approx(1.0).epsilon(1e-15));
  CHECK(ok.boundary_edges() == std::vector<std::array<Index, 2>>{{0, 1}, {1, 2}, {2, 3}, {3, 0}});
  CHECK(ok.node_triangles(0).size() == 2);
  CHECK(ok.node_triangles(1).size() == 1);
  const auto fails = [&](std::vector<Vec2> nodes, std::vector<std::array<Index, 3>> t, Index element,
                         const std::string& text) {
    try {
      TriangleMesh(std::move(nodes), std::move(t), "test");
      FAIL("no MeshError");
    } catch (const MeshError& e) {
      INFO(e.what());
      CHECK(e.element == element);
      CHECK(std::string(e.what()).find(text) != std::string::npos);
      CHECK(e.path() == "test");
    }
  };
  fails(square, {{0, 1, 2}, {0, 3, 2}}, 1, "inverted");
  fails({{0, 0}, {1, 0}, {2, 0}, {0, 1}}, {{0, 1, 3}, {0, 1, 2}}, 1, "degenerate");
  fails(square, {{0, 1, 2}, {0, 2, 4}}, 1, "out of range");
  fails(square, {{0, 1, 2}, {0, 2, 2}}, 1, "repeats");
  fails(square, {{0, 1, 2}}, -1, "node 3 belongs to no triangle");
  fails({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.2}}, {{0, 1, 2}, {0, 2, 3}, {0, 1, 4}}, 2, "overlapping");
}

TEST_CASE("generate_mesh: areas, angle and size bounds on an L-shape and a holed square", "[geometry][mesh]") {
  const double angle = GENERATE(20.0, 25.0, 33.8);
  for (const Domain& domain : {l_shape(), holed_square()}) {
    MeshGenerationOptions o;
    o.size = 0.1;
    o.min_angle_degrees = angle;
    const TriangleMesh m = generate_mesh(domain, o);
    INFO("angle " << angle << ", " << m.node_count() << " nodes, " << m.triangle_count() << " triangles");
    CHECK(std::abs(m.total_area() - domain.area()) <= 1e-12 * domain.area());
    CHECK(min_angle(m) >= angle - 1e-9);
    CHECK(max_edge(m) <= o.size * (1 + 1e-12));
    // Every node is in the closed domain, every centroid strictly inside (no triangle in a hole).
    for (const Vec2& x : m.nodes()) CHECK(domain.contains(x));
    for (Index e = 0; e < m.triangle_count(); ++e) {
      const auto v = m.vertices(e);
      REQUIRE(domain.contains((v[0] + v[1] + v[2]) / 3.0));
    }
    // Boundary edges lie on ∂Ω: their total length is the perimeter.
    double length = 0.0;
    for (const auto& b : m.boundary_edges()) length += (m.node(b[1]) - m.node(b[0])).norm();
    CHECK(length == Approx(domain.perimeter()).epsilon(1e-12));
  }
}

TEST_CASE("generate_mesh: graded towards a point, deterministic", "[geometry][mesh]") {
  const Domain domain = l_shape();
  MeshGenerationOptions o;
  o.size = 0.2;
  o.refine_near = {{Vec2(0.0, 0.0), 0.01, 0.3}, {Vec2(-0.5, 0.5), 0.05, 0.2}};
  const TriangleMesh m = generate_mesh(domain, o);
  CHECK(std::abs(m.total_area() - domain.area()) <= 1e-12 * domain.area());
  bool is_node = false;
  for (const Vec2& x : m.nodes()) is_node = is_node || x == Vec2(-0.5, 0.5);
  CHECK(is_node);  // refinement points are inserted as vertices
  // Each triangle's longest edge is within the size field at its nearest point to each centre:
  // at the centres themselves, ≤ the near size.
  for (Index e = 0; e < m.triangle_count(); ++e) {
    const auto v = m.vertices(e);
    for (const auto& r : o.refine_near) {
      const double d = std::min({(v[0] - r.point).norm(), (v[1] - r.point).norm(), (v[2] - r.point).norm()});
      if (d == 0.0) CHECK(m.longest_edge(e) <= r.size * (1 + 1e-12));
    }
    CHECK(m.longest_edge(e) <= local_mesh_size(o, (v[0] + v[1] + v[2]) / 3.0) + o.size);  // never coarser than S
  }
  // Within 0.02 of the corner every triangle is smaller than 0.01 + 0.19·(0.02/0.3) ≈ 0.023.
  Index near = 0;
  for (Index e = 0; e < m.triangle_count(); ++e) {
    const auto v = m.vertices(e);
    if (((v[0] + v[1] + v[2]) / 3.0).norm() < 0.02) {
      ++near;
      CHECK(m.longest_edge(e) <= 0.0227 * (1 + 1e-9));
    }
  }
  CHECK(near >= 6);
  CHECK(min_angle(m) >= o.min_angle_degrees - 1e-9);
  // The estimate bounds the count it guards, within a factor of a few.
  const double estimate = estimated_triangle_count(o, domain);
  INFO(m.triangle_count() << " triangles, estimated " << estimate);
  CHECK(double(m.triangle_count()) < 1.5 * estimate);
  CHECK(double(m.triangle_count()) > 0.5 * estimate);
  const TriangleMesh again = generate_mesh(domain, o);
  CHECK(again.nodes() == m.nodes());
  CHECK(again.triangles() == m.triangles());
}

TEST_CASE("generate_mesh: graded towards a polyline, the size bound along the whole band", "[geometry][mesh]") {
  const Domain domain = l_shape();
  MeshGenerationOptions o;
  o.size = 0.2;
  LocalRefinement band;
  band.polyline = {Vec2(-0.8, 0.5), Vec2(-0.1, 0.2), Vec2(0.6, 0.5)};
  band.size = 0.01;
  band.radius = 0.4;
  o.refine_near = {band};
  CHECK(refinement_distance(band, Vec2(-0.1, 0.3)) == Approx(0.1 * 0.7 / std::hypot(0.7, 0.3)));
  CHECK(refinement_distance(band, Vec2(0.25, 0.35)) == Approx(0.0).margin(1e-15));  // on the second segment
  const TriangleMesh m = generate_mesh(domain, o);
  CHECK(std::abs(m.total_area() - domain.area()) <= 1e-12 * domain.area());
  // Each triangle's longest edge is within the size at its nearest point to the band, and that
  // is at most the size at any of its vertices; triangles the band crosses are ≤ 0.01.
  Index crossed = 0;
  for (Index e = 0; e < m.triangle_count(); ++e) {
    const auto v = m.vertices(e);
    const double at_vertex = std::min({local_mesh_size(o, v[0]), local_mesh_size(o, v[1]), local_mesh_size(o, v[2])});
    CHECK(m.longest_edge(e) <= at_vertex * (1 + 1e-12));
    if (refinement_distance(band, (v[0] + v[1] + v[2]) / 3.0) < 0.002) {
      ++crossed;
      CHECK(m.longest_edge(e) <= 0.01 + 0.19 * (0.002 + 0.01) / 0.4 + 1e-12);
    }
  }
  CHECK(crossed >= 100);  // the band is 1.5 long, ~0.01 per element
  CHECK(min_angle(m) >= o.min_angle_degrees - 1e-9);
  const double estimate = estimated_triangle_count(o, domain);
  INFO(m.triangle_count() << " triangles, estimated " << estimate);
  CHECK(double(m.triangle_count()) < 1.5 * estimate);  // 4966 against 4660 (0.18 h² is an average)
  CHECK(double(m.triangle_count()) > 0.5 * estimate);
}

TEST_CASE("estimated_triangle_count: overlapping refinements count once", "[geometry][mesh]") {
  const Domain domain = l_shape();
  MeshGenerationOptions one;
  one.size = 0.1;
  const double base = estimated_triangle_count(one, domain);
  CHECK(base == Approx(3.0 / (0.18 * 0.01)));
  // 201 points 0.005 apart along y = 0.5 (size 1e-3, radius 1), and the band along the segment.
  MeshGenerationOptions points = one, band = one;
  for (int k = 0; k <= 200; ++k) points.refine_near.push_back({Vec2(-0.5 + 0.005 * k, 0.5), 1e-3, 1.0});
  band.refine_near.push_back({Vec2(0, 0), 1e-3, 1.0, 0.0, {Vec2(-0.5, 0.5), Vec2(0.5, 0.5)}});
  one.refine_near = {points.refine_near[100]};
  const double disc = estimated_triangle_count(one, domain) - base;
  // One disc: 2π/c²·(ln(1 + cR/s) + s/(s + cR) − 1)/0.18, c = 0.099, R = 1, s = 1e-3 (clipped
  // by the domain, rasterised: above the closed form by less than the cells' bound 1.65).
  const double c = 0.099, closed = 2 * std::numbers::pi / (c * c) * (std::log1p(c / 1e-3) + 1e-3 / (1e-3 + c) - 1) / 0.18;
  CHECK(disc > 0.8 * closed);
  CHECK(disc < 1.65 * closed);
  // The band: 2/(0.18·c·s) per unit length (both sides), 1.12e5, plus the two half-discs at
  // its ends, 1.25e4; the points between them are coarser (1.25e-3 midway), so fewer.
  const double along = estimated_triangle_count(band, domain) - base, dense = estimated_triangle_count(points, domain) - base;
  INFO("disc " << disc << ", band " << along << ", points " << dense);
  CHECK(along > 1.2e5);
  CHECK(along < 1.65 * (1.12e5 + 1.25e4));
  CHECK(dense < along);
  CHECK(dense > 0.5 * along);
  // Summing the discs (the estimate before 2026-12-22) gave 201 · 1.3e4 = 2.6e6 and refused.
  CHECK(201 * disc > 2.0 * max_mesh_triangles);
  CHECK_NOTHROW(validate_mesh_options(points, domain));
}

TEST_CASE("generate_mesh: a uniform fine disc (inner_radius), graded outside it", "[geometry][mesh]") {
  const Domain domain = l_shape();
  MeshGenerationOptions o;
  o.size = 0.2;
  LocalRefinement r{Vec2(-0.5, 0.5), 0.025, 0.45, 0.2};  // size 0.025 for d ≤ 0.2, 0.2 at d = 0.45
  o.refine_near = {r};
  CHECK(refinement_size(r, o.size, 0.0) == 0.025);
  CHECK(refinement_size(r, o.size, 0.2) == 0.025);
  CHECK(refinement_size(r, o.size, 0.325) == Approx(0.1125).epsilon(1e-14));  // half way: (0.025 + 0.2)/2
  CHECK(local_mesh_size(o, Vec2(-0.5, 0.5) + Vec2(0.45, 0.0)) == Approx(0.2).epsilon(1e-14));
  r.inner_radius = 0.0;  // the plain linear grading of before
  CHECK(refinement_size(r, o.size, 0.225) == Approx(0.025 + 0.175 * 0.5).epsilon(1e-14));
  const TriangleMesh m = generate_mesh(domain, o);
  // Every triangle with a vertex in the disc d < 0.2 − 0.025 lies in it: longest edge ≤ 0.025.
  Index inside = 0;
  for (Index e = 0; e < m.triangle_count(); ++e) {
    const auto v = m.vertices(e);
    const double d = std::min({(v[0] - r.point).norm(), (v[1] - r.point).norm(), (v[2] - r.point).norm()});
    if (d < 0.175) {
      ++inside;
      CHECK(m.longest_edge(e) <= 0.025 * (1 + 1e-12));
    }
  }
  // π·0.175²/(0.18·0.025²) ≈ 850 triangles in that disc by the estimate's density.
  CHECK(inside > 500);
  CHECK(min_angle(m) >= o.min_angle_degrees - 1e-9);
  const double estimate = estimated_triangle_count(o, domain);
  INFO(m.triangle_count() << " triangles, estimated " << estimate);
  CHECK(double(m.triangle_count()) < 1.5 * estimate);
  CHECK(double(m.triangle_count()) > 0.5 * estimate);
  // Without the plateau the disc of 0.025 is only the centre: far fewer triangles.
  o.refine_near[0].inner_radius = 0.0;
  CHECK(double(generate_mesh(domain, o).triangle_count()) < 0.5 * double(m.triangle_count()));
}

TEST_CASE("generate_mesh: option errors name the key", "[geometry][mesh]") {
  const Domain domain = l_shape();
  const auto path_of = [&](MeshGenerationOptions o) {
    try {
      validate_mesh_options(o, domain);
    } catch (const InputError& e) {
      return e.path();
    }
    return std::string("none");
  };
  MeshGenerationOptions o;
  CHECK(path_of(o) == "none");
  o.size = 0.0;
  CHECK(path_of(o) == "size");
  o.size = 1e-4;  // 3 / (0.433e-8): 7e8 triangles
  CHECK(path_of(o) == "size");
  o.size = 0.1;
  o.min_angle_degrees = 34.0;
  CHECK(path_of(o) == "min_angle");
  o.min_angle_degrees = 0.0;
  CHECK(path_of(o) == "min_angle");
  o.min_angle_degrees = 20.0;
  o.refine_near = {{Vec2(0.5, -0.5), 0.01, 0.1}};  // in the cut-out quadrant
  CHECK(path_of(o) == "refine_near.0.point");
  o.refine_near = {{Vec2(0.0, 0.0), 0.2, 0.1}};
  CHECK(path_of(o) == "refine_near.0.size");
  o.refine_near = {{Vec2(0.0, 0.0), 0.01, 0.0}};
  CHECK(path_of(o) == "refine_near.0.radius");
  o.refine_near = {{Vec2(0.0, 0.0), 0.01, 0.1, 0.0, {Vec2(-0.5, 0.5)}}};
  CHECK(path_of(o) == "refine_near.0.polyline");
  o.refine_near = {{Vec2(0.5, -0.5), 0.01, 0.1, 0.0, {Vec2(-0.5, 0.5), Vec2(0.5, 0.5)}}};  // point unused
  CHECK(path_of(o) == "none");
  o.refine_near = {{Vec2(0.0, 0.0), 0.01, 0.1, 0.0, {Vec2(-0.5, 0.5), Vec2(0.5, -0.5)}}};
  CHECK(path_of(o) == "refine_near.0.polyline.1");
  o.refine_near = {{Vec2(0.0, 0.0), 0.01, 0.1, 0.0, {Vec2(-0.5, 0.5), Vec2(0.5, 0.5), Vec2(0.5, 0.5)}}};
  CHECK(path_of(o) == "refine_near.0.polyline.2");
  o.refine_near = {{Vec2(0.0, 0.0), 0.01, 0.1, 0.1}};  // the uniform disc must end before the radius
  CHECK(path_of(o) == "refine_near.0.inner_radius");
  o.refine_near = {{Vec2(0.0, 0.0), 0.01, 0.1, -0.01}};
  CHECK(path_of(o) == "refine_near.0.inner_radius");
  o.size = 0.01;  // 1.7e5 triangles, and 1e-4 within a radius 2 adds 4.8e6
  o.refine_near = {{Vec2(0.0, 0.0), 1e-4, 2.0}};
  CHECK(path_of(o) == "size");
  o.refine_near = {{Vec2(0.0, 0.0), 1e-4, 0.1}};  // + 7e3
  CHECK(path_of(o) == "none");
}

TEST_CASE("read_gmsh_mesh: the committed L-shape (format 4.1 ASCII)", "[geometry][mesh][gmsh]") {
  const TriangleMesh m = read_gmsh_mesh(std::string(PUM_SOURCE_DIR) + "/tests/data/l_shape.msh");
  CHECK(m.node_count() == 21);
  CHECK(m.triangle_count() == 24);
  CHECK(std::abs(m.total_area() - 3.0) <= 1e-15);  // half of its triangles were clockwise
  CHECK(m.boundary_edges().size() == 16);
  CHECK(m.node(0) == Vec2(-1.0, -1.0));
  CHECK(m.node(20) == Vec2(1.0, 1.0));
}

TEST_CASE("read_gmsh_mesh: errors", "[geometry][mesh][gmsh]") {
  const auto message = [](const std::string& file) {
    try {
      read_gmsh_mesh(file, "pu.mesh.file");
    } catch (const InputError& e) {
      CHECK(e.path() == "pu.mesh.file");
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const auto has = [](const std::string& text, const std::string& part) {
    INFO(text);
    CHECK(text.find(part) != std::string::npos);
  };
  has(message("/nonexistent/part.msh"), "cannot open");
  has(message(write_file("v2.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n")), "expected Gmsh format 4 ASCII");
  has(message(write_file("binary.msh", "$MeshFormat\n4.1 1 8\n")), "expected Gmsh format 4 ASCII");
  has(message(write_file("noformat.msh", "$Nodes\n$EndNodes\n")), "expected Gmsh format 4 ASCII");
  const std::string nodes = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n"
                            "0 0 0\n1 0 0\n1 1 0\n0 1 0\n$EndNodes\n";
  has(message(write_file("quad.msh", nodes + "$Elements\n1 1 1 1\n2 1 3 1\n1 1 2 3 4\n$EndElements\n")),
      "element type 3 is not supported");
  has(message(write_file("tag.msh", nodes + "$Elements\n1 1 1 1\n2 1 2 1\n1 1 2 9\n$EndElements\n")),
      "node tag 9 is not in $Nodes");
  has(message(write_file("short.msh", nodes + "$Elements\n1 2 1 2\n2 1 2 2\n1 1 2 3\n")), "expected an element tag");
  has(message(write_file("lines.msh", nodes + "$Elements\n1 1 1 1\n1 1 1 1\n1 1 2\n$EndElements\n")),
      "no 3-node triangle");
  // A degenerate triangle is the mesh's error, with its index.
  try {
    read_gmsh_mesh(write_file("flat.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3 1 3\n2 1 0 3\n1\n2\n3\n"
                                          "0 0 0\n1 0 0\n2 0 0\n$EndNodes\n$Elements\n1 1 1 1\n2 1 2 1\n7 1 2 3\n"
                                          "$EndElements\n"));
    FAIL("no MeshError");
  } catch (const MeshError& e) {
    CHECK(e.element == 0);
    has(e.what(), "degenerate");
  }
}
