#include "pu/triangle_mesh_hats.hpp"

#include <algorithm>
#include <limits>
#include <map>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>
#include <Eigen/LU>

#include "core/errors.hpp"
#include "quadrature/cell_quadrature.hpp"

namespace pum {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

namespace {
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
using Entry = std::pair<BBox, Index>;
/// Barycentric slack of locate(): points this close outside a triangle (boundary quadrature
/// points of a mesh read from a file, whose nodes are on ∂Ω to the file's digits) still belong.
constexpr double outside_tolerance = 1e-10;
/// Barycentric rounding of a point on an edge, in units of (1 + |v0|/h) (the coordinates' ulps
/// over the triangle's size): points this close to a triangle count as on it, so that the
/// triangle of a point on a shared edge does not depend on rounding.
constexpr double edge_tolerance = 1e-14;
}  // namespace

struct TriangleMeshHats::Tree {
  bgi::rtree<Entry, bgi::rstar<16>> rtree;
};

TriangleMeshHats::TriangleMeshHats(TriangleMesh mesh, std::string description)
    : mesh_(std::move(mesh)), description_(std::move(description)) {
  const Index m = mesh_.triangle_count();
  affine_.resize(static_cast<std::size_t>(m));
  std::vector<Entry> entries;
  entries.reserve(static_cast<std::size_t>(m));
  for (Index e = 0; e < m; ++e) {
    const auto v = mesh_.vertices(e);
    Eigen::Matrix2d j;
    j.col(0) = v[1] - v[0];
    j.col(1) = v[2] - v[0];
    const Eigen::Matrix2d inv = j.inverse();  // rows: ∇λ1, ∇λ2 (the mesh rejected degenerate triangles)
    Affine& a = affine_[static_cast<std::size_t>(e)];
    a.origin = v[0];
    a.gradients.row(1) = inv.row(0);
    a.gradients.row(2) = inv.row(1);
    a.gradients.row(0) = -inv.row(0) - inv.row(1);
    a.rounding = edge_tolerance * (1.0 + v[0].lpNorm<Eigen::Infinity>() / mesh_.longest_edge(e));
    const Box b = mesh_.bounding_box(e);
    // Boxes grown by the tolerance of locate(), so that the query finds every triangle it accepts.
    const Vec2 pad = Vec2::Constant(outside_tolerance * mesh_.longest_edge(e));
    entries.emplace_back(BBox(BPoint(b.lo.x() - pad.x(), b.lo.y() - pad.y()), BPoint(b.hi.x() + pad.x(), b.hi.y() + pad.y())), e);
  }
  tree_ = std::make_unique<Tree>(Tree{bgi::rtree<Entry, bgi::rstar<16>>(entries.begin(), entries.end())});
}

TriangleMeshHats::~TriangleMeshHats() = default;
TriangleMeshHats::TriangleMeshHats(TriangleMeshHats&&) noexcept = default;

std::string TriangleMeshHats::name() const {
  return "fe_hats(element=p1_triangle, mesh=" + (description_.empty() ? std::string("unstructured") : description_) +
         ", nodes=" + std::to_string(mesh_.node_count()) + ", triangles=" + std::to_string(mesh_.triangle_count()) + ")";
}

Eigen::Vector3d TriangleMeshHats::barycentric(Index e, const Vec2& x) const {
  const Affine& a = affine_[static_cast<std::size_t>(e)];
  const Vec2 d = x - a.origin;
  const double l1 = a.gradients.row(1).dot(d), l2 = a.gradients.row(2).dot(d);
  return {1.0 - l1 - l2, l1, l2};
}

Index TriangleMeshHats::locate(const Vec2& x) const {
  Index inside = -1, nearest = -1;
  double nearest_min = -outside_tolerance;
  // query() with an output iterator: the type-erased qbegin() iterator made locate() 1.6× slower
  // (bench/triangle_mesh_search.cpp).
  tree_->rtree.query(bgi::intersects(BPoint(x.x(), x.y())), boost::make_function_output_iterator([&](const Entry& entry) {
    const Index e = entry.second;
    const double smallest = barycentric(e, x).minCoeff();
    if (smallest >= -affine_[static_cast<std::size_t>(e)].rounding) {
      if (inside < 0 || e < inside) inside = e;
    } else if (smallest >= nearest_min && (smallest > nearest_min || nearest < 0 || e < nearest)) {
      nearest_min = smallest;
      nearest = e;
    }
  }));
  return inside >= 0 ? inside : nearest;
}

void TriangleMeshHats::evaluate(const Vec2& x, Derivatives what, PuEvaluation& out) const {
  const Index e = locate(x);
  if (e < 0) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    throw PartitionOfUnityError("FE hats: the point lies outside the triangle mesh", x, 0, 1, nan, nan);
  }
  const auto& t = mesh_.triangle(e);
  out.nodes.assign(t.begin(), t.end());
  out.values = barycentric(e, x);
  const bool grad = wants(what, Derivatives::gradients), hess = wants(what, Derivatives::hessians);
  out.gradients.resize(grad ? 3 : 0, 2);
  if (grad) out.gradients = affine_[static_cast<std::size_t>(e)].gradients;
  out.hessians.resize(hess ? 3 : 0, 3);
  if (hess) out.hessians.setZero();
}

Box TriangleMeshHats::support_box(Index i) const {
  Box box{node(i), node(i)};
  for (Index e : mesh_.node_triangles(i)) {
    const Box b = mesh_.bounding_box(e);
    box.lo = box.lo.cwiseMin(b.lo);
    box.hi = box.hi.cwiseMax(b.hi);
  }
  return box;
}

SupportGeometry TriangleMeshHats::support_geometry(Index i) const {
  SupportGeometry g;
  g.box = support_box(i);
  // The star's boundary: each triangle (i, a, b), counter-clockwise, adds the link edge a → b.
  std::map<Index, Index> next;
  std::map<Index, int> incoming;
  for (Index e : mesh_.node_triangles(i)) {
    const auto& t = mesh_.triangle(e);
    const int p = static_cast<int>(std::find(t.begin(), t.end(), i) - t.begin());
    const Index a = t[static_cast<std::size_t>((p + 1) % 3)], b = t[static_cast<std::size_t>((p + 2) % 3)];
    if (!next.emplace(a, b).second) return g;  // two wedges leave a: pinched
    ++incoming[b];
  }
  Index start = next.begin()->first;
  bool boundary = false;
  for (const auto& [a, b] : next)
    if (!incoming.count(a)) {
      if (boundary) return g;  // two chains: pinched
      start = a;
      boundary = true;
    }
  std::vector<Vec2> ring;
  if (boundary) ring.push_back(node(i));
  Index v = start;
  std::size_t walked = 0;
  while (true) {
    ring.push_back(node(v));
    const auto it = next.find(v);
    if (it == next.end()) break;  // end of the chain (boundary node)
    ++walked;
    v = it->second;
    if (v == start) break;  // closed the cycle (interior node)
  }
  if (walked != next.size()) return g;  // more than one component: pinched
  g.shape = SupportGeometry::Shape::polygon;
  g.polygon = std::move(ring);
  return g;
}

std::vector<QuadratureCell> TriangleMeshHats::element_quadrature(int degree) const {
  std::vector<std::array<Vec2, 3>> triangles;
  triangles.reserve(static_cast<std::size_t>(mesh_.triangle_count()));
  for (Index e = 0; e < mesh_.triangle_count(); ++e) triangles.push_back(mesh_.vertices(e));
  return triangle_quadrature(triangles, degree);
}

}  // namespace pum
