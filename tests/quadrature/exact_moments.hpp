#pragma once
// Exact area moments ∫_Ω x^a y^b dA of polygons by Green's theorem, for checking quadratures:
// ∫_Ω x^a y^b dA = ∮_∂Ω x^(a+1) y^b / (a+1) dy, each straight edge integrated exactly.
#include <cmath>
#include <utility>
#include <vector>

#include "core/types.hpp"
#include "geometry/domain.hpp"
#include "quadrature/gauss_legendre.hpp"
#include "quadrature/quadrature_point.hpp"

namespace pum::test {

// ∫ over the directed edge p → q of x^(a+1) y^b / (a+1) dy: a polynomial of degree a + b + 1 in
// the edge parameter, integrated by the (a+b+2)-point Gauss–Legendre rule, which
// test_gauss_legendre proves exact to 1e-15 (expanding the powers instead would cancel
// binomial coefficients of alternating sign and lose ~8 digits at degree 30).
inline double edge_moment(const Vec2& p, const Vec2& q, int a, int b) {
  const GaussRule1D g = gauss_legendre(a + b + 2);
  const Vec2 d = q - p;
  double sum = 0.0;
  for (Index i = 0; i < g.size(); ++i) {
    const Vec2 x = p + 0.5 * (g.nodes[i] + 1.0) * d;
    sum += 0.5 * g.weights[i] * std::pow(x.x(), a + 1) * std::pow(x.y(), b);
  }
  return sum * d.y() / double(a + 1);
}

// Edges directed with the region on their left (counter-clockwise outer, clockwise holes).
inline double polygon_moment(const std::vector<std::pair<Vec2, Vec2>>& edges, int a, int b) {
  double sum = 0.0;
  for (const auto& [p, q] : edges) sum += edge_moment(p, q, a, b);
  return sum;
}

inline double domain_moment(const Domain& domain, int a, int b) {
  double sum = 0.0;
  for (const auto& s : domain.segments()) sum += edge_moment(s.a, s.b, a, b);
  return sum;
}

// ∫ x^a y^b dA of a triangle with vertices in any order.
inline double triangle_moment(const Vec2& v0, const Vec2& v1, const Vec2& v2, int a, int b) {
  const double orient = (v1 - v0).x() * (v2 - v0).y() - (v1 - v0).y() * (v2 - v0).x();
  const double m = polygon_moment({{v0, v1}, {v1, v2}, {v2, v0}}, a, b);
  return orient >= 0 ? m : -m;
}

// Background cells nx × ny with a rule exact to `degree` (the other options at their defaults).
inline IntegrationOptions grid_options(Index nx, Index ny, int degree) {
  IntegrationOptions o;
  o.cells_x = nx;
  o.cells_y = ny;
  o.degree = degree;
  return o;
}

}  // namespace pum::test
