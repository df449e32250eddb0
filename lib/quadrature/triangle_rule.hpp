#pragma once
// Quadrature rules on triangles: symmetric Gauss-type rules with positive weights and interior
// points up to degree 10, collapsed (Duffy) Gauss rules above.
#include <array>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "quadrature/quadrature_point.hpp"

namespace pum {

/// A rule on the reference triangle in barycentric coordinates (λ0, λ1, λ2), λ ≥ 0, Σλ = 1.
/// weights[k] > 0 are fractions of the area (Σ weights = 1). Exact for every polynomial of total
/// degree ≤ degree (the rule's own degree, which may exceed the one asked for).
struct TriangleRule {
  int degree = 0;
  std::vector<std::array<double, 3>> barycentric;
  std::vector<double> weights;
  std::string source;  ///< the published table, e.g. "Dunavant 1985, degree 8"
  Index size() const { return static_cast<Index>(weights.size()); }
};

/// The rule used for polynomial degree `degree` (1 ≤ degree ≤ 30, else InputError("degree")):
///  - degrees 1, 2, 4, 5, 6, 8, 9, 10: the fully symmetric rules of Dunavant (1985, IJNME 21,
///    1129–1148), whose weights are all positive and points interior (1, 3, 6, 7, 12, 16, 19, 25
///    points);
///  - degree 3: Dunavant's degree-4 rule (his degree-3 rule has a negative weight);
///  - degree 7: Witherden & Vincent (2015, CAMWA 69, 1232–1241), 15 points (Dunavant's degree-7
///    rule has a negative weight);
///  - degree ≥ 11: collapsed Gauss–Legendre (Duffy transform of the square), ⌈(d+1)/2⌉ × ⌈(d+2)/2⌉
///    points; positive and interior but not symmetric.
/// The tabulated parameters (15–20 digits) are refined once by Gauss–Newton on the moment
/// equations, so that every rule is exact to rounding. The returned reference lives forever.
const TriangleRule& triangle_rule(int degree);

/// Appends the rule mapped to the triangle (v0, v1, v2) (either orientation; weights include
/// the area, so a degenerate triangle contributes zero weights).
void append_triangle_rule(const TriangleRule& rule, const std::array<Vec2, 3>& triangle,
                          std::vector<QuadraturePoint>& out);

}  // namespace pum
