#include "geometry/mesh_generation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "core/errors.hpp"
#include "geometry/crack.hpp"
#include "geometry/polygon.hpp"

namespace pum {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Point = Cdt::Point;
using SizeCriteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;

/// Distance from x to the closed triangle abc (0 inside).
double distance_to_triangle(const Vec2& x, const Vec2& a, const Vec2& b, const Vec2& c) {
  const auto side = [&](const Vec2& p, const Vec2& q) {
    return (q.x() - p.x()) * (x.y() - p.y()) - (q.y() - p.y()) * (x.x() - p.x());
  };
  const double s0 = side(a, b), s1 = side(b, c), s2 = side(c, a);
  if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return 0.0;
  return std::min({project_to_segment(x, a, b).distance, project_to_segment(x, b, c).distance,
                   project_to_segment(x, c, a).distance});
}

/// Distance from the segment pq to the closed triangle abc: 0 where they meet, else the least
/// vertex-to-segment distance (two disjoint convex polygons are closest at a vertex of one).
double segment_triangle_distance(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b, const Vec2& c) {
  const double dp = distance_to_triangle(p, a, b, c);
  if (dp == 0.0) return 0.0;
  if (segments_intersect(p, q, a, b) || segments_intersect(p, q, b, c) || segments_intersect(p, q, c, a)) return 0.0;
  return std::min({dp, distance_to_triangle(q, a, b, c), project_to_segment(a, p, q).distance,
                   project_to_segment(b, p, q).distance, project_to_segment(c, p, q).distance});
}

/// Distance from refinement r (point or polyline) to the closed triangle v.
double refinement_triangle_distance(const LocalRefinement& r, const Vec2* v) {
  if (r.polyline.empty()) return distance_to_triangle(r.point, v[0], v[1], v[2]);
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < r.polyline.size() && d > 0.0; ++k)
    d = std::min(d, segment_triangle_distance(r.polyline[k], r.polyline[k + 1], v[0], v[1], v[2]));
  return d;
}

/// CGAL's size criteria with the size bound of each face from the local size field: the mesher
/// only asks Is_bad for a face's quality, so the field enters there (Quality::size() is the
/// squared longest edge over the squared local bound, > 1: imperatively bad).
class GradedSizeCriteria : public SizeCriteria {
 public:
  GradedSizeCriteria(double aspect_bound, const MeshGenerationOptions& options)
      // The angle criteria are a virtual base: this most-derived class constructs them.
      : CGAL::Delaunay_mesh_criteria_2<Cdt>(aspect_bound), SizeCriteria(aspect_bound, options.size),
        options_(&options) {}

  class Is_bad : public SizeCriteria::Is_bad {
   public:
    Is_bad(double aspect_bound, const MeshGenerationOptions& options, const K& traits)
        : SizeCriteria::Is_bad(aspect_bound, options.size, traits), options_(&options) {}
    using SizeCriteria::Is_bad::operator();

    CGAL::Mesh_2::Face_badness operator()(const Cdt::Face_handle& fh, Quality& q) const {
      Vec2 v[3];
      for (int k = 0; k < 3; ++k) v[k] = Vec2(fh->vertex(k)->point().x(), fh->vertex(k)->point().y());
      double h = options_->size;
      for (const LocalRefinement& r : options_->refine_near) {
        const double d = refinement_triangle_distance(r, v);
        h = std::min(h, refinement_size(r, options_->size, d));
      }
      double sq[3] = {(v[1] - v[2]).squaredNorm(), (v[2] - v[0]).squaredNorm(), (v[0] - v[1]).squaredNorm()};
      std::sort(sq, sq + 3);
      q.second = sq[2] / (h * h);
      if (q.size() > 1) {
        q.first = 1;
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      const double twice_area = (v[1] - v[0]).x() * (v[2] - v[0]).y() - (v[1] - v[0]).y() * (v[2] - v[0]).x();
      q.first = twice_area * twice_area / (sq[2] * sq[1]);  // sin² of the smallest angle
      return q.sine() < this->B ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

   private:
    const MeshGenerationOptions* options_;
  };

  Is_bad is_bad_object() const { return Is_bad(this->bound(), *options_, this->traits); }

 private:
  const MeshGenerationOptions* options_;
};

}  // namespace

double refinement_size(const LocalRefinement& r, double global_size, double distance) {
  return r.size + (global_size - r.size) * std::max(0.0, distance - r.inner_radius) / (r.radius - r.inner_radius);
}

double refinement_distance(const LocalRefinement& r, const Vec2& x) {
  if (r.polyline.empty()) return (x - r.point).norm();
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < r.polyline.size(); ++k)
    d = std::min(d, project_to_segment(x, r.polyline[k], r.polyline[k + 1]).distance);
  return d;
}

