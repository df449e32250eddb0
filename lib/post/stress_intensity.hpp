#pragma once
// Stress intensity factors from a discrete solution by the domain form of the interaction
// integral (Moës, Dolbow & Belytschko 1999; Fries & Matthies 2004, §6.4.4 for the enriched
// approximations it is applied to).
//
// Mode III (antiplane shear, u the out-of-plane displacement, σ_3j = μ u_,j). In the tip frame
// (x₁ along the crack's extension, x₂ its left normal) the interaction integral of u with the
// auxiliary field v of K_III = 1, v = (1/μ)·w, w = √(2r/π)·sin(θ/2), is
//   I = ∫_A [σ_3j v_,1 + σ^v_3j u_,1 − σ_3k v_,k δ_1j] q_,j dA
//     = ∫_A [(∇u·∇q) w_,1 + (∇w·∇q) u_,1 − (∇u·∇w) q_,1] dA,
// with q = 1 at the tip and 0 outside A (the second line because μ cancels in the mixed terms).
// From J(u + v) = (K_III + 1)²/(2μ) = J(u) + J(v) + I follows I = K_III/μ: K_III = μ·I. Here A is an annulus r_in < r < r_out about the tip and q(r) a C¹ step from
// 1 at r_in to 0 at r_out, so ∇q vanishes near the tip: the integrand is bounded on A and a
// tensor Gauss rule in (r, θ) with θ ∈ (−π, π) integrates it without touching the crack faces
// (θ = ±π), provided the crack is straight within r_out of its tip. Several rings give the
// plateau check: the integral is path independent, so their spread measures the error.
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "core/types.hpp"
#include "geometry/domain.hpp"
#include "quadrature/quadrature_point.hpp"
#include "space/approximation_space.hpp"

namespace pum {

/// A crack tip and the unit direction in which the crack would extend (from the last segment's
/// start to the tip).
struct CrackTipFrame {
  Vec2 point{0.0, 0.0};
  Vec2 direction{1.0, 0.0};
};

struct InteractionIntegralOptions {
  /// Outer radii of the rings (length units, > 0); each ring is inner_fraction·R < r < R.
  std::vector<double> radii;
  double inner_fraction = 0.5;
  int radial_points = 8;     ///< Gauss points in r per ring
  int angular_points = 128;  ///< Gauss points in θ ∈ (−π, π) per ring
  double shear_modulus = 1.0;  ///< μ > 0
};

struct RingIntensity {
  double inner_radius = 0.0;
  double outer_radius = 0.0;
  double k = 0.0;
};

/// One tip's K_III: per ring, their mean and the plateau spread (max − min)/|mean|.
struct TipIntensity {
  CrackTipFrame tip;
  std::vector<RingIntensity> rings;
  double k = 0.0;
  double spread = 0.0;
};

/// K_III of a field given by its gradient ∇u(x) (global coordinates). The caller has checked that
/// every ring lies in Ω and that the crack is straight inside it. Throws InputError
/// ("radii", "inner_fraction", "shear_modulus", "radial_points", "angular_points") for options
/// out of range, NumericalError if the gradient is not finite at a ring point.
TipIntensity mode_iii_intensity(const std::function<Vec2(const Vec2&)>& gradient, const CrackTipFrame& tip,
                                const InteractionIntegralOptions& options);

/// The same for u_h = Σ ψ_k c_k of a space (the gradients threaded over the ring points). With
/// `cells` (the discretisation's domain rule, cut along the cracks), the rings are integrated on
/// those cells' points instead of the polar rule: u_h of FE hats kinks at element edges, which a
/// polar rule crosses (its error then falls only with the angular spacing; the cells' rules are
/// exact per element but for q). radial_points and angular_points are then unused.
TipIntensity mode_iii_intensity(const ApproximationSpace& space, const Eigen::VectorXd& coefficients,
                                const CrackTipFrame& tip, const InteractionIntegralOptions& options,
                                const std::vector<QuadratureCell>* cells = nullptr);

/// The room for rings about `tip`: the distance d from the tip to the nearest of ∂Ω, the other
/// cracks' polylines (`others`), and the start of the tip's own straight last segment
/// (`straight_length`). InputError("cracks") when d is not > 0 (a tip on ∂Ω or on another crack).
double ring_clearance(const CrackTipFrame& tip, const Domain& domain, double straight_length,
                      const std::vector<std::vector<Vec2>>& others);

/// Default ring radii: {0.3, 0.45, 0.6, 0.75}·clearance.
std::vector<double> default_ring_radii(double clearance);

/// The antiplane reference field's gradient ∇w, w = √(2r/π) sin(θ/2) in the tip frame (global
/// coordinates; 0 at r = 0). For tests and exact data.
Vec2 mode_iii_auxiliary_gradient(const Vec2& x, const CrackTipFrame& tip);

}  // namespace pum
