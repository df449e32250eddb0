#include "quadrature/crack_quadrature.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <string>

#include "core/errors.hpp"
#include "geometry/domain_geometry.hpp"
#include "geometry/polygon.hpp"
#include "quadrature/gauss_legendre.hpp"
#include "quadrature/triangle_rule.hpp"

namespace pum {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using FaceBase = CGAL::Triangulation_face_base_with_info_2<int, Kernel, CGAL::Constrained_triangulation_face_base_2<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_2<Kernel>, FaceBase>;
// Exact_predicates_tag: constraints may cross (a crack segment and the cell boundary); the
// crossing points are constructed in double precision, every input point is kept exactly.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

struct Segment {
  Vec2 a, b;
};

double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

double triangle_area(const std::array<Vec2, 3>& t) { return 0.5 * std::abs(cross(t[1] - t[0], t[2] - t[0])); }

Box ring_box(const std::vector<Vec2>& ring) {
  Box b{ring.front(), ring.front()};
  for (const Vec2& p : ring) b.lo = b.lo.cwiseMin(p), b.hi = b.hi.cwiseMax(p);
  return b;
}

bool boxes_meet(const Box& a, const Box& b) {
  return a.lo.x() <= b.hi.x() && b.lo.x() <= a.hi.x() && a.lo.y() <= b.hi.y() && b.lo.y() <= a.hi.y();
}

// The part of a → b in the closed box (Liang–Barsky); ends inside the box are kept bit for bit.
bool clip_to_box(const Segment& s, const Box& box, Segment& out) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = s.b - s.a;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (s.a[k] < box.lo[k] || s.a[k] > box.hi[k]) return false;
      continue;
    }
    double ta = (box.lo[k] - s.a[k]) / d[k], tb = (box.hi[k] - s.a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  out.a = t0 > 0.0 ? Vec2(s.a + t0 * d) : s.a;
  out.b = t1 < 1.0 ? Vec2(s.a + t1 * d) : s.b;
  return true;
}

// Does the segment pass through the interior of the convex counter-clockwise polygon? (Cyrus–Beck
// clipping, then the midpoint of the clipped part strictly inside: a crack along an edge or
// through a corner does not cut the cell.)
bool crosses_interior(const Segment& s, const std::vector<Vec2>& poly, double tol) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = s.b - s.a;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 e = poly[(i + 1) % n] - poly[i];
    // inside: cross(e, x − p_i) ≥ 0
    const double num = cross(e, s.a - poly[i]);
    const double den = cross(e, d);
    if (den == 0.0) {
      if (num < 0.0) return false;
      continue;
    }
    const double t = -num / den;
    if (den > 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const Vec2 mid = s.a + 0.5 * (t0 + t1) * d;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 e = poly[(i + 1) % n] - poly[i];
    if (cross(e, mid - poly[i]) <= tol * e.norm()) return false;
  }
  return true;
}

bool in_closed_polygon(const Vec2& x, const std::vector<Vec2>& poly, double tol) {
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2 e = poly[(i + 1) % poly.size()] - poly[i];
    if (cross(e, x - poly[i]) < -tol * e.norm()) return false;
  }
  return true;
}

void check_convex(const std::vector<Vec2>& poly, double diameter) {
  const size_t n = poly.size();
  bool ok = n >= 3;
  for (size_t i = 0; i < n && ok; ++i)
    ok = cross(poly[(i + 1) % n] - poly[i], poly[(i + 2) % n] - poly[(i + 1) % n]) >= -1e-14 * diameter * diameter;
  if (!ok || signed_area(poly) <= 0.0)
    throw NumericalError("cut_cells_by_cracks: a cell that a crack cuts has no convex counter-clockwise outline (" +
                         std::to_string(n) + " vertices)");
}

BgPolygon to_polygon(const std::vector<Vec2>& ring) {
  BgPolygon p;
  for (const Vec2& v : ring) p.outer().push_back(to_bg(v));
  p.outer().push_back(to_bg(ring.front()));
  bg::correct(p);
  return p;
}