double local_mesh_size(const MeshGenerationOptions& options, const Vec2& x) {
  double h = options.size;
  for (const LocalRefinement& r : options.refine_near) h = std::min(h, refinement_size(r, options.size, refinement_distance(r, x)));
  return h;
}

double estimated_triangle_count(const MeshGenerationOptions& options, const Domain& domain) {
  // CGAL's meshes average ≈ 0.18 h² per triangle for a size bound h (measured on the L-shape,
  // h = 0.2 .. 0.025, angle bounds 20° .. 33.8°: 0.17 .. 0.20): its edges stay below the bound.
  constexpr double per_triangle = 0.18;
  const double big = options.size;
  double count = domain.area() / (per_triangle * big * big);
  double slope = 0.0, smallest = big;
  for (const LocalRefinement& r : options.refine_near) {
    slope = std::max(slope, (big - r.size) / (r.radius - r.inner_radius));
    smallest = std::min(smallest, r.size);
  }
  if (!(slope > 0.0)) return count;
  // Quadtree over the bounding box (cells as centre and half side); what a refined cell adds over
  // the global size's 1/big² is (1/h_low² − 1/big²)·area.
  const Box box = domain.bounding_box();
  const double half = 0.5 * std::max(box.width(), box.height());
  std::vector<std::pair<Vec2, double>> cells{{Vec2(box.lo.x() + half, box.lo.y() + half), half}};
  while (!cells.empty()) {
    const auto [centre, a] = cells.back();
    cells.pop_back();
    const double rho = a * std::numbers::sqrt2, h = local_mesh_size(options, centre);
    if (h - slope * rho >= big) continue;  // no refinement reaches into the cell
    if (!domain.contains(centre)) {
      double to_boundary = std::numeric_limits<double>::infinity();
      for (const BoundarySegment& g : domain.segments())
        to_boundary = std::min(to_boundary, project_to_segment(centre, g.a, g.b).distance);
      if (to_boundary > rho) continue;  // the cell lies outside the domain
    }
    if (slope * rho <= 0.125 * h || a <= 0.125 * smallest) {
      const double low = std::max(h - slope * rho, smallest);
      count += 4.0 * a * a * (1.0 / (low * low) - 1.0 / (big * big)) / per_triangle;
      if (count > 10.0 * max_mesh_triangles) return count;
      continue;
    }
    for (const double dx : {-0.5, 0.5})
      for (const double dy : {-0.5, 0.5}) cells.emplace_back(centre + Vec2(dx * a, dy * a), 0.5 * a);
  }
  return count;
}

void validate_mesh_options(const MeshGenerationOptions& o, const Domain& domain) {
  if (!(o.size > 0.0) || !std::isfinite(o.size))
    throw InputError("size", "expected a positive finite element size (the longest edge), got " + std::to_string(o.size));
  if (!(o.min_angle_degrees > 0.0 && o.min_angle_degrees <= max_mesh_angle_degrees))
    throw InputError("min_angle", "expected an angle bound in (0, 33.8] degrees (CGAL's mesher may not terminate "
                                  "above 33.8), got " + std::to_string(o.min_angle_degrees));
  for (std::size_t k = 0; k < o.refine_near.size(); ++k) {
    const LocalRefinement& r = o.refine_near[k];
    const std::string at = "refine_near." + std::to_string(k) + ".";
    const auto in_domain = [&](const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && domain.contains(p); };
    if (r.polyline.empty() && !in_domain(r.point)) throw InputError(at + "point", "expected a point of the closed domain");
    if (r.polyline.size() == 1)
      throw InputError(at + "polyline", "expected >= 2 points [[x, y], ...], got 1");
    for (std::size_t j = 0; j < r.polyline.size(); ++j) {
      const std::string vertex = at + "polyline." + std::to_string(j);
      if (!in_domain(r.polyline[j])) throw InputError(vertex, "expected a point of the closed domain");
      if (j > 0 && r.polyline[j] == r.polyline[j - 1]) throw InputError(vertex, "repeats the previous point (a zero-length segment)");
    }
    if (!(r.size > 0.0 && r.size <= o.size))
      throw InputError(at + "size", "expected 0 < size <= the global size " + std::to_string(o.size) + ", got " +
                                        std::to_string(r.size));
    if (!(r.radius > 0.0) || !std::isfinite(r.radius))
      throw InputError(at + "radius", "expected a positive finite radius, got " + std::to_string(r.radius));
    if (!(r.inner_radius >= 0.0 && r.inner_radius < r.radius))
      throw InputError(at + "inner_radius", "expected 0 <= inner_radius < radius = " + std::to_string(r.radius) +
                                                ", got " + std::to_string(r.inner_radius));
  }
  const double n = estimated_triangle_count(o, domain);
  if (!(n <= max_mesh_triangles))
    throw InputError("size", "the mesh would have about " + std::to_string(static_cast<long long>(n)) +
                                 " triangles, more than the limit of 10^6: choose larger sizes");
}

