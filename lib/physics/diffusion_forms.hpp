#pragma once
// The diffusion-type weak forms: Poisson −Δu = f (real, 1 or 2 independent components) and
// reaction–diffusion −Δu + c·u = f with a complex constant c (a complex-symmetric system: the
// pipeline's complex path). Neumann data are h = ∂u/∂n; Dirichlet u = g by Nitsche, penalty,
// Lagrange multipliers or direct nodal values (Fries & Matthies 2004, §6.1).
#include <complex>

#include "physics/weak_form.hpp"

namespace pum {

/// The terms both forms share: diffusion, the source, Neumann, Nitsche and penalty.
template <class Scalar>
class DiffusionForm : public WeakForm<Scalar> {
 public:
  explicit DiffusionForm(int components) : components_(components) {}
  int components() const override { return components_; }
  Terms<Scalar> gradient_terms() const override;
  Terms<Scalar> value_terms(const ComponentData<Scalar>& source) const override;
  Terms<Scalar> neumann_terms(const ComponentData<Scalar>& flux) const override;
  BoundaryFlux nitsche_flux(const ComponentData<Scalar>& g) const override;
  Terms<Scalar> penalty_terms(const ApproximationSpace& space, const ComponentData<Scalar>& g,
                              double alpha) const override;

 private:
  int components_;
};

/// −Δu = f for `components` (1 or 2) independent real fields. SPD except with Lagrange
/// multipliers (a symmetric saddle point). Energy norm |e|_H1.
class PoissonForm final : public DiffusionForm<double> {
 public:
  explicit PoissonForm(int components = 1);
  std::string name() const override;
  MatrixClass matrix_class(EssentialMethod method) const override;
  EnergyWeights energy_weights() const override { return {1.0, 0.0, {}}; }
};

/// −Δu + c·u = f, one complex field. Complex symmetric (Aᵀ = A, not Hermitian unless c is real).
/// Energy norm √(|e|²_H1 + |c|·‖e‖²_L2).
class ReactionDiffusionForm final : public DiffusionForm<std::complex<double>> {
 public:
  explicit ReactionDiffusionForm(std::complex<double> c);
  std::string name() const override;
  MatrixClass matrix_class(EssentialMethod method) const override;
  Terms<std::complex<double>> value_terms(const ComponentData<std::complex<double>>& source) const override;
  EnergyWeights energy_weights() const override { return {1.0, std::abs(c_), {}}; }
  std::complex<double> reaction() const { return c_; }

 private:
  std::complex<double> c_;
};

}  // namespace pum
