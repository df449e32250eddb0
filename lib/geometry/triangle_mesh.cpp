#include "geometry/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>

namespace pum {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

TriangleMesh::TriangleMesh(std::vector<Vec2> nodes, std::vector<std::array<Index, 3>> triangles,
                           const std::string& path)
    : nodes_(std::move(nodes)), triangles_(std::move(triangles)) {
  const Index n = node_count();
  if (triangles_.empty()) throw MeshError(path, "the mesh has no triangle", -1);
  for (Index i = 0; i < n; ++i)
    if (!std::isfinite(node(i).x()) || !std::isfinite(node(i).y()))
      throw MeshError(path, "node " + std::to_string(i) + " has a non-finite coordinate", -1, i);
  for (Index e = 0; e < triangle_count(); ++e) {
    const auto& t = triangle(e);
    const std::string which = "triangle " + std::to_string(e);
    for (Index v : t)
      if (v < 0 || v >= n)
        throw MeshError(path, which + ": vertex index " + std::to_string(v) + " is out of range (" +
                                  std::to_string(n) + " nodes)", e);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) throw MeshError(path, which + " repeats a vertex", e);
    const double twice_area = cross(node(t[1]) - node(t[0]), node(t[2]) - node(t[0]));
    const double l = longest_edge(e);
    if (twice_area < 0.0)
      throw MeshError(path, which + " is inverted (clockwise, signed area " + std::to_string(0.5 * twice_area) + ")", e);
    // A sliver this thin has gradients of ~1e12/h: no stiffness matrix survives it.
    if (!(twice_area > 1e-12 * l * l))
      throw MeshError(path, which + " is degenerate (area " + std::to_string(0.5 * twice_area) + ")", e);
  }
  // Node → triangles (CSR, ascending by construction).
  node_triangle_offsets_.assign(static_cast<std::size_t>(n + 1), 0);
  for (const auto& t : triangles_)
    for (Index v : t) ++node_triangle_offsets_[static_cast<std::size_t>(v + 1)];
  for (Index i = 0; i < n; ++i) {
    if (node_triangle_offsets_[static_cast<std::size_t>(i + 1)] == 0)
      throw MeshError(path, "node " + std::to_string(i) + " belongs to no triangle", -1, i);
    node_triangle_offsets_[static_cast<std::size_t>(i + 1)] += node_triangle_offsets_[static_cast<std::size_t>(i)];
  }
  node_triangles_.resize(static_cast<std::size_t>(node_triangle_offsets_.back()));
  std::vector<Index> fill(node_triangle_offsets_.begin(), node_triangle_offsets_.end() - 1);
  for (Index e = 0; e < triangle_count(); ++e)
    for (Index v : triangle(e)) node_triangles_[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] = e;
  // Edges: each undirected edge once or twice, and then in opposite directions.
  struct Edge {
    Index lo, hi, from, to, element;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * triangles_.size());
  for (Index e = 0; e < triangle_count(); ++e)
    for (int k = 0; k < 3; ++k) {
      const Index a = triangle(e)[static_cast<std::size_t>(k)], b = triangle(e)[static_cast<std::size_t>((k + 1) % 3)];
      edges.push_back({std::min(a, b), std::max(a, b), a, b, e});
    }
  std::sort(edges.begin(), edges.end(), [](const Edge& p, const Edge& q) {
    return std::tie(p.lo, p.hi, p.element) < std::tie(q.lo, q.hi, q.element);
  });
  for (std::size_t k = 0; k < edges.size();) {
    std::size_t m = k + 1;
    while (m < edges.size() && edges[m].lo == edges[k].lo && edges[m].hi == edges[k].hi) ++m;
    const std::string edge = "edge " + std::to_string(edges[k].lo) + "-" + std::to_string(edges[k].hi);
    if (m - k > 2)
      throw MeshError(path, edge + " belongs to " + std::to_string(m - k) + " triangles (overlapping elements)",
                      edges[k + 2].element);
    if (m - k == 2 && edges[k].from == edges[k + 1].from)
      throw MeshError(path, edge + " has its two triangles on the same side (overlapping elements)",
                      edges[k + 1].element);
    if (m - k == 1) boundary_edges_.push_back({edges[k].from, edges[k].to});
    k = m;
  }
  std::sort(boundary_edges_.begin(), boundary_edges_.end());
  box_ = Box{node(0), node(0)};
  for (const Vec2& x : nodes_) {
    box_.lo = box_.lo.cwiseMin(x);
    box_.hi = box_.hi.cwiseMax(x);
  }
}

std::array<Vec2, 3> TriangleMesh::vertices(Index e) const {
  const auto& t = triangle(e);
  return {node(t[0]), node(t[1]), node(t[2])};
}

double TriangleMesh::area(Index e) const {
  const auto v = vertices(e);
  return 0.5 * cross(v[1] - v[0], v[2] - v[0]);
}

double TriangleMesh::total_area() const {
  double sum = 0.0, c = 0.0;  // Kahan
  for (Index e = 0; e < triangle_count(); ++e) {
    const double y = area(e) - c, t = sum + y;
    c = (t - sum) - y;
    sum = t;
  }
  return sum;
}

Box TriangleMesh::bounding_box(Index e) const {
  const auto v = vertices(e);
  return Box{v[0].cwiseMin(v[1]).cwiseMin(v[2]), v[0].cwiseMax(v[1]).cwiseMax(v[2])};
}

double TriangleMesh::longest_edge(Index e) const {
  const auto v = vertices(e);
  return std::max({(v[1] - v[0]).norm(), (v[2] - v[1]).norm(), (v[0] - v[2]).norm()});
}

double TriangleMesh::min_angle_degrees(Index e) const {
  const auto v = vertices(e);
  double smallest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const Vec2 a = v[static_cast<std::size_t>((k + 1) % 3)] - v[static_cast<std::size_t>(k)];
    const Vec2 b = v[static_cast<std::size_t>((k + 2) % 3)] - v[static_cast<std::size_t>(k)];
    smallest = std::min(smallest, std::atan2(std::abs(cross(a, b)), a.dot(b)));
  }
  return smallest * 180.0 / std::numbers::pi;
}

std::span<const Index> TriangleMesh::node_triangles(Index i) const {
  const auto a = node_triangle_offsets_[static_cast<std::size_t>(i)], b = node_triangle_offsets_[static_cast<std::size_t>(i + 1)];
  return {node_triangles_.data() + a, static_cast<std::size_t>(b - a)};
}

}  // namespace pum