void check_rings_apart(const Domain& domain) {
  const Box box = domain.bounding_box();
  const double tolerance = 1e-12 * std::hypot(box.width(), box.height());
  const auto& rings = domain.rings();
  const auto name = [](std::size_t r) { return r == 0 ? std::string("the outer ring") : "hole " + std::to_string(r - 1); };
  // A valid polygon's rings do not cross, so they touch only where a vertex of one meets the other.
  for (std::size_t r = 0; r < rings.size(); ++r)
    for (std::size_t o = 0; o < rings.size(); ++o) {
      if (o == r) continue;
      for (const Vec2& v : rings[r])
        for (std::size_t k = 0; k < rings[o].size(); ++k)
          if (project_to_segment(v, rings[o][k], rings[o][(k + 1) % rings[o].size()]).distance <= tolerance)
            throw InputError("domain", name(r) + " touches " + name(o) + " at (" + std::to_string(v.x()) + ", " +
                                           std::to_string(v.y()) +
                                           "): the mesh generator (pu.mesh \"generated\") needs rings that do not touch");
    }
}

TriangleMesh generate_mesh(const Domain& domain, const MeshGenerationOptions& options) {
  validate_mesh_options(options, domain);
  check_rings_apart(domain);
  Cdt cdt;
  std::vector<std::vector<Cdt::Vertex_handle>> rings;
  for (const auto& ring : domain.rings()) {
    auto& handles = rings.emplace_back();
    for (const Vec2& p : ring) handles.push_back(cdt.insert(Point(p.x(), p.y())));
    for (std::size_t k = 0; k < handles.size(); ++k) cdt.insert_constraint(handles[k], handles[(k + 1) % handles.size()]);
  }
  // One seed per hole: the centroid of the triangle on the hole's side of its first edge (no
  // triangle crosses a constraint, so that triangle lies in the hole).
  std::vector<Point> seeds;
  for (std::size_t h = 1; h < rings.size(); ++h) {
    const bool ccw = signed_area(domain.rings()[h]) > 0.0;
    Cdt::Face_handle f;
    int i = 0;
    if (!cdt.is_edge(rings[h][0], rings[h][1], f, i))
      throw MeshError("mesh", "hole " + std::to_string(h - 1) + ": its first edge is not in the triangulation", -1);
    const auto turn = CGAL::orientation(rings[h][0]->point(), rings[h][1]->point(), f->vertex(i)->point());
    if ((turn == CGAL::LEFT_TURN) != ccw) f = f->neighbor(i);
    seeds.push_back(CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
  }
  for (const LocalRefinement& r : options.refine_near)
    if (r.polyline.empty()) cdt.insert(Point(r.point.x(), r.point.y()));
  const double sine = std::sin(options.min_angle_degrees * std::numbers::pi / 180.0);
  // mark = false: the seeds' components (the holes) are not meshed; neither is the unbounded one.
  CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), GradedSizeCriteria(sine * sine, options), false);

  std::vector<std::array<Cdt::Vertex_handle, 3>> faces;
  std::map<Point, Index> number;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    faces.push_back({f->vertex(0), f->vertex(1), f->vertex(2)});
    for (int k = 0; k < 3; ++k) number.emplace(f->vertex(k)->point(), 0);
  }
  std::vector<Vec2> nodes;
  nodes.reserve(number.size());
  for (auto& [p, index] : number) {  // lexicographic (x, y): independent of CGAL's storage order
    index = static_cast<Index>(nodes.size());
    nodes.emplace_back(p.x(), p.y());
  }
  std::vector<std::array<Index, 3>> triangles;
  triangles.reserve(faces.size());
  for (const auto& f : faces) {
    std::array<Index, 3> t{number.at(f[0]->point()), number.at(f[1]->point()), number.at(f[2]->point())};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());  // CGAL's faces are counter-clockwise
    triangles.push_back(t);
  }
  std::sort(triangles.begin(), triangles.end());
  return TriangleMesh(std::move(nodes), std::move(triangles), "mesh");
}

}  // namespace pum
