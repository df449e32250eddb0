#pragma once
// Plane linear elasticity −div σ(u) = f in Ω, σ = D ε(u) (post/plane_elasticity.hpp), for the
// displacement u = (u_x, u_y): two real components over the one scalar space (component-blocked,
// docs/pipeline.md). Weak form ∫ ε(v) : D : ε(u) = ∫ f·v + ∫_Γ_N t̄·v; Neumann data are the
// traction t̄ = σ(u)·n per component; Dirichlet u_c = g_c per component (both, or one: rollers) by
// Nitsche, penalty, Lagrange multipliers or direct nodal values. Crack faces are traction-free:
// the natural condition, nothing to integrate. SPD except with multipliers (a saddle point).
// Energy norm √(∫ ε(e) : D : ε(e)).
#include "post/plane_elasticity.hpp"
#include "physics/weak_form.hpp"

namespace pum {

class ElasticityForm final : public WeakForm<double> {
 public:
  /// Validates the material (InputError "pde.E", "pde.nu").
  explicit ElasticityForm(const ElasticMaterial& material);
  std::string name() const override;
  int components() const override { return 2; }
  MatrixClass matrix_class(EssentialMethod method) const override;
  Terms<double> gradient_terms() const override;
  Terms<double> value_terms(const ComponentData<double>& body_force) const override;
  Terms<double> neumann_terms(const ComponentData<double>& traction) const override;
  /// `g`: u_x, u_y; an empty function leaves that component free.
  BoundaryFlux nitsche_flux(const ComponentData<double>& g) const override;
  double essential_scale() const override { return material_.stiffness_scale(); }
  Terms<double> penalty_terms(const ApproximationSpace& space, const ComponentData<double>& g,
                              double alpha) const override;
  EnergyWeights energy_weights() const override;
  const ElasticMaterial& material() const { return material_; }

 private:
  ElasticMaterial material_;
};

}  // namespace pum