struct Piece {
  std::vector<std::array<Vec2, 3>> triangles;
  /// Its boundary, counter-clockwise about the piece: the region's boundary and both faces of
  /// every crack segment in it.
  std::vector<std::array<Vec2, 2>> boundary;
  double area = 0.0;
};

// The pieces of `region` between the crack segments: the constrained Delaunay triangulation of
// the region's rings and the segments, its faces inside the region, connected across the edges
// that are not crack segments.
std::vector<Piece> split_region(const BgMultiPolygon& region, const std::vector<Segment>& segments,
                                const std::vector<Vec2>& tips) {
  Cdt cdt;
  auto add_ring = [&](const auto& ring) {
    for (size_t i = 0; i + 1 < ring.size(); ++i) {
      const auto& p = ring[i];
      const auto& q = ring[i + 1];
      if (p.x() == q.x() && p.y() == q.y()) continue;
      cdt.insert_constraint(Kernel::Point_2(p.x(), p.y()), Kernel::Point_2(q.x(), q.y()));
    }
  };
  for (const BgPolygon& piece : region) {
    add_ring(piece.outer());
    for (const auto& inner : piece.inners()) add_ring(inner);
  }
  BgBox envelope;
  bg::envelope(region, envelope);
  Box box{to_vec(envelope.min_corner()), to_vec(envelope.max_corner())};
  // Clipped to a box well beyond the region: the crossings with its boundary are then made by
  // CGAL against the boundary constraints, not near them by the clipping.
  const Vec2 pad = 0.25 * (box.hi - box.lo);
  box.lo -= pad;
  box.hi += pad;
  for (const Segment& s : segments) {
    Segment c;
    if (clip_to_box(s, box, c) && c.a != c.b)
      cdt.insert_constraint(Kernel::Point_2(c.a.x(), c.a.y()), Kernel::Point_2(c.b.x(), c.b.y()));
  }
  for (const Vec2& t : tips)
    if (box.contains(t)) cdt.insert(Kernel::Point_2(t.x(), t.y()));

  // Faces inside the region (its rings are constraints, so a face is wholly in or out): -1 out,
  // else the union-find parent.
  std::vector<Cdt::Face_handle> faces;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    const auto& p0 = f->vertex(0)->point();
    const auto& p1 = f->vertex(1)->point();
    const auto& p2 = f->vertex(2)->point();
    const BgPoint centroid((p0.x() + p1.x() + p2.x()) / 3.0, (p0.y() + p1.y() + p2.y()) / 3.0);
    if (bg::within(centroid, region)) {
      f->info() = static_cast<int>(faces.size());
      faces.push_back(f);
    } else {
      f->info() = -1;
    }
  }
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
    if (cdt.is_infinite(f)) f->info() = -1;
  std::vector<int> parent(faces.size());
  std::iota(parent.begin(), parent.end(), 0);
  const std::function<int(int)> root = [&](int i) { return parent[i] == i ? i : parent[i] = root(parent[i]); };
  for (const auto& f : faces) {
    for (int i = 0; i < 3; ++i) {
      const int g = f->neighbor(i)->info();
      // A constrained edge between two inside faces is a crack segment: the sides stay apart.
      if (g >= 0 && !cdt.is_constrained(Cdt::Edge(f, i))) parent[root(f->info())] = root(g);
    }
  }
  std::vector<int> piece_of(faces.size(), -1);
  std::vector<Piece> pieces;
  for (const auto& f : faces) {
    const int r = root(f->info());
    if (piece_of[r] < 0) piece_of[r] = static_cast<int>(pieces.size()), pieces.emplace_back();
    Piece& p = pieces[static_cast<size_t>(piece_of[r])];
    std::array<Vec2, 3> t;
    for (int k = 0; k < 3; ++k) t[k] = Vec2(f->vertex(k)->point().x(), f->vertex(k)->point().y());
    p.area += triangle_area(t);
    p.triangles.push_back(t);
    // CGAL's faces are counter-clockwise; edge i, opposite vertex i, runs from vertex i+1 to i+2.
    for (int i = 0; i < 3; ++i)
      if (cdt.is_constrained(Cdt::Edge(f, i))) p.boundary.push_back({t[(i + 1) % 3], t[(i + 2) % 3]});
  }
  return pieces;
}

