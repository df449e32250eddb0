#pragma once
// Node supports Ω̃_i (Fries & Matthies 2004, §4.5): a centre x_i, a dilatation ρ_i and a shape,
// and the rtree search for all supports that contain a point.
#include <cmath>
#include <memory>
#include <span>
#include <vector>

#include "geometry/node_cloud.hpp"

namespace pum {

/// circle: {x : |x − x_i| < ρ_i}; rectangle: the tensor-product square {x : |x − x_i|_∞ < ρ_i}.
enum class SupportShape { circle, rectangle };

/// ρ_i = factor · h for every node (h: nodal spacing).
std::vector<double> dilatation_from_spacing(const NodeCloud& nodes, double factor, double spacing);

/// ρ_i = factor · (distance from x_i to its m-th nearest neighbour) (Fries & Matthies §4.5, §6.5).
std::vector<double> dilatation_from_neighbour(const NodeCloud& nodes, double factor, Index m);

/// The supports of a node cloud: centres, radii (N values, same length unit as the nodes), shape.
struct Supports {
  NodeCloud nodes;
  std::vector<double> radius;
  SupportShape shape = SupportShape::circle;

  Index size() const { return nodes.size(); }
  /// q = |x − x_i| / ρ_i (circle) or the pair of |Δx|/ρ_i, |Δy|/ρ_i (rectangle) is the pum::pu's
  /// business; this only answers whether x lies strictly inside support i.
  /// Inline: the cell-wise search calls it for every candidate at every integration point.
  bool contains(Index i, const Vec2& x) const {
    const Vec2 d = x - nodes.points[static_cast<std::size_t>(i)];
    const double r = radius[static_cast<std::size_t>(i)];
    if (shape == SupportShape::circle) return d.squaredNorm() < r * r;
    return std::abs(d.x()) < r && std::abs(d.y()) < r;
  }
  Box bounding_box(Index i) const;
};

/// Finds every node whose (variable-size) support contains a point, in O(log N + k) with a
/// Boost.Geometry rtree of the support boxes; never an O(N) scan per point.
class NeighbourSearch {
 public:
  explicit NeighbourSearch(const Supports& supports);
  ~NeighbourSearch();
  NeighbourSearch(NeighbourSearch&&) noexcept;
  NeighbourSearch& operator=(NeighbourSearch&&) noexcept;

  /// Appends to `out` (cleared first) the indices i with x strictly inside support i, ascending.
  void find(const Vec2& x, std::vector<Index>& out) const;
  /// Indices whose support box intersects the closed box (for cell-wise work), ascending: a
  /// superset of the supports that contain any point of the box.
  void find_intersecting(const Box& box, std::vector<Index>& out) const;
  /// find(x, out) restricted to `candidates` (ascending, e.g. find_intersecting of a box that
  /// holds x): the candidates whose support contains x, ascending, in O(candidates.size()).
  /// Equal to find(x, out) whenever `candidates` holds every support that contains x.
  void find(const Vec2& x, std::span<const Index> candidates, std::vector<Index>& out) const;
  const Supports& supports() const { return *supports_; }

 private:
  struct Tree;
  const Supports* supports_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace pum
