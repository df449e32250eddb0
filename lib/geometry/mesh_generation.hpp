#pragma once
// Triangle meshes of a polygonal domain (outer ring and holes) by CGAL's 2D Delaunay mesher
// (https://doc.cgal.org/5.5/Mesh_2/): a constrained Delaunay triangulation of the rings, refined
// with Ruppert/Shewchuk insertion until every triangle meets an angle bound and a size bound.
// The size bound may shrink towards given points (crack tips, re-entrant corners): graded
// meshes for singular solutions. CGAL stays inside mesh_generation.cpp.
#include <vector>

#include "core/types.hpp"
#include "geometry/domain.hpp"
#include "geometry/triangle_mesh.hpp"

namespace pum {

/// A smaller element size near `point`, or near `polyline` when that is not empty: the size bound
/// is `size` within distance `inner_radius` of the point (the polyline) and grows linearly with
/// the distance to the global size at distance `radius` (lengths in the domain's unit;
/// 0 ≤ inner_radius < radius). inner_radius = 0 grades from the point itself; inner_radius > 0
/// keeps a disc (a band) of uniform fine elements (e.g. under the rings of an interaction
/// integral) that is left quickly outside it. A polyline gives a band of size `size` along a
/// whole crack path (growth: the expected path), which points a spacing apart give only at the
/// points.
struct LocalRefinement {
  Vec2 point{0.0, 0.0};
  double size = 0.0;
  double radius = 0.0;
  double inner_radius = 0.0;
  /// ≥ 2 vertices, consecutive ones distinct; empty: refine about `point`.
  std::vector<Vec2> polyline{};
};

/// Distance from x to the refinement's point or polyline.
double refinement_distance(const LocalRefinement& r, const Vec2& x);

/// The largest angle bound for which CGAL's mesher terminates in practice (its documentation:
/// 20.7° is guaranteed, up to 33.8° is observed to work).
inline constexpr double max_mesh_angle_degrees = 33.8;
/// The largest mesh generate_mesh() accepts, by estimated_triangle_count().
inline constexpr double max_mesh_triangles = 1e6;

struct MeshGenerationOptions {
  /// Bound on the longest edge of every triangle (CGAL's size criterion), > 0.
  double size = 0.1;
  /// Bound on the smallest angle of every triangle, degrees, in (0, max_mesh_angle_degrees].
  /// Constrained boundary corners sharper than it keep their angle.
  double min_angle_degrees = 25.0;
  /// Each point (not a polyline's vertices) is also inserted as a mesh vertex (a crack tip
  /// becomes a node).
  std::vector<LocalRefinement> refine_near;
};

/// The size bound at distance d from a refinement's point or polyline: s + (S − s)·max(0, d − r0)/(R − r0)
/// (s, r0, R its size, inner_radius and radius, S the global size).
double refinement_size(const LocalRefinement& refinement, double global_size, double distance);

/// The size bound at x: min(size, min_k refinement_size(refine_near[k], size, d_k(x))), d_k the
/// distance to refinement k's point or polyline.
double local_mesh_size(const MeshGenerationOptions& options, const Vec2& x);

/// The number of triangles a mesh of `options` will have, roughly: ∫ 1/(0.18 h(x)²) over the
/// domain with h = local_mesh_size() (0.18 h² is CGAL's average triangle area, measured). The
/// refined part is integrated over the union of the refinements (overlapping discs and bands
/// count once) on a quadtree of the bounding box: a cell of half-diagonal ρ is split until
/// L·ρ ≤ h(centre)/8 (L = the largest grading slope (size − s_k)/(r_k − r0_k), so h varies by at
/// most ±1/8 over the cell) or its side is below a quarter of the smallest refinement size, and
/// then counts its area with 1/h² at the lower bound max(h(centre) − L·ρ, smallest size). An upper
/// bound on the integral, by at most (9/7)² ≈ 1.65 in the accepted cells, more in the smallest
/// ones and in cells that stick out of the domain (only cells farther than ρ from it are dropped).
/// Returns early once the count passes 10·max_mesh_triangles.
double estimated_triangle_count(const MeshGenerationOptions& options, const Domain& domain);

/// Checks options against a domain; InputError with a path relative to the options object:
/// "size" (> 0, finite), "min_angle" (in (0, 33.8]), "refine_near.K.point" (in the closed
/// domain), "refine_near.K.polyline" (≥ 2 vertices when given), "refine_near.K.polyline.J" (in
/// the closed domain, not a repeat of vertex J − 1), "refine_near.K.size" (0 < size ≤
/// options.size), "refine_near.K.radius" (> 0, finite), "refine_near.K.inner_radius"
/// (0 ≤ inner_radius < radius),
/// "size" again when estimated_triangle_count() exceeds max_mesh_triangles (the message gives it).
void validate_mesh_options(const MeshGenerationOptions& options, const Domain& domain);

/// InputError("domain") when two rings of the domain touch (a vertex of one within 1e-12 of the
/// domain's diameter from the other): valid for the domain, but CGAL's mesher crashes on such
/// input (a hole corner on the outer ring, found by the fuzzer). generate_mesh() calls it.
void check_rings_apart(const Domain& domain);

/// The mesh: validates the options (as above), inserts every ring as constraints and every
/// refinement point as a vertex, marks the holes with one seed each and refines with the angle
/// bound (CGAL's B = sin²(min angle)) and the local size bound evaluated at the point of each
/// triangle nearest the refinement points (so a triangle containing point k has its longest edge
/// ≤ refine_near[k].size). Deterministic: nodes are numbered in lexicographic (x, y) order,
/// triangles counter-clockwise from their smallest vertex, sorted. Throws MeshError should CGAL's
/// output not be a valid mesh (never seen).
TriangleMesh generate_mesh(const Domain& domain, const MeshGenerationOptions& options);

}  // namespace pum
