#pragma once
// The handbook function of a corner (Fries & Matthies 2004, §5.7: "a priori knowledge ... singular
// functions"): for Laplace's equation near a corner of interior angle ω with homogeneous Dirichlet
// data on both edges, the leading singular term is
//   g(x) = r^λ sin(λθ),  λ = π/ω,
// with (r, θ) polar coordinates about the corner c and θ measured counter-clockwise from the first
// edge, so that the domain near c is θ ∈ (0, ω). For the L-shape (−1,1)² \ [0,1)×(−1,0] with the
// re-entrant corner at the origin: c = 0, θ0 = 0 (first edge along +x), ω = 3π/2, g = r^{2/3} sin(2θ/3).
// θ is taken in (ω/2 − π, ω/2 + π], so the branch cut lies along the bisector of the exterior angle,
// outside the domain; inside the domain g is smooth (in particular across the direction where
// atan2 would jump). ω = 2π gives the crack-tip function r^{1/2} sin(θ/2).
//
// The function is global (GFEM style): it ignores the node centre and scale it is evaluated with.
#include <numbers>

#include "enrichment/local_basis.hpp"

namespace pum {

class CornerSingularBasis final : public LocalBasis {
 public:
  /// `corner` c (length units); `theta0` the direction of the first edge (radians, from +x,
  /// counter-clockwise); `interior_angle` ω in (0, 2π] (InputError "enrichment.interior_angle");
  /// `include_constant`: the basis is {1, g} (standard part plus singular part, the usual choice)
  /// or {g} alone.
  CornerSingularBasis(const Vec2& corner, double theta0, double interior_angle = 1.5 * std::numbers::pi,
                      bool include_constant = true);

  int size() const override { return include_constant_ ? 2 : 1; }
  /// g with its analytic gradient and Hessian (the Hessian is O(r^{λ−2}), singular at c). At the
  /// corner itself (r = 0, and for r < 1e-150 where r^{λ−2} would overflow) value, gradient and
  /// Hessian are returned as 0 instead of inf/NaN: integration points must not be placed at the
  /// corner (Gauss points are interior to cells, so a corner on a cell vertex is safe).
  /// `centre` and `scale` are ignored.
  void evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                BasisEvaluation& out) const override;
  /// e.g. "corner_singular(exponent=0.666667, constant=true)".
  std::string name() const override;

  /// g(x) alone (0 at the corner).
  double value(const Vec2& x) const;
  const Vec2& corner() const { return corner_; }
  /// λ = π/ω.
  double exponent() const { return lambda_; }
  /// θ(x) in (ω/2 − π, ω/2 + π] (0 at the corner).
  double angle(const Vec2& x) const;

 private:
  Vec2 corner_;
  double theta0_;
  double omega_;
  double lambda_;
  bool include_constant_;
};

}  // namespace pum
