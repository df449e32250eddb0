#pragma once
// Integrands of diffusion-type problems −Δu + c·u = f (Poisson: c = 0) for each of C independent
// components, real or complex, and of the weak imposition of u = g (Fries & Matthies 2004, §6.1).
// Block layout: assembly/integrand.hpp (component c's rows are c·m + a).
#include <functional>
#include <memory>
#include <vector>

#include "assembly/integrand.hpp"

namespace pum {

/// Data at a boundary or domain point: f(x), g(x) or h(x, n) (n the outward normal, 0 inside).
template <class Scalar>
using PointData = std::function<Scalar(const Vec2& x, const Vec2& normal)>;
/// One datum per component.
template <class Scalar>
using ComponentData = std::vector<PointData<Scalar>>;

/// The local length scale at a point: the mean of the node scales (support half-widths) of
/// the PU functions that are non-zero there. Nitsche's and the penalty parameter divide by it.
double local_length_scale(const ApproximationSpace& space, const ShapeEvaluation& s);

/// ∫ ∇ψ_b·∇ψ_a dΩ in every component's diagonal block.
template <class Scalar>
class DiffusionIntegrand final : public Integrand<Scalar> {
 public:
  explicit DiffusionIntegrand(int components) : components_(components) {}
  bool has_matrix() const override { return true; }
  void add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p, LocalMatrix<Scalar>& k) const override;

 private:
  int components_;
};

/// ∫ c ψ_b ψ_a dΩ in every component's diagonal block.
template <class Scalar>
class ReactionIntegrand final : public Integrand<Scalar> {
 public:
  ReactionIntegrand(int components, Scalar c) : components_(components), c_(c) {}
  Derivatives needs() const override { return Derivatives::values; }
  bool has_matrix() const override { return true; }
  void add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p, LocalMatrix<Scalar>& k) const override;

 private:
  int components_;
  Scalar c_;
};

/// ∫ f_c ψ_a dΩ (domain points) or ∫ h_c ψ_a ds (Neumann, boundary points: h may use the normal).
template <class Scalar>
class LoadIntegrand final : public Integrand<Scalar> {
 public:
  explicit LoadIntegrand(ComponentData<Scalar> f) : f_(std::move(f)) {}
  Derivatives needs() const override { return Derivatives::values; }
  bool has_vector() const override { return true; }
  void add_vector(const ShapeEvaluation& s, const IntegrationPoint& p, LocalVector<Scalar>& f) const override;

 private:
  ComponentData<Scalar> f_;
};

/// The boundary flux of every unknown at a boundary point: (C·m) × C, column c the flux t_c of
/// each ψ_b e_d in row d·m + b (diffusion: ∂ψ_b/∂n in block c; elasticity: the traction
/// component c of ψ_b e_d). A column of a component without a datum (an elastic roller) is zero.
/// Made by WeakForm::nitsche_flux; the Nitsche terms and the β estimate (physics/nitsche_parameter.hpp)
/// use the same one.
using BoundaryFlux = std::function<Eigen::MatrixXd(const ShapeEvaluation& s, const Vec2& normal)>;

/// The Nitsche stabilisation γ(x) (units of the flux over the value, 1/length for diffusion): a
/// fixed dimensionless β (> 0) scaled by s/ρ at the point (s the form's essential_scale(), ρ the
/// local length scale), or, with `node_gamma` set, γ(x) = max_i γ_i over the PU nodes non-zero at x
/// (γ_i from the eigenproblem of node i's boundary patch, physics/nitsche_parameter.hpp).
struct NitscheParameter {
  double beta = 0.0;
  std::shared_ptr<const std::vector<double>> node_gamma;
};

/// A weak essential condition u_c = g_c: the data, the space (for the local length scale) and a
/// dimensionless parameter scaled by 1/ρ at the point (or per-node values, NitscheParameter).
template <class Scalar>
class EssentialIntegrand : public Integrand<Scalar> {
 public:
  EssentialIntegrand(const ApproximationSpace& space, ComponentData<Scalar> g, double parameter,
                     std::shared_ptr<const std::vector<double>> node_gamma = nullptr)
      : space_(space), g_(std::move(g)), parameter_(parameter), node_gamma_(std::move(node_gamma)) {}
  bool has_matrix() const override { return true; }
  bool has_vector() const override { return true; }

 protected:
  /// parameter / ρ at the point, or max γ_i over the nodes non-zero there.
  double scaled(const ShapeEvaluation& s) const;
  const ApproximationSpace& space_;
  ComponentData<Scalar> g_;
  double parameter_;
  std::shared_ptr<const std::vector<double>> node_gamma_;
};

/// Symmetric Nitsche on Γ_D (Nitsche 1971; Fries & Matthies §6.1), for each component c with a
/// datum, with t_c the form's flux (BoundaryFlux: ∂u/∂n, or the traction σ(u)·n):
///   a += −∫ (t_c(ψ_b) ψ_a + ψ_b t_c(ψ_a)) ds + ∫ γ ψ_b ψ_a ds,
///   l += −∫ g_c t_c(ψ_a) ds + ∫ γ g_c ψ_a ds,
/// γ from NitscheParameter. Coercive when γ exceeds twice the inverse trace constant of the
/// space, ∫_Γ t(v)² ≤ C a(v, v) (the default: physics/nitsche_parameter.hpp).
template <class Scalar>
class NitscheIntegrand final : public EssentialIntegrand<Scalar> {
 public:
  /// `scale` multiplies a fixed β (WeakForm::essential_scale).
  NitscheIntegrand(const ApproximationSpace& space, ComponentData<Scalar> g, const NitscheParameter& parameter,
                   BoundaryFlux flux, double scale = 1.0)
      : EssentialIntegrand<Scalar>(space, std::move(g), parameter.beta * scale, parameter.node_gamma),
        flux_(std::move(flux)) {}
  void add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p, LocalMatrix<Scalar>& k) const override;
  void add_vector(const ShapeEvaluation& s, const IntegrationPoint& p, LocalVector<Scalar>& f) const override;

 private:
  BoundaryFlux flux_;
};

/// ∂ψ/∂n in every component's block (the diffusion forms' BoundaryFlux).
Eigen::MatrixXd normal_derivative_flux(const ShapeEvaluation& s, const Vec2& normal, int components);

/// Penalty: a += ∫ (α/ρ) ψ_b ψ_a ds, l += ∫ (α/ρ) g ψ_a ds. Consistent only as α → ∞: the
/// boundary error is O(ρ/α).
template <class Scalar>
class PenaltyIntegrand final : public EssentialIntegrand<Scalar> {
 public:
  using EssentialIntegrand<Scalar>::EssentialIntegrand;
  Derivatives needs() const override { return Derivatives::values; }
  void add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p, LocalMatrix<Scalar>& k) const override;
  void add_vector(const ShapeEvaluation& s, const IntegrationPoint& p, LocalVector<Scalar>& f) const override;
};

}  // namespace pum