// The piece as a fan of triangles (p, a, b) over its boundary edges (a, b) when it is
// star-shaped about p (every edge seen counter-clockwise: p in the kernel, e.g. a convex cell
// with a straight crack to a tip p, or p on the boundary of a convex piece); empty otherwise.
// Edges through p (crack faces ending at a tip, the boundary edge p lies on) give zero-area
// triangles, left out. Every triangle then has p as a vertex and can take the almost-polar rule.
// The side test is on the distance of p from each edge's line, c/|b − a|, against 1e-12 of the
// piece's size plus the rounding of p's coordinates: a centre from a projection onto an edge
// (near_fan) lies off it by ~1e-16·|p|, which a tolerance relative to |a − p|·|b − p| rejected
// when p was within ~1e-7 of a vertex (the growth plate of docs/results-growth.md, "Conditioning
// of the growth plate": a tip 1.4e-6 from a mesh node, whose near pieces lost their fans and got
// the polynomial rule, moving K_I by up to 6e-5 with moves of the tip by 1e-14).
std::vector<std::array<Vec2, 3>> fan_about(const Piece& piece, const Vec2& p) {
  std::vector<std::array<Vec2, 3>> fan;
  double size = 0.0;
  for (const auto& [a, b] : piece.boundary) size = std::max({size, (a - p).norm(), (b - p).norm()});
  const double off = 1e-12 * size + 8.0 * std::numeric_limits<double>::epsilon() * p.lpNorm<Eigen::Infinity>();
  double area = 0.0, slack = 0.0;  // slack: what the side tolerances allow the areas to be off by
  for (const auto& [a, b] : piece.boundary) {
    const double c = cross(a - p, b - p);
    const double tol = off * (b - a).norm();
    slack += tol;
    if (c < -tol) return {};
    if (c <= tol) continue;  // through p: no area (Σ areas below checks the cover)
    fan.push_back({p, a, b});
    area += 0.5 * c;
  }
  if (std::abs(area - piece.area) > 1e-12 * piece.area + slack) return {};
  return fan;
}

// The fan about the one tip that is a vertex of the piece (empty: none, several, or not
// star-shaped). The CDT's own triangles may leave some without the tip (the far half of a square
// with the tip at a corner), whose 1/r integrands a polynomial rule integrates to ~1e-4 only.
std::vector<std::array<Vec2, 3>> tip_fan(const Piece& piece, const std::vector<Vec2>& tips, Vec2& tip) {
  int found = 0;
  for (const Vec2& t : tips) {
    const bool vertex = std::any_of(piece.triangles.begin(), piece.triangles.end(), [&](const auto& tri) {
      return tri[0] == t || tri[1] == t || tri[2] == t;
    });
    if (vertex) tip = t, ++found;
  }
  return found == 1 ? fan_about(piece, tip) : std::vector<std::array<Vec2, 3>>{};
}

// For a piece near (not holding) a tip: the fan about the point of its boundary nearest the
// nearest tip, where the almost-polar rule clusters its points.
std::vector<std::array<Vec2, 3>> near_fan(const Piece& piece, const std::vector<Vec2>& tips, Vec2& centre) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& t : tips)
    for (const auto& [a, b] : piece.boundary) {
      const SegmentProjection q = project_to_segment(t, a, b);
      if (q.distance < best) best = q.distance, centre = q.t <= 0.0 ? a : q.t >= 1.0 ? b : q.point;
    }
  if (!std::isfinite(best)) return {};
  return fan_about(piece, centre);
}

struct Context {
  const CrackQuadratureOptions& options;
  const TriangleRule& rule;
  int radial = 0, angular = 0;
  CrackQuadratureReport& report;
};

enum class Mode { plain, tip, near };

