#include "quadrature/cell_quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "core/errors.hpp"
#include "geometry/domain_geometry.hpp"
#include "geometry/polygon.hpp"
#include "quadrature/gauss_legendre.hpp"
#include "quadrature/polygon_triangulation.hpp"
#include "quadrature/triangle_rule.hpp"

namespace pum {

namespace {

void check_degree(int degree, const std::string& path, int min = 1) {
  if (degree < min || degree > 30) {
    throw InputError(path, "expected an integer " + std::to_string(min) + "..30, got " +
                               std::to_string(degree));
  }
}

void check_count(Index n, const std::string& path) {
  if (n < 1) throw InputError(path, "expected an integer >= 1, got " + std::to_string(n));
}

// Does the segment a → b meet the closed box? (Liang–Barsky clipping of the parameter range.)
bool segment_meets_box(const Vec2& a, const Vec2& b, const Box& box) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < box.lo[k] || a[k] > box.hi[k]) return false;
      continue;
    }
    double ta = (box.lo[k] - a[k]) / d[k];
    double tb = (box.hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

BgPolygon box_polygon(const Box& box) {
  BgPolygon p;
  bg::convert(to_bg(box), p);
  return p;
}

Box envelope(const BgMultiPolygon& pieces) {
  BgBox e;
  bg::envelope(pieces, e);
  return Box{to_vec(e.min_corner()), to_vec(e.max_corner())};
}

std::vector<Vec2> open_ring(const BgPolygon::ring_type& ring) {
  std::vector<Vec2> out;
  out.reserve(ring.size());
  for (const auto& p : ring) out.push_back(to_vec(p));
  if (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

// Sutherland–Hodgman clipping of one ring (open or closed) to the box. For a non-convex ring the
// result may contain degenerate edges along the box, but its signed area — and the signed
// integral of any function over it — is exactly that of the ring's region inside the box.
std::vector<Vec2> clip_ring(const BgPolygon::ring_type& ring, const Box& box) {
  std::vector<Vec2> poly = open_ring(ring);
  for (int side = 0; side < 4 && !poly.empty(); ++side) {
    const int axis = side % 2;
    const bool lower = side < 2;
    const double c = lower ? box.lo[axis] : box.hi[axis];
    auto inside = [&](const Vec2& p) { return lower ? p[axis] >= c : p[axis] <= c; };
    std::vector<Vec2> out;
    out.reserve(poly.size() + 4);
    for (size_t i = 0; i < poly.size(); ++i) {
      const Vec2& p = poly[i];
      const Vec2& q = poly[(i + 1) % poly.size()];
      const bool pin = inside(p), qin = inside(q);
      if (pin) out.push_back(p);
      if (pin != qin) {
        const double t = (c - p[axis]) / (q[axis] - p[axis]);
        Vec2 x = p + t * (q - p);
        x[axis] = c;
        out.push_back(x);
      }
    }
    poly = std::move(out);
  }
  return poly;
}

// |box ∩ polygon| without Boost's overlay: Σ over rings of the signed area of the clipped ring
// (holes are clockwise, so they subtract).
double clipped_area(const BgPolygon& polygon, const Box& box) {
  // signed_area about a vertex of each clipped ring: small cells far from the origin keep their digits.
  double area = signed_area(clip_ring(polygon.outer(), box));
  for (const auto& inner : polygon.inners()) area += signed_area(clip_ring(inner, box));
  return area;
}

// Fallback for the rare degenerate configurations where Boost's overlay returns a wrong result
// (a ring through a cell corner to rounding): fans over the clipped rings with signed weights.
// Still exact for polynomials, but weights may be negative and points may leave Ω (not the box).
void append_signed_fans(const BgPolygon& polygon, const Box& box, const TriangleRule& rule,
                        std::vector<QuadraturePoint>& out) {
  auto fan = [&](const std::vector<Vec2>& q) {
    for (size_t i = 1; i + 1 < q.size(); ++i) {
      const Vec2 e1 = q[i] - q[0], e2 = q[i + 1] - q[0];
      const double area = 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
      if (area == 0.0) continue;
      for (Index k = 0; k < rule.size(); ++k) {
        const auto& l = rule.barycentric[k];
        out.push_back({q[0] + l[1] * e1 + l[2] * e2, area * rule.weights[k]});
      }
    }
  };
  fan(clip_ring(polygon.outer(), box));
  for (const auto& inner : polygon.inners()) fan(clip_ring(inner, box));
}

// box ∩ region by Boost (no rescaling); false if its area disagrees with clipped_area().
bool checked_intersection(const Box& box, const BgPolygon& region, double exact_area,
                          BgMultiPolygon& pieces) {
  intersect(box_polygon(box), region, pieces);
  const double box_area = box.width() * box.height();
  return std::abs(bg::area(pieces) - exact_area) <= 1e-12 * box_area;
}

// Integrates the pieces (all inside `box`): simple pieces are triangulated; a piece with holes is
// split by the vertical (or, for a degenerate width, horizontal) line through the middle of the
// bounding box of its first hole, which crosses that hole, so each split removes one hole from
// the interior and the recursion ends after at most (number of holes) levels.
void integrate_pieces(const BgMultiPolygon& pieces, const Box& box, const TriangleRule& rule,
                      std::vector<QuadraturePoint>& out, int depth) {
  if (depth > 64) {
    throw NumericalError("background_cell_quadrature: could not split a cut cell with holes into "
                         "simple pieces (64 levels)");
  }
  for (const BgPolygon& piece : pieces) {
    if (piece.inners().empty()) {
      for (const auto& t : triangulate_simple_polygon(open_ring(piece.outer()))) {
        append_triangle_rule(rule, t, out);
      }
      continue;
    }
    BgBox hole;
    bg::envelope(piece.inners().front(), hole);
    const int axis = (hole.max_corner().x() - hole.min_corner().x() >=
                      hole.max_corner().y() - hole.min_corner().y())
                         ? 0
                         : 1;
    const double cut = axis == 0 ? 0.5 * (hole.min_corner().x() + hole.max_corner().x())
                                 : 0.5 * (hole.min_corner().y() + hole.max_corner().y());
    Box lower = box, upper = box;
    lower.hi[axis] = cut;
    upper.lo[axis] = cut;
    for (const Box& half : {lower, upper}) {
      BgMultiPolygon sub;
      if (checked_intersection(half, piece, clipped_area(piece, half), sub)) {
        integrate_pieces(sub, half, rule, out, depth + 1);
      } else {
        append_signed_fans(piece, half, rule, out);
      }
    }
  }
}

}  // namespace

void validate_integration_options(const IntegrationOptions& options) {
  check_count(options.cells_x, "integration.cells_x");
  check_count(options.cells_y, "integration.cells_y");
  check_degree(options.degree, "integration.degree");
  check_degree(options.boundary_degree, "integration.boundary_degree", 0);
  check_count(options.boundary_subdivisions, "integration.boundary_subdivisions");
  if (options.singular_levels < 0 || options.singular_levels > 30)
    throw InputError("integration.singular_levels",
                     "expected an integer 0..30, got " + std::to_string(options.singular_levels));
  for (const Vec2& x : options.singular_points)
    if (!x.allFinite()) throw InputError("integration.singular_points", "expected finite points");
}

std::vector<QuadratureCell> background_cell_quadrature(const Domain& domain,
                                                       const IntegrationOptions& options) {
  validate_integration_options(options);
  const Index nx = options.cells_x, ny = options.cells_y;
  const Box bb = domain.bounding_box();
  auto cell_box = [&](Index i, Index j) {
    // Edges from the same formula on both sides, so neighbouring cells share them exactly.
    auto gx = [&](Index k) { return k == nx ? bb.hi.x() : bb.lo.x() + bb.width() * double(k) / double(nx); };
    auto gy = [&](Index k) { return k == ny ? bb.hi.y() : bb.lo.y() + bb.height() * double(k) / double(ny); };
    return Box{Vec2(gx(i), gy(j)), Vec2(gx(i + 1), gy(j + 1))};
  };

  // Cells that a boundary segment touches are candidates for clipping; the others lie wholly
  // inside or outside and are classified by their centre.
  std::vector<char> touched(static_cast<size_t>(nx * ny), 0);
  const double hx = bb.width() / double(nx), hy = bb.height() / double(ny);
  for (const BoundarySegment& s : domain.segments()) {
    const Vec2 lo = s.a.cwiseMin(s.b), hi = s.a.cwiseMax(s.b);
    auto range = [](double v, double origin, double h, Index n) {
      return std::clamp<Index>(static_cast<Index>(std::floor((v - origin) / h)), 0, n - 1);
    };
    const Index i0 = range(lo.x(), bb.lo.x(), hx, nx) - 1, i1 = range(hi.x(), bb.lo.x(), hx, nx) + 1;
    const Index j0 = range(lo.y(), bb.lo.y(), hy, ny) - 1, j1 = range(hi.y(), bb.lo.y(), hy, ny) + 1;
    for (Index j = std::max<Index>(j0, 0); j <= std::min(j1, ny - 1); ++j) {
      for (Index i = std::max<Index>(i0, 0); i <= std::min(i1, nx - 1); ++i) {
        Box b = cell_box(i, j);
        const Vec2 pad(1e-12 * hx, 1e-12 * hy);
        b.lo -= pad;
        b.hi += pad;
        if (segment_meets_box(s.a, s.b, b)) touched[static_cast<size_t>(j * nx + i)] = 1;
      }
    }
  }

  const GaussRule1D gauss = gauss_legendre(gauss_points_for_degree(options.degree));
  const TriangleRule& tri = triangle_rule(options.degree);
  const BgPolygon& polygon = domain.geometry().polygon;
  // The rule of one box: `touched` boxes may be cut by the boundary, the others lie wholly
  // inside or outside and are classified by their centre.
  const auto box_rule = [&](const Box& box, bool touched, QuadratureCell& cell) {
    const double box_area = box.width() * box.height();
    if (!touched) {
      if (!domain.contains(0.5 * (box.lo + box.hi))) return;
      cell.bounds = box;
      append_tensor_rule(box, gauss, cell.points);
      return;
    }
    // The clipped area decides first: Boost's overlay is fragile exactly where the boundary
    // runs along cell edges or through cell corners, and such cells are whole or empty.
    const double area = clipped_area(polygon, box);
    if (area <= 1e-14 * box_area) return;  // the boundary only touches this cell
    if (std::abs(area - box_area) <= 1e-13 * box_area) {
      cell.bounds = box;  // boundary along the cell's edges: the cell is whole
      append_tensor_rule(box, gauss, cell.points);
      return;
    }
    BgMultiPolygon pieces;
    if (checked_intersection(box, polygon, area, pieces)) {
      cell.bounds = envelope(pieces);
      integrate_pieces(pieces, box, tri, cell.points, 0);
    } else {
      cell.bounds = box;
      append_signed_fans(polygon, box, tri, cell.points);
    }
  };
  const auto contains_singular_point = [&](const Box& box) {
    for (const Vec2& x : options.singular_points)
      if (x.x() >= box.lo.x() && x.x() <= box.hi.x() && x.y() >= box.lo.y() && x.y() <= box.hi.y()) return true;
    return false;
  };
  // Graded quadtree towards the singular points; every sub-box is treated as touched (its
  // clipped area decides), the bounds of the cell are those of the whole background cell.
  const std::function<void(const Box&, int, QuadratureCell&)> graded = [&](const Box& box, int level,
                                                                           QuadratureCell& cell) {
    if (level == 0 || !contains_singular_point(box)) {
      QuadratureCell part;
      box_rule(box, true, part);
      cell.points.insert(cell.points.end(), part.points.begin(), part.points.end());
      return;
    }
    const Vec2 mid = 0.5 * (box.lo + box.hi);
    for (const Box& quarter : {Box{box.lo, mid}, Box{Vec2(mid.x(), box.lo.y()), Vec2(box.hi.x(), mid.y())},
                               Box{Vec2(box.lo.x(), mid.y()), Vec2(mid.x(), box.hi.y())}, Box{mid, box.hi}})
      graded(quarter, level - 1, cell);
  };
  std::vector<QuadratureCell> cells;
  for (Index j = 0; j < ny; ++j) {
    for (Index i = 0; i < nx; ++i) {
      const Box box = cell_box(i, j);
      QuadratureCell cell;
      if (options.singular_levels > 0 && contains_singular_point(box)) {
        graded(box, options.singular_levels, cell);
        cell.bounds = box;
      } else {
        box_rule(box, touched[static_cast<size_t>(j * nx + i)] != 0, cell);
      }
      if (cell.points.empty()) continue;
      cell.outline = {box.lo, Vec2(box.hi.x(), box.lo.y()), box.hi, Vec2(box.lo.x(), box.hi.y())};
      cells.push_back(std::move(cell));
    }
  }
  return cells;
}

std::vector<QuadratureCell> triangle_quadrature(const std::vector<std::array<Vec2, 3>>& triangles,
                                                int degree) {
  check_degree(degree, "integration.degree");
  const TriangleRule& rule = triangle_rule(degree);
  std::vector<QuadratureCell> cells(triangles.size());
  for (size_t e = 0; e < triangles.size(); ++e) {
    const auto& t = triangles[e];
    cells[e].bounds = Box{t[0].cwiseMin(t[1]).cwiseMin(t[2]), t[0].cwiseMax(t[1]).cwiseMax(t[2])};
    cells[e].points.reserve(static_cast<size_t>(rule.size()));
    append_triangle_rule(rule, t, cells[e].points);
    const double orientation = (t[1] - t[0]).x() * (t[2] - t[0]).y() - (t[1] - t[0]).y() * (t[2] - t[0]).x();
    cells[e].outline = orientation >= 0.0 ? std::vector<Vec2>{t[0], t[1], t[2]} : std::vector<Vec2>{t[0], t[2], t[1]};
  }
  return cells;
}

std::vector<QuadratureCell> quadrilateral_quadrature(
    const std::vector<std::array<Vec2, 4>>& quadrilaterals, int degree) {
  check_degree(degree, "integration.degree");
  const GaussRule1D g = gauss_legendre(gauss_points_for_degree(degree + 1));
  std::vector<QuadratureCell> cells(quadrilaterals.size());
  for (size_t e = 0; e < quadrilaterals.size(); ++e) {
    const auto& v = quadrilaterals[e];
    // Corner cross products: all of one sign iff the element is convex and non-degenerate.
    double diameter = std::max((v[2] - v[0]).norm(), (v[3] - v[1]).norm());
    int positive = 0, negative = 0;
    for (int k = 0; k < 4; ++k) {
      const Vec2 e1 = v[(k + 1) % 4] - v[k];
      const Vec2 e2 = v[(k + 3) % 4] - v[k];
      const double c = e1.x() * e2.y() - e1.y() * e2.x();
      if (c > 1e-14 * diameter * diameter) ++positive;
      if (c < -1e-14 * diameter * diameter) ++negative;
    }
    if (!(positive == 4 || negative == 4) || !std::isfinite(diameter)) {
      throw InputError("quadrilaterals[" + std::to_string(e) + "]",
                       "expected a convex, non-degenerate quadrilateral with vertices in order");
    }
    QuadratureCell& cell = cells[e];
    cell.bounds = Box{v[0].cwiseMin(v[1]).cwiseMin(v[2]).cwiseMin(v[3]),
                      v[0].cwiseMax(v[1]).cwiseMax(v[2]).cwiseMax(v[3])};
    cell.outline.assign(v.begin(), v.end());
    if (negative == 4) std::reverse(cell.outline.begin(), cell.outline.end());
    cell.points.reserve(static_cast<size_t>(g.size() * g.size()));
    for (Index j = 0; j < g.size(); ++j) {
      const double eta = g.nodes[j];
      for (Index i = 0; i < g.size(); ++i) {
        const double xi = g.nodes[i];
        const double n0 = 0.25 * (1 - xi) * (1 - eta), n1 = 0.25 * (1 + xi) * (1 - eta);
        const double n2 = 0.25 * (1 + xi) * (1 + eta), n3 = 0.25 * (1 - xi) * (1 + eta);
        const Vec2 dxi = 0.25 * ((1 - eta) * (v[1] - v[0]) + (1 + eta) * (v[2] - v[3]));
        const Vec2 deta = 0.25 * ((1 - xi) * (v[3] - v[0]) + (1 + xi) * (v[2] - v[1]));
        const double det = dxi.x() * deta.y() - dxi.y() * deta.x();
        cell.points.push_back({n0 * v[0] + n1 * v[1] + n2 * v[2] + n3 * v[3],
                               std::abs(det) * g.weights[i] * g.weights[j]});
      }
    }
  }
  return cells;
}

double total_weight(const std::vector<QuadratureCell>& cells) {
  // Neumaier's compensated sum: 10^5–10^6 weights would otherwise lose ~1e-11 relative.
  double sum = 0.0, compensation = 0.0;
  for (const auto& c : cells) {
    for (const auto& q : c.points) {
      const double t = sum + q.weight;
      compensation += std::abs(sum) >= std::abs(q.weight) ? (sum - t) + q.weight : (q.weight - t) + sum;
      sum = t;
    }
  }
  return sum + compensation;
}

Index total_points(const std::vector<QuadratureCell>& cells) {
  Index n = 0;
  for (const auto& c : cells) n += static_cast<Index>(c.points.size());
  return n;
}

}  // namespace pum
