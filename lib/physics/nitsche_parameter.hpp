#pragma once
// The default Nitsche stabilisation from the space itself (Griebel & Schweitzer 2003, "A
// particle-partition of unity method, part V: boundary conditions", §3): per boundary patch the
// largest eigenvalue λ of the local generalised eigenproblem
//     B v = λ A v,   B = ∫_{Γ_D ∩ ω_i} t(v)·t(v) ds,   A = a(v, v) (the form's domain stiffness),
// over the functions that are non-zero on the patch, and γ_i = 2λ_i times a safety factor (2, see
// estimate_nitsche_parameter). Young's inequality with
// ∫ t(v)² ≤ λ a(v, v) gives a(v, v) − 2∫ t(v) v + γ∫ v² ≥ ½ a(v, v) + (γ − 2λ)∫ v², so γ ≥ 2λ makes
// the Nitsche form coercive patch by patch (Griebel & Schweitzer's estimate of the inverse trace
// constant; "the usual estimate": a patch's functions are cut off at the patch's edge, which the
// safety factor covers).
//
// The patch of node i is Γ_D ∩ supp φ_i; γ at a boundary point is the largest γ_i of the nodes
// whose PU function is non-zero there (NitscheParameter::node_gamma). t is the form's own flux
// (WeakForm::nitsche_flux: ∂u/∂n, the traction σ(u)·n for the prescribed components), A its own
// gradient terms as assembled (with SCNI the smoothed stiffness): the same for every weak form.
//
// Cost: B has rank ≤ C·Q for Q boundary points of the patch, so λ is the largest eigenvalue of the
// small C·Q × C·Q matrix W^½ Tᵀ A⁻¹ T W^½ (T the flux of the patch's unknowns at its points): one
// dense Cholesky of A restricted to the patch (Jacobi-scaled, + δ I with δ = 1e-10, which caps the
// contribution of directions with a(v, v) below 1e-10 of the diagonal: near-dependent functions,
// whose flux is round-off) per patch. Measured in result.json's timings as "nitsche_beta".
#include <memory>
#include <vector>

#include "assembly/assembler.hpp"
#include "physics/diffusion_terms.hpp"
#include "quadrature/quadrature_point.hpp"

namespace pum {

/// The boundary points of one Dirichlet condition and the flux of its prescribed components.
struct NitscheBoundaryPart {
  const std::vector<BoundaryQuadraturePoint>* points = nullptr;
  BoundaryFlux flux;
};

struct NitscheEstimate {
  /// γ_i per PU node (0 for nodes whose support misses Γ_D), units of NitscheParameter's γ.
  std::shared_ptr<const std::vector<double>> node_gamma;
  Index patches = 0;
  Index largest_patch = 0;  ///< unknowns of the largest patch
  /// The range of γ_i ρ_i / s over the patches (ρ_i the node scale, s the form's essential_scale):
  /// the dimensionless β a fixed essential.beta would need to match.
  double beta_min = 0.0;
  double beta_max = 0.0;
};

/// γ_i = max(safety · 2 λ_i, beta_floor · s / ρ_i) for every node whose support meets the points
/// of `parts` (s = essential_scale, ρ_i the node scale). The safety factor 2 leaves (γ − 2λ)∫v² ≥
/// 2λ∫v² of the trace in the coercivity bound (γ = 2λ exactly controls the gradient only) and
/// covers the patch cut-off; measured, it removed the "not positive definite" warnings that
/// γ = 2λ left (Sibson × P10, a cluster of nodes within 1e-7). The floor is for accuracy, not
/// coercivity: PUs whose boundary flux is weak (Shepard: gradients vanish at the nodes) give
/// 2λρ < 1, coercive but a loose grip on the trace: Shepard on 13² nodes has energy error 0.57 at
/// the estimate (β ≈ 0.8), 0.23 at β = 5, 0.222 at β = 40; the floor 10 is twice where it stops
/// changing. MLS n = 1 with ρ = 2h gives 2·2λρ ≈ 11–12, above it.
/// `stiffness`: the (components · dofs)² matrix of the form's gradient terms (multiplier rows, if
/// any, after them are ignored); its real part is used (the gradient terms of every form are real).
/// Throws what the space's evaluation throws.
template <class Scalar>
NitscheEstimate estimate_nitsche_parameter(const ApproximationSpace& space, int components,
                                           const SystemMatrix<Scalar>& stiffness,
                                           const std::vector<NitscheBoundaryPart>& parts, double essential_scale,
                                           double safety = 2.0, double beta_floor = 10.0);

}  // namespace pum