// Appends the cells of the pieces of `region` (area fractions relative to `cell_area`). Mode tip:
// the region holds `tips`; near: it does not, but `near_tips` are close.
void integrate_region(const BgMultiPolygon& region, const std::vector<Segment>& segments,
                      const std::vector<Vec2>& tips, const std::vector<Vec2>& near_tips, double cell_area, int tag,
                      Mode mode, const Context& c, std::vector<QuadratureCell>& out) {
  const double threshold = c.options.min_piece_fraction * cell_area;
  for (const Piece& piece : split_region(region, segments, tips)) {
    if (piece.area < threshold || piece.area == 0.0) {
      ++c.report.dropped_pieces;
      c.report.dropped_area += piece.area;
      continue;
    }
    QuadratureCell cell;
    cell.region = tag;
    cell.bounds = Box{piece.triangles.front()[0], piece.triangles.front()[0]};
    Vec2 centre(0.0, 0.0);
    const std::vector<std::array<Vec2, 3>> fan = mode == Mode::tip    ? tip_fan(piece, tips, centre)
                                                 : mode == Mode::near ? near_fan(piece, near_tips, centre)
                                                                      : std::vector<std::array<Vec2, 3>>{};
    for (const auto& t : fan.empty() ? piece.triangles : fan) {
      const double area = triangle_area(t);
      if (area < threshold || area == 0.0) {
        ++c.report.dropped_triangles;
        c.report.dropped_area += area;
        continue;
      }
      for (const Vec2& v : t) cell.bounds.lo = cell.bounds.lo.cwiseMin(v), cell.bounds.hi = cell.bounds.hi.cwiseMax(v);
      int at_tip = fan.empty() ? -1 : 0;  // fans start at their centre
      if (mode == Mode::tip)
        for (int k = 0; k < 3 && at_tip < 0; ++k)
          if (std::find(tips.begin(), tips.end(), t[k]) != tips.end()) at_tip = k;
      if (at_tip >= 0)
        append_almost_polar_rule(t[at_tip], t[(at_tip + 1) % 3], t[(at_tip + 2) % 3], c.radial, c.angular, cell.points);
      else
        append_triangle_rule(c.rule, t, cell.points);
    }
    if (cell.points.empty()) continue;
    ++c.report.pieces;
    out.push_back(std::move(cell));
  }
}

// The graded alternative: quadrants of the region's box towards the tips, `level` more times.
void integrate_graded(const BgMultiPolygon& region, const Box& box, int level, const std::vector<Segment>& segments,
                      const std::vector<Vec2>& tips, double cell_area, int tag, const Context& c,
                      std::vector<QuadratureCell>& out) {
  const bool holds_tip = std::any_of(tips.begin(), tips.end(), [&](const Vec2& t) { return box.contains(t); });
  if (level == 0 || !holds_tip) {
    integrate_region(region, segments, tips, {}, cell_area, tag, Mode::plain, c, out);
    return;
  }
  const Vec2 mid = 0.5 * (box.lo + box.hi);
  for (const Box& quarter : {Box{box.lo, mid}, Box{Vec2(mid.x(), box.lo.y()), Vec2(box.hi.x(), mid.y())},
                             Box{Vec2(box.lo.x(), mid.y()), Vec2(mid.x(), box.hi.y())}, Box{mid, box.hi}}) {
    BgPolygon q;
    bg::convert(to_bg(quarter), q);
    BgMultiPolygon sub;
    for (const BgPolygon& p : region) {
      BgMultiPolygon part;
      intersect(q, p, part);
      sub.insert(sub.end(), part.begin(), part.end());
    }
    if (!sub.empty()) integrate_graded(sub, quarter, level - 1, segments, tips, cell_area, tag, c, out);
  }
}

}  // namespace

