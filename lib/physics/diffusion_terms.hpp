#pragma once
// Integrands of diffusion-type problems −Δu + c·u = f (Poisson: c = 0) for each of C independent
// components, real or complex, and of the weak imposition of u = g (Fries & Matthies 2004, §6.1).
// Block layout: assembly/integrand.hpp (component c's rows are c·m + a).
#include <functional>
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

/// A weak essential condition u_c = g_c: the data, the space (for the local length scale) and a
/// dimensionless parameter scaled by 1/ρ at the point.
template <class Scalar>
class EssentialIntegrand : public Integrand<Scalar> {
 public:
  EssentialIntegrand(const ApproximationSpace& space, ComponentData<Scalar> g, double parameter)
      : space_(space), g_(std::move(g)), parameter_(parameter) {}
  bool has_matrix() const override { return true; }
  bool has_vector() const override { return true; }

 protected:
  /// parameter / ρ at the point.
  double scaled(const ShapeEvaluation& s) const { return parameter_ / local_length_scale(space_, s); }
  const ApproximationSpace& space_;
  ComponentData<Scalar> g_;
  double parameter_;
};

/// Symmetric Nitsche on Γ_D (Nitsche 1971; Fries & Matthies §6.1), per component:
///   a += −∫ (∂ψ_b/∂n ψ_a + ψ_b ∂ψ_a/∂n) ds + ∫ (β/ρ) ψ_b ψ_a ds,
///   l += −∫ g ∂ψ_a/∂n ds + ∫ (β/ρ) g ψ_a ds,
/// ρ = local_length_scale. β must exceed the inverse-inequality constant of the space
/// (default_nitsche_beta, assembly/boundary_conditions.hpp).
template <class Scalar>
class NitscheIntegrand final : public EssentialIntegrand<Scalar> {
 public:
  using EssentialIntegrand<Scalar>::EssentialIntegrand;
  void add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p, LocalMatrix<Scalar>& k) const override;
  void add_vector(const ShapeEvaluation& s, const IntegrationPoint& p, LocalVector<Scalar>& f) const override;
};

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
