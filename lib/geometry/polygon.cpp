#include "geometry/polygon.hpp"

#include <algorithm>
#include <cmath>

namespace pum {

double signed_area(const std::vector<Vec2>& ring, const Vec2& origin) {
  double twice = 0.0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Vec2 a = ring[k] - origin, b = ring[(k + 1) % ring.size()] - origin;
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

double signed_area(const std::vector<Vec2>& ring) {
  // About ring[0] the first and last terms vanish: the fan of triangles (p0, p_i, p_i+1).
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
    const Vec2 a = ring[i] - ring[0], b = ring[i + 1] - ring[0];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

SegmentProjection project_to_segment(const Vec2& x, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double length2 = d.squaredNorm();
  SegmentProjection p;
  p.t = length2 > 0.0 ? std::clamp((x - a).dot(d) / length2, 0.0, 1.0) : 0.0;
  p.point = a + p.t * d;
  p.distance = (p.point - x).norm();
  return p;
}

std::vector<Vec2> clean_ring(std::vector<Vec2> ring, const RingCleaning& options) {
  if (ring.empty()) return ring;
  double extent = 0.0;
  for (const Vec2& v : ring) extent = std::max(extent, (v - ring[0]).lpNorm<Eigen::Infinity>());
  const double tol = options.tolerance * extent;
  const auto same = [&](const Vec2& p, const Vec2& q) {
    return tol > 0.0 ? (p - q).lpNorm<Eigen::Infinity>() <= tol : p == q;
  };
  std::vector<Vec2> out;
  out.reserve(ring.size());
  for (const Vec2& p : ring)
    if (out.empty() || !same(p, out.back())) out.push_back(p);
  while (out.size() > 1 && same(out.front(), out.back())) out.pop_back();

  if (options.drop_collinear) {
    // Remove one vertex at a time until none is collinear with its neighbours: removing one
    // can make its neighbour collinear in turn.
    bool changed = true;
    while (changed && out.size() >= 3) {
      changed = false;
      for (std::size_t i = 0; i < out.size() && out.size() >= 3; ++i) {
        const Vec2& a = out[(i + out.size() - 1) % out.size()];
        const Vec2& b = out[i];
        const Vec2& c = out[(i + 1) % out.size()];
        const Vec2 ac = c - a, ab = b - a;
        const double cross = ac.x() * ab.y() - ac.y() * ab.x();
        // Distance of b from the line through a and c (from a itself if a == c: a spike).
        const double offset = ac.norm() > 0.0 ? std::abs(cross) / ac.norm() : ab.norm();
        if (offset <= tol) {
          out.erase(out.begin() + static_cast<std::ptrdiff_t>(i));
          changed = true;
          --i;  // look at the vertex that moved into place i (i wraps to max then ++ to 0)
        }
      }
    }
  }

  if (options.orientation != RingOrientation::keep) {
    const double area = signed_area(out);
    if ((options.orientation == RingOrientation::counter_clockwise && area < 0.0) ||
        (options.orientation == RingOrientation::clockwise && area > 0.0))
      std::reverse(out.begin(), out.end());
  }
  return out;
}

}  // namespace pum