std::vector<Vec2> crack_tips(const Domain& domain, const std::vector<std::vector<Vec2>>& cracks) {
  const Box bb = domain.bounding_box();
  const double tol = 1e-12 * (bb.hi - bb.lo).norm();
  std::vector<Vec2> tips;
  for (const auto& crack : cracks) {
    if (crack.size() < 2) continue;
    for (const Vec2& end : {crack.front(), crack.back()}) {
      if (!domain.contains(end)) continue;
      double distance = std::numeric_limits<double>::infinity();
      for (const BoundarySegment& s : domain.segments())
        distance = std::min(distance, project_to_segment(end, s.a, s.b).distance);
      if (distance > tol) tips.push_back(end);
    }
  }
  return tips;
}

void append_almost_polar_rule(const Vec2& tip, const Vec2& a, const Vec2& b, int radial_points, int angular_points,
                              std::vector<QuadraturePoint>& out) {
  const GaussRule1D gs = gauss_legendre(radial_points), gv = gauss_legendre(angular_points);
  const Vec2 ea = a - tip, eb = b - tip;
  const double area = 0.5 * std::abs(cross(ea, eb));
  for (Index j = 0; j < gv.size(); ++j) {
    const double v = 0.5 * (gv.nodes[j] + 1.0);
    const Vec2 ray = (1.0 - v) * ea + v * eb;
    for (Index i = 0; i < gs.size(); ++i) {
      const double s = 0.5 * (gs.nodes[i] + 1.0);
      // (s, v) ∈ [0, 1]²: Gauss weights w/2 each; dx = 2|T|·u du dv with u = s², du = 2s ds.
      out.push_back({tip + (s * s) * ray, 4.0 * area * s * s * s * 0.25 * gs.weights[i] * gv.weights[j]});
    }
  }
}

