#pragma once
// Integration cells for the Galerkin integrals (Fries & Matthies 2004, §6.2.2): background cells
// over a polygonal domain, clipped where the boundary cuts them, and mesh elements as cells.
#include <array>
#include <vector>

#include "geometry/domain.hpp"
#include "quadrature/quadrature_point.hpp"

namespace pum {

/// Throws InputError("integration.cells_x" / "integration.cells_y" / "integration.degree" /
/// "integration.boundary_degree" / "integration.boundary_subdivisions") unless cells ≥ 1,
/// degree in 1..30, boundary_degree in 0..30 (0: same as degree) and boundary_subdivisions ≥ 1.
void validate_integration_options(const IntegrationOptions& options);

/// Background-cell quadrature (§6.2.2, "integration with cell structure"): cells_x × cells_y
/// equal cells over domain.bounding_box(), row-major (cell (i, j) before (i+1, j)).
///  - cells outside Ω are dropped;
///  - cells inside Ω get the tensor Gauss–Legendre rule with ⌈(degree+1)/2⌉² points;
///  - cells touched by ∂Ω are classified by the exact area of cell ∩ Ω (Sutherland–Hodgman
///    clipping of every ring): empty ones are dropped, whole ones (boundary along cell edges)
///    get the tensor rule;
///  - cells cut by ∂Ω are clipped (Boost.Geometry intersection, without Boost 1.74's integer
///    rescaling); pieces with holes are split through each hole until simple, the simple pieces
///    ear-clipped, and every triangle gets triangle_rule(degree). Weights are positive and points
///    inside Ω. Should Boost's result disagree with the exact clipped area (a degenerate overlay),
///    that cell falls back to signed fans over the clipped rings: still exact, but with negative
///    weights and points outside Ω (never seen on the grids in the tests).
/// Every polynomial of degree ≤ degree is integrated exactly over Ω (to rounding).
/// Each cell's `bounds` is the bounding box of its part of Ω, its `outline` the whole box
/// (graded cells included). Options are validated first.
std::vector<QuadratureCell> background_cell_quadrature(const Domain& domain,
                                                       const IntegrationOptions& options);

/// One cell per triangle (vertices in either order, lengths in the domain's unit) with
/// triangle_rule(degree) (1 ≤ degree ≤ 30, else InputError("integration.degree")); `outline`
/// the triangle, counter-clockwise.
std::vector<QuadratureCell> triangle_quadrature(const std::vector<std::array<Vec2, 3>>& triangles,
                                                int degree);

/// One cell per convex quadrilateral (vertices v0..v3 around the element, either orientation),
/// mapped bilinearly from [−1, 1]² with |det J| and ⌈(degree+2)/2⌉² Gauss points, so that every
/// polynomial of degree ≤ degree in x, y is integrated exactly (the map and det J add one degree
/// per direction). A non-convex or degenerate element throws InputError("quadrilaterals[K]").
/// `outline`: the element, counter-clockwise.
std::vector<QuadratureCell> quadrilateral_quadrature(
    const std::vector<std::array<Vec2, 4>>& quadrilaterals, int degree);

/// Σ of all weights (the measure of the integrated region; compensated summation) and the number
/// of points.
double total_weight(const std::vector<QuadratureCell>& cells);
Index total_points(const std::vector<QuadratureCell>& cells);

}  // namespace pum
