#pragma once
// Integration over cells that cracks cut (issue 11): every integration cell a crack polyline
// crosses is replaced by the triangulated pieces on each side of it, so that integrands which
// jump across the crack (the Heaviside enrichment H(φ) − H(φ(x_i)), the branch function
// √r·sin(θ/2)) are smooth on every triangle; cells that hold a crack tip get a rule for the
// r^{−1/2} gradients there. Depends only on the crack polylines and the tips, not on any crack
// class, so it serves every PU (background cells, FE elements).
#include <vector>

#include "geometry/domain.hpp"
#include "quadrature/quadrature_point.hpp"

namespace pum {

/// The rules of cut cells; the tip rule is CrackTipRule (quadrature/quadrature_point.hpp).
struct CrackQuadratureOptions {
  /// Degree of triangle_rule on the sub-triangles (1..30, InputError "integration.degree").
  int degree = 0;
  CrackTipRule tip_rule = CrackTipRule::almost_polar;
  /// almost_polar: Gauss points in the radial and angular directions of each tip triangle.
  /// 0: radial degree + 2 (exact for polynomials of `degree`, and for r^{−1}·g(θ) and
  /// r^{−1/2}·p(x) in the radial direction), angular max(⌈(degree + 1)/2⌉, 10): the angular
  /// error of the branch-function integrands falls ~2.5 digits per 4 points, ~1e-6 at 10
  /// (docs/results-cracks.md).
  int tip_radial_points = 0;
  int tip_angular_points = 0;
  /// almost_polar: cells that do not hold a tip but whose outline comes closer to one than
  /// near_tip_distance × their diameter are triangulated as a fan about the point of their
  /// boundary nearest the tip, with the almost-polar rule collapsed there (its points cluster
  /// where the r^{−1} integrands are largest); 0: they keep their rule. Must be ≥ 0.
  double near_tip_distance = 1.0;
  /// graded: quadtree levels towards the tip (0..30).
  int graded_levels = 6;
  /// Cut-fraction threshold: a piece on one side of a crack (a connected part of a cell between
  /// crack segments), or a single sub-triangle, whose area is below min_piece_fraction × the
  /// area of its cell is dropped and counted (CrackQuadratureReport). Such slivers arise where a
  /// crack passes within ~1e-12 of a cell edge or vertex; their points would lie within rounding
  /// of the crack (|φ| ~ 1e-16·|x|), where the side of a point is not decided by its coordinates.
  /// The area lost is ≤ min_piece_fraction × the cut cells' area. Must be in [0, 1e-3]
  /// (InputError "crack_quadrature.<field>" for this and the other fields out of range).
  double min_piece_fraction = 1e-12;
};

/// What cutting did; `dropped_*` say what the threshold removed.
struct CrackQuadratureReport {
  Index cut_cells = 0;          ///< input cells replaced by their pieces
  Index tip_cells = 0;          ///< of these, cells holding a tip (closed cell)
  Index near_tip_cells = 0;     ///< cells near a tip re-integrated (CrackQuadratureOptions::near_tip_distance)
  Index pieces = 0;             ///< cells produced (sides of cut cells, graded leaves)
  /// Quadrature points of the pieces of the tip cells (either tip rule), of the near-tip cells
  /// (cut by a crack or not) and of the other cut cells: what the crack rules cost
  /// (docs/results-growth.md, "Where the points of a cracked problem are").
  Index tip_points = 0;
  Index near_tip_points = 0;
  Index cut_points = 0;
  Index dropped_pieces = 0;     ///< sides below the threshold
  Index dropped_triangles = 0;  ///< sub-triangles below the threshold inside kept pieces
  double dropped_area = 0.0;    ///< Σ area of what was dropped
};

/// The crack ends strictly inside Ω (distance to ∂Ω above 1e-12 × the diagonal of the domain's
/// bounding box): the crack tips. Ends on ∂Ω start edge cracks and are not tips.
std::vector<Vec2> crack_tips(const Domain& domain, const std::vector<std::vector<Vec2>>& cracks);

/// The cells with every cell a crack cuts replaced by its pieces. A cell is cut when a crack
/// segment passes through its outline's interior, or a tip lies in its closed outline (a tip on
/// a cell edge or node makes every cell around it a tip cell); a crack within 1e-14 × the cell's
/// diameter of an edge runs along it and cuts nothing there. Its region, outline ∩ Ω (just the
/// outline when the cell's weights sum to the outline's area), is triangulated by CGAL's
/// constrained Delaunay triangulation with its boundary and the crack segments (each to its tip)
/// as constrained edges, so no triangle crosses a crack and every point lies strictly inside a
/// triangle, off the crack. The triangles are grouped into the connected pieces between crack
/// segments; each piece becomes one cell with the parent's region tag, its bounding box as bounds
/// and an empty outline (it is cut already). Tip cells follow options.tip_rule: almost_polar
/// fans a piece that is star-shaped about its one tip (every triangle has the tip as a vertex),
/// else keeps the CDT's triangles and gives the almost-polar rule to those at the tip. Cells
/// within near_tip_distance × their diameter of a tip are re-integrated too (almost_polar only).
/// Cells with no crack or tip near them are returned unchanged (moved from `cells`; order kept;
/// a cut cell's pieces take its place).
/// Every polynomial of degree ≤ degree is integrated exactly on each side of each crack.
/// Cells to cut must have a convex outline (QuadratureCell::outline; all cell producers set one),
/// else NumericalError. `cracks`: polylines of ≥ 2 points; `tips`: their ends inside Ω
/// (crack_tips()).
std::vector<QuadratureCell> cut_cells_by_cracks(std::vector<QuadratureCell> cells, const Domain& domain,
                                                const std::vector<std::vector<Vec2>>& cracks,
                                                const std::vector<Vec2>& tips, const CrackQuadratureOptions& options,
                                                CrackQuadratureReport* report = nullptr);

/// The almost-polar rule on the triangle (tip, a, b) collapsed at `tip` (a Duffy-type rule,
/// cf. Laborde et al. 2005, IJNME 64): x = tip + s²·((1 − v)(a − tip) + v(b − tip)) on
/// (s, v) ∈ [0, 1]² with radial × angular Gauss–Legendre points, weight 4·|T|·s³·w_s·w_v.
/// The quadratic radial map puts two powers of s into the Jacobian, so r^{−1} (|∇√r·sin(θ/2)|²)
/// and r^{−1/2} (PU function × enrichment gradient) become polynomials in s. Exact for
/// polynomials of degree ≤ min(radial − 2, 2·angular − 1).
void append_almost_polar_rule(const Vec2& tip, const Vec2& a, const Vec2& b, int radial_points, int angular_points,
                              std::vector<QuadraturePoint>& out);

}  // namespace pum