std::vector<QuadratureCell> cut_cells_by_cracks(std::vector<QuadratureCell> cells, const Domain& domain,
                                                const std::vector<std::vector<Vec2>>& cracks,
                                                const std::vector<Vec2>& tips, const CrackQuadratureOptions& options,
                                                CrackQuadratureReport* report) {
  if (options.degree < 1 || options.degree > 30)
    throw InputError("integration.degree", "expected an integer 1..30, got " + std::to_string(options.degree));
  if (!(options.min_piece_fraction >= 0.0 && options.min_piece_fraction <= 1e-3))
    throw InputError("crack_quadrature.min_piece_fraction", "expected a number in [0, 1e-3]");
  if (!(options.near_tip_distance >= 0.0 && std::isfinite(options.near_tip_distance)))
    throw InputError("crack_quadrature.near_tip_distance", "expected a finite number >= 0");
  if (options.graded_levels < 0 || options.graded_levels > 30)
    throw InputError("crack_quadrature.graded_levels", "expected an integer 0..30");
  CrackQuadratureReport local;
  CrackQuadratureReport& r = report ? *report : local;
  r = {};
  // The default counts are not lowered, nor graded by the near-tip cells' distance: at degree 6,
  // 8 × 6, 8 × 4 or 6 × 6 points (1.7–2.7× fewer in the tip and near-tip cells, which hold only
  // 3–15 % of a problem's points and cost no measurable assembly time) raise the MLS energy
  // errors by 2–33 % and move K by up to 1e-4; near_tip_distance 0.5 (the limit of a grading that
  // gives the cells beyond half a diameter the plain rule) moves the antiplane K_III error from
  // 3.78e-3 to 4.15e-3 (docs/results-growth.md, "Where the points of a cracked problem are").
  Context c{options, triangle_rule(options.degree),
            options.tip_radial_points > 0 ? options.tip_radial_points : options.degree + 2,
            options.tip_angular_points > 0 ? options.tip_angular_points : std::max((options.degree + 2) / 2, 10), r};

  std::vector<Segment> segments;
  for (const auto& crack : cracks)
    for (size_t k = 0; k + 1 < crack.size(); ++k)
      if (crack[k] != crack[k + 1]) segments.push_back({crack[k], crack[k + 1]});

  std::vector<QuadratureCell> out;
  out.reserve(cells.size());
  std::vector<Segment> near;
  std::vector<Vec2> near_tips, close_tips;
  for (QuadratureCell& cell : cells) {
    // Candidates by boxes; the cell's own box is its outline's (the points' bounds may be smaller).
    const Box box = cell.outline.empty() ? cell.bounds : ring_box(cell.outline);
    const double diameter = (box.hi - box.lo).norm();
    const double tol = 1e-14 * diameter;
    near.clear();
    for (const Segment& s : segments)
      if (boxes_meet(Box{s.a.cwiseMin(s.b), s.a.cwiseMax(s.b)}, box)) near.push_back(s);
    near_tips.clear();
    close_tips.clear();
    const double reach = options.near_tip_distance * diameter;
    for (const Vec2& t : tips) {
      const Vec2 gap = (box.lo - t).cwiseMax(t - box.hi).cwiseMax(0.0);
      if (gap.lpNorm<Eigen::Infinity>() <= tol) near_tips.push_back(t);
      else if (gap.norm() < reach) close_tips.push_back(t);
    }
    if (near.empty() && near_tips.empty() && close_tips.empty()) {
      out.push_back(std::move(cell));
      continue;
    }
    if (cell.outline.empty())
      throw NumericalError("cut_cells_by_cracks: a cell near a crack has no outline to cut (it was cut already or "
                           "is not a polygon)");
    check_convex(cell.outline, diameter);
    bool cut = false;
    for (const Segment& s : near) cut = cut || crosses_interior(s, cell.outline, tol);
    std::vector<Vec2> cell_tips;
    for (const Vec2& t : near_tips)
      if (in_closed_polygon(t, cell.outline, tol)) cell_tips.push_back(t);
    if (cell_tips.empty() && options.near_tip_distance > 0.0 && options.tip_rule == CrackTipRule::almost_polar) {
      // The outline's distance to the tips beyond the box test above.
      std::erase_if(close_tips, [&](const Vec2& t) {
        double d = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < cell.outline.size(); ++i)
          d = std::min(d, project_to_segment(t, cell.outline[i], cell.outline[(i + 1) % cell.outline.size()]).distance);
        return !(d < reach);
      });
      for (const Vec2& t : near_tips)
        if (!in_closed_polygon(t, cell.outline, tol)) close_tips.push_back(t);
    } else {
      close_tips.clear();
    }
    if (!cut && cell_tips.empty() && close_tips.empty()) {
      out.push_back(std::move(cell));
      continue;
    }
    if (cut || !cell_tips.empty()) ++r.cut_cells;
    if (!cell_tips.empty()) ++r.tip_cells;
    if (cell_tips.empty() && !close_tips.empty()) ++r.near_tip_cells;

    // The region: the outline, or its part in Ω where the cell's weights say it is clipped.
    const BgPolygon outline = to_polygon(cell.outline);
    const double outline_area = bg::area(outline);
    double weight = 0.0;
    for (const QuadraturePoint& q : cell.points) weight += q.weight;
    BgMultiPolygon region;
    if (std::abs(weight - outline_area) <= 1e-12 * outline_area) {
      region.push_back(outline);
    } else {
      intersect(outline, domain.geometry().polygon, region);
    }
    const double area = bg::area(region);
    if (!(area > 0.0)) continue;
    const size_t first = out.size();
    if (!cell_tips.empty() && options.tip_rule == CrackTipRule::graded) {
      integrate_graded(region, box, options.graded_levels, near, cell_tips, area, cell.region, c, out);
    } else if (!cell_tips.empty()) {
      integrate_region(region, near, cell_tips, {}, area, cell.region, Mode::tip, c, out);
    } else {
      const Mode mode = close_tips.empty() ? Mode::plain : Mode::near;
      integrate_region(region, near, {}, close_tips, area, cell.region, mode, c, out);
    }
    Index& points = !cell_tips.empty() ? r.tip_points : !close_tips.empty() ? r.near_tip_points : r.cut_points;
    for (size_t k = first; k < out.size(); ++k) points += static_cast<Index>(out[k].points.size());
  }
  return out;
}

}  // namespace pum
