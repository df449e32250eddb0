#pragma once
// Integration points: a position and a weight (area or length measure already included).
#include <vector>

#include "core/types.hpp"

namespace pum {

struct QuadraturePoint {
  Vec2 x;
  double weight = 0.0;
};

/// A point on the boundary: weight is a length measure, normal the outward unit normal,
/// segment the index of the boundary segment it lies on (Domain::segments()).
struct BoundaryQuadraturePoint {
  Vec2 x;
  double weight = 0.0;
  Vec2 normal;
  Index segment = 0;
};

/// The points of one integration cell (a background cell, its clipped part, or a mesh element),
/// kept together so that neighbour searches and PU evaluations can be reused cell-wise.
struct QuadratureCell {
  Box bounds;  ///< contains every point (the assembly loop asks the PU for candidates in it)
  std::vector<QuadraturePoint> points;
  int region = 0;  ///< a tag integrands see (IntegrationPoint::region), e.g. a material
  /// The convex polygon (counter-clockwise, open ring) whose part inside Ω the points integrate:
  /// the background box, the mesh element. Cracks re-cut cells from it
  /// (quadrature/crack_quadrature.hpp). Empty: not a polygon (pieces already cut, SCNI fans).
  std::vector<Vec2> outline;
};

}  // namespace pum

namespace pum {

/// How the domain terms are integrated.
///  - background_cells: the Gauss rules of background_cell_quadrature() (quadrature/cell_quadrature.hpp);
///  - stabilized_nodal: stabilized conforming nodal integration (SCNI, assembly/smoothed_integration.hpp)
///    on the Voronoi cells of the nodes (split into their fans' triangles), for natural-neighbour
///    PUs: the stiffness from smoothed gradients with ⌈(boundary_degree+1)/2⌉ Gauss points per
///    edge, the load with the
///    triangle rule of `degree` on each cell's fan; the background cells still size the
///    boundary rules and (two degrees higher) the error norms.
enum class IntegrationScheme { background_cells, stabilized_nodal };

/// How cells holding a crack tip are integrated (quadrature/crack_quadrature.hpp, measured in
/// docs/results-cracks.md).
///  - almost_polar: the triangles of the cut cell that have the tip as a vertex get the collapsed
///    ("almost polar") rule of append_almost_polar_rule, the others triangle_rule(degree);
///  - graded: the cell is split into quadrants towards the tip `graded_levels` times (the
///    quadtree of IntegrationOptions::singular_levels), each leaf cut and integrated with
///    triangle_rule(degree).
enum class CrackTipRule { almost_polar, graded };

/// Background-cell integration (§6.2): cells_x × cells_y cells over the domain's bounding box,
/// a Gauss rule exact for polynomials of degree `degree` on each cell (tensor Gauss–Legendre on
/// whole cells, symmetric triangle rules on the sub-triangles of cut cells), and
/// `boundary_degree` for the 1D Gauss rules on boundary segments, each segment split in
/// `boundary_subdivisions` pieces per background cell it crosses (at least 1).
struct IntegrationOptions {
  Index cells_x = 0;  ///< 0: sized to the PU by the caller
  Index cells_y = 0;
  int degree = 0;     ///< 0: chosen from the PU by the caller
  int boundary_degree = 0;
  Index boundary_subdivisions = 1;  ///< pieces per part of a segment inside one background cell
  IntegrationScheme scheme = IntegrationScheme::background_cells;
  /// Point singularities (re-entrant corners, crack tips) the rule is graded towards: every
  /// background cell whose closed box contains one is split into four, and the quarter(s)
  /// containing the point again, `singular_levels` times (a geometric quadtree, the usual
  /// "tip rule"): the innermost cells have size h·2^−levels, so the quadrature error of
  /// integrands like |∇r^λ|² ~ r^{2λ−2} stays below the discretisation error.
  std::vector<Vec2> singular_points;
  int singular_levels = 0;
  /// Points on ∂Ω where the boundary rules must cut the segments, besides the grid lines: the
  /// boundary nodes of an unstructured FE mesh, where the hats' traces kink (without the cuts a
  /// Gauss rule straddles a kink and the Neumann/Nitsche terms lose the patch test). Filled in by
  /// the problem builder from the PU's mesh, not a problem-file key.
  std::vector<Vec2> boundary_breakpoints;
  /// Cells cut by cracks (quadrature/crack_quadrature.hpp, used only with cracks): the rule of
  /// the tip cells and the cut-fraction threshold (CrackQuadratureOptions::min_piece_fraction).
  CrackTipRule crack_tip_rule = CrackTipRule::almost_polar;
  double crack_min_fraction = 1e-12;
  /// The almost-polar rule's counts (CrackQuadratureOptions::tip_radial_points,
  /// tip_angular_points; 0: derived from the degree) and near_tip_distance.
  int crack_tip_radial_points = 0;
  int crack_tip_angular_points = 0;
  double crack_near_tip_distance = 1.0;
};

}  // namespace pum
