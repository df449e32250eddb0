#include "enrichment/crack_selection.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "geometry/polygon.hpp"

namespace pum {

namespace {
constexpr double relative_tolerance = 1e-12;  // as geometry/crack.cpp: touching the rim is outside
}

bool support_cut_by(const SupportGeometry& support, const Crack& crack) {
  const Box& b = support.box;
  // The crack's bounding box misses the support's: nothing to do (the common case by far).
  bool overlaps = false;
  for (Index k = 0; k < crack.segment_count() && !overlaps; ++k) {
    const Vec2& p = crack.points()[static_cast<std::size_t>(k)];
    const Vec2& q = crack.points()[static_cast<std::size_t>(k + 1)];
    overlaps = std::max(p.x(), q.x()) >= b.lo.x() && std::min(p.x(), q.x()) <= b.hi.x() &&
               std::max(p.y(), q.y()) >= b.lo.y() && std::min(p.y(), q.y()) <= b.hi.y();
  }
  if (!overlaps) return false;
  switch (support.shape) {
    case SupportGeometry::Shape::circle: return crack.splits(crack.pieces_in_circle(support.centre, support.radius));
    case SupportGeometry::Shape::box: return crack.splits(crack.pieces_in_box(support.box));
    case SupportGeometry::Shape::polygon: return crack.splits(crack.pieces_in_polygon(support.polygon));
  }
  return false;
}

bool support_contains(const SupportGeometry& support, const Vec2& x) {
  switch (support.shape) {
    case SupportGeometry::Shape::circle: {
      const double r = support.radius * (1.0 - relative_tolerance);
      return (x - support.centre).squaredNorm() < r * r;
    }
    case SupportGeometry::Shape::box: {
      const double tau = relative_tolerance * std::max(support.box.width(), support.box.height());
      return x.x() > support.box.lo.x() + tau && x.x() < support.box.hi.x() - tau &&
             x.y() > support.box.lo.y() + tau && x.y() < support.box.hi.y() - tau;
    }
    case SupportGeometry::Shape::polygon: {
      const auto& ring = support.polygon;
      const double tau = relative_tolerance * std::max(support.box.width(), support.box.height());
      bool in = false;
      for (std::size_t e = 0; e < ring.size(); ++e) {
        const Vec2& u = ring[e];
        const Vec2& v = ring[(e + 1) % ring.size()];
        if (project_to_segment(x, u, v).distance <= tau) return false;
        if ((u.y() > x.y()) != (v.y() > x.y()) && x.x() < u.x() + (x.y() - u.y()) * (v.x() - u.x()) / (v.y() - u.y()))
          in = !in;
      }
      return in;
    }
  }
  return false;
}

bool support_inside_disc(const SupportGeometry& support, const Vec2& centre, double radius) {
  switch (support.shape) {
    case SupportGeometry::Shape::circle: return (support.centre - centre).norm() + support.radius <= radius;
    case SupportGeometry::Shape::box: {
      const Box& b = support.box;
      for (const Vec2& corner : {b.lo, b.hi, Vec2(b.lo.x(), b.hi.y()), Vec2(b.hi.x(), b.lo.y())})
        if ((corner - centre).norm() > radius) return false;
      return true;
    }
    case SupportGeometry::Shape::polygon:
      // The disc is convex: the polygon lies inside it when its vertices do.
      return std::all_of(support.polygon.begin(), support.polygon.end(),
                         [&](const Vec2& v) { return (v - centre).norm() <= radius; });
  }
  return false;
}

std::vector<Index> nodes_inside_disc(const PartitionOfUnity& pu, const Vec2& centre, double radius) {
  std::vector<Index> out;
  for (Index i = 0; i < pu.node_count(); ++i)
    if (support_inside_disc(pu.support_geometry(i), centre, radius)) out.push_back(i);
  return out;
}

std::vector<Index> nodes_cut_by_crack(const PartitionOfUnity& pu, const Crack& crack) {
  std::vector<Index> out;
  for (Index i = 0; i < pu.node_count(); ++i)
    if (support_cut_by(pu.support_geometry(i), crack)) out.push_back(i);
  return out;
}

std::vector<Index> nodes_near_tip(const PartitionOfUnity& pu, const Vec2& tip, double radius) {
  if (!(radius >= 0.0 && std::isfinite(radius)))
    throw InputError("enrichment.radius", "the tip radius must be finite and >= 0");
  std::vector<Index> out;
  for (Index i = 0; i < pu.node_count(); ++i) {
    const bool near = radius > 0.0 && (pu.node(i) - tip).norm() <= radius;
    if (near || (pu.support_box(i).contains(tip) && support_contains(pu.support_geometry(i), tip))) out.push_back(i);
  }
  return out;
}

}  // namespace pum
