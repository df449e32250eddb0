#include "quadrature/polygon_triangulation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "geometry/polygon.hpp"

namespace pum {

namespace {

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// r in the closed triangle (a, b, c), counter-clockwise.
bool in_triangle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& r) {
  return cross(a, b, r) >= 0.0 && cross(b, c, r) >= 0.0 && cross(c, a, r) >= 0.0;
}

}  // namespace

std::vector<std::array<Vec2, 3>> triangulate_simple_polygon(const std::vector<Vec2>& ring) {
  std::vector<Vec2> p = clean_ring(ring);
  std::vector<std::array<Vec2, 3>> out;
  if (p.size() < 3) return out;
  const double area = signed_area(p);
  if (area == 0.0) return out;
  if (area < 0.0) std::reverse(p.begin(), p.end());
  const double total = std::abs(area);

  // Length scale for the "collinear" tolerance on cross products.
  double extent = 0.0;
  for (const Vec2& v : p) extent = std::max(extent, (v - p[0]).lpNorm<Eigen::Infinity>());
  const double tol = 1e-14 * extent * extent;

  const size_t n = p.size();
  bool convex = true;
  for (size_t i = 0; i < n && convex; ++i) convex = cross(p[(i + n - 1) % n], p[i], p[(i + 1) % n]) >= -tol;

  if (convex) {
    for (size_t i = 1; i + 1 < n; ++i) {
      if (cross(p[0], p[i], p[i + 1]) > tol) out.push_back({p[0], p[i], p[i + 1]});
    }
  } else {
    // Ear clipping on a circular index list, O(n³) worst case; cut-cell pieces are small.
    std::vector<size_t> idx(n);
    for (size_t i = 0; i < n; ++i) idx[i] = i;
    size_t guard = 0;
    size_t i = 0;
    while (idx.size() > 3 && guard < 2 * idx.size() + 2) {
      const size_t m = idx.size();
      const size_t ip = idx[(i + m - 1) % m], ic = idx[i % m], in = idx[(i + 1) % m];
      const double c = cross(p[ip], p[ic], p[in]);
      bool clip = false;
      if (std::abs(c) <= tol) {
        clip = true;  // collinear or spike: removing the vertex changes no area worth counting
      } else if (c > 0.0) {
        clip = true;
        for (size_t k = 0; k < m && clip; ++k) {
          const size_t r = idx[k];
          if (r == ip || r == ic || r == in) continue;
          if (p[r] == p[ip] || p[r] == p[ic] || p[r] == p[in]) continue;
          if (in_triangle(p[ip], p[ic], p[in], p[r])) clip = false;
        }
        if (clip) out.push_back({p[ip], p[ic], p[in]});
      }
      if (clip) {
        idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i % m));
        guard = 0;
        if (i >= idx.size()) i = 0;
      } else {
        i = (i + 1) % m;
        ++guard;
      }
    }
    if (idx.size() == 3) {
      const double c = cross(p[idx[0]], p[idx[1]], p[idx[2]]);
      if (c > tol) out.push_back({p[idx[0]], p[idx[1]], p[idx[2]]});
    }
  }

  double covered = 0.0;
  for (const auto& t : out) covered += 0.5 * cross(t[0], t[1], t[2]);
  if (std::abs(covered - total) > 1e-10 * total + 1e-13 * extent * extent) {
    throw NumericalError("triangulate_simple_polygon: triangles cover " + std::to_string(covered) +
                         " of a polygon with area " + std::to_string(total) + " (" +
                         std::to_string(n) + " vertices); the ring is not simple");
  }
  return out;
}

}  // namespace pum
