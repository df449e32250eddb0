#include "geometry/supports.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <cmath>

#include "core/errors.hpp"

namespace pum {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
using Entry = std::pair<BBox, Index>;

std::vector<double> dilatation_from_spacing(const NodeCloud& nodes, double factor, double spacing) {
  if (!(factor > 0.0) || !(spacing > 0.0) || !std::isfinite(factor * spacing))
    throw InputError("pu.dilatation.factor", "expected a positive finite factor and spacing");
  return std::vector<double>(static_cast<std::size_t>(nodes.size()), factor * spacing);
}

std::vector<double> dilatation_from_neighbour(const NodeCloud& nodes, double factor, Index m) {
  if (!(factor > 0.0) || !std::isfinite(factor))
    throw InputError("pu.dilatation.factor", "expected a positive finite factor");
  std::vector<double> r = nth_neighbour_distance(nodes, m);
  for (double& v : r) {
    if (!(v > 0.0))
      throw InputError("nodes", "coincident nodes: the distance to a neighbour is zero");
    v *= factor;
  }
  return r;
}

Box Supports::bounding_box(Index i) const {
  const Vec2& c = nodes.points[static_cast<std::size_t>(i)];
  const double r = radius[static_cast<std::size_t>(i)];
  return Box{c - Vec2(r, r), c + Vec2(r, r)};
}

struct NeighbourSearch::Tree {
  bgi::rtree<Entry, bgi::rstar<16>> rtree;
};

NeighbourSearch::NeighbourSearch(const Supports& supports) : supports_(&supports) {
  if (static_cast<Index>(supports.radius.size()) != supports.size())
    throw InputError("pu.dilatation", "one dilatation per node expected");
  std::vector<Entry> entries;
  entries.reserve(supports.radius.size());
  for (Index i = 0; i < supports.size(); ++i) {
    const double r = supports.radius[static_cast<std::size_t>(i)];
    if (!(r > 0.0) || !std::isfinite(r))
      throw InputError("pu.dilatation", "node " + std::to_string(i) + " has a non-positive or non-finite dilatation");
    const Box b = supports.bounding_box(i);
    entries.emplace_back(BBox(BPoint(b.lo.x(), b.lo.y()), BPoint(b.hi.x(), b.hi.y())), i);
  }
  tree_ = std::make_unique<Tree>(Tree{bgi::rtree<Entry, bgi::rstar<16>>(entries.begin(), entries.end())});
}

NeighbourSearch::~NeighbourSearch() = default;
NeighbourSearch::NeighbourSearch(NeighbourSearch&&) noexcept = default;
NeighbourSearch& NeighbourSearch::operator=(NeighbourSearch&&) noexcept = default;

void NeighbourSearch::find(const Vec2& x, std::vector<Index>& out) const {
  out.clear();
  const BPoint p(x.x(), x.y());
  for (auto it = tree_->rtree.qbegin(bgi::intersects(p)); it != tree_->rtree.qend(); ++it)
    if (supports_->contains(it->second, x)) out.push_back(it->second);
  std::sort(out.begin(), out.end());
}

void NeighbourSearch::find(const Vec2& x, std::span<const Index> candidates, std::vector<Index>& out) const {
  out.clear();
  for (Index i : candidates)
    if (supports_->contains(i, x)) out.push_back(i);
}

void NeighbourSearch::find_intersecting(const Box& box, std::vector<Index>& out) const {
  out.clear();
  const BBox q(BPoint(box.lo.x(), box.lo.y()), BPoint(box.hi.x(), box.hi.y()));
  for (auto it = tree_->rtree.qbegin(bgi::intersects(q)); it != tree_->rtree.qend(); ++it)
    out.push_back(it->second);
  std::sort(out.begin(), out.end());
}

}  // namespace pum
