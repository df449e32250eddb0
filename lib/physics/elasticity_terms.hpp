#pragma once
// Integrands of plane linear elasticity −div σ(u) = f, σ = D ε(u) (post/plane_elasticity.hpp),
// for the two displacement components u = (u_x, u_y) in the component-blocked layout of
// assembly/integrand.hpp (rows c·m + a: component c, shape a). The body force and the traction
// are LoadIntegrands (physics/diffusion_terms.hpp): one datum per component.
//
// A Dirichlet datum per component may be empty (a default-constructed std::function): that
// component is free on the part (symmetry rollers fix one component, the other is traction-free).
#include <array>

#include "physics/diffusion_terms.hpp"
#include "post/plane_elasticity.hpp"

namespace pum {

/// ∫ ε(v) : D : ε(u) dΩ = ∫ B_cᵀ D B_d, with B_x = [∂x ψ, 0, ∂y ψ] and B_y = [0, ∂y ψ, ∂x ψ] the
/// strain of ψ e_x and ψ e_y (Voigt rows). With smoothed gradients (SCNI) it is the smoothed strain.
class ElasticStiffnessIntegrand final : public Integrand<double> {
 public:
  explicit ElasticStiffnessIntegrand(const Eigen::Matrix3d& d) : d_(d) {}
  bool has_matrix() const override { return true; }
  void add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p, LocalMatrix<double>& k) const override;

 private:
  Eigen::Matrix3d d_;
};

/// The traction flux of elasticity for Nitsche (Fries & Matthies 2004, §6.1, with ∂u/∂n replaced
/// by t(u) = σ(u)·n): (2m) × 2, column c the traction component t_c(ψ_b e_e) in row e·m + b, zero
/// for a component that is not prescribed (a roller leaves the other's traction the natural
/// condition 0). `d` the material's D.
Eigen::MatrixXd traction_flux(const ShapeEvaluation& s, const Vec2& normal, const Eigen::Matrix3d& d,
                              const std::array<bool, 2>& prescribed);

/// Penalty a += ∫ (α s/ρ) u_c v_c ds, l += ∫ (α s/ρ) g_c v_c ds for each prescribed component c.
class ElasticPenaltyIntegrand final : public EssentialIntegrand<double> {
 public:
  ElasticPenaltyIntegrand(const ApproximationSpace& space, ComponentData<double> g, double alpha,
                          const ElasticMaterial& material);
  Derivatives needs() const override { return Derivatives::values; }
  void add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p, LocalMatrix<double>& k) const override;
  void add_vector(const ShapeEvaluation& s, const IntegrationPoint& p, LocalVector<double>& f) const override;
};

}  // namespace pum
