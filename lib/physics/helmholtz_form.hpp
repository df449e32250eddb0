#pragma once
// The Helmholtz equation −Δu − k²u = f (time convention e^{−iωt}: outgoing waves e^{+ikr}), one
// complex field, with Dirichlet, Neumann (sound-hard: h = ∂u/∂n) and impedance (first-order
// absorbing) boundaries ∂u/∂n − i·k·u = g. Weak form, from ∫ −Δu v = ∫∇u·∇v − ∫_Γ ∂u/∂n v and
// ∂u/∂n = g + i·k·u on the impedance part Γ_R:
//   ∫∇u·∇v − k² ∫u v − i·k ∫_Γ_R u v  =  ∫ f v + ∫_Γ_R g v + ∫_Γ_N h v.
// The bilinear form is complex symmetric (no conjugation: a(u, v) = a(v, u)), indefinite for
// k² above the first eigenvalue, and its matrix is solved by LU (MatrixClass::complex_symmetric).
// The sign matters: +i·k (the incoming-wave condition for e^{−iωt}) gives a well-posed problem
// too, but with another solution; tests/problem/test_helmholtz.cpp measures the difference.
// Dirichlet by Nitsche, penalty or multipliers exactly as for diffusion (the flux term of Nitsche
// is the same ∂u/∂n).
#include "physics/diffusion_forms.hpp"

namespace pum {

class HelmholtzForm final : public DiffusionForm<std::complex<double>> {
 public:
  /// `k` > 0, finite (InputError "pde.k").
  explicit HelmholtzForm(double k);
  std::string name() const override;
  MatrixClass matrix_class(EssentialMethod) const override { return MatrixClass::complex_symmetric; }
  /// The source and the mass term −k² ∫u v.
  Terms<std::complex<double>> value_terms(const ComponentData<std::complex<double>>& source) const override;
  /// −i·k ∫u v ds and ∫ g v ds.
  Terms<std::complex<double>> impedance_terms(const ComponentData<std::complex<double>>& g) const override;
  /// √(|e|²_H1 + k²‖e‖²_L2): the norm in which Helmholtz error estimates are stated.
  EnergyWeights energy_weights() const override { return {1.0, k_ * k_, {}}; }
  double wave_number() const { return k_; }

 private:
  double k_;
};

}  // namespace pum
