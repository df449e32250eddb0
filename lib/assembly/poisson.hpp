#pragma once
// Integrands of the Poisson problem −Δu = f in Ω, u = g on Γ_D, ∂u/∂n = h on Γ_N,
// and of the weak imposition of u = g (Fries & Matthies 2004, §6.1).
#include <functional>

#include "assembly/assembler.hpp"

namespace pum {

using ScalarFunction = std::function<double(const Vec2&)>;

/// ∫ ∇ψ_b·∇ψ_a dΩ.
class DiffusionIntegrand final : public Integrand {
 public:
  bool has_matrix() const override { return true; }
  void add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p, Eigen::MatrixXd& k) const override;
};

/// ∫ f ψ_a dΩ (domain) or ∫ h ψ_a ds (Neumann, on boundary points).
class LoadIntegrand final : public Integrand {
 public:
  explicit LoadIntegrand(ScalarFunction f) : f_(std::move(f)) {}
  Derivatives needs() const override { return Derivatives::values; }
  bool has_vector() const override { return true; }
  void add_vector(const ShapeEvaluation& s, const IntegrationPoint& p, Eigen::VectorXd& f) const override;

 private:
  ScalarFunction f_;
};

/// ∫ h(x, n) ψ_a ds on boundary points: Neumann data that may depend on the outward normal
/// (h = ∂u/∂n = ∇u·n for a manufactured solution).
class NeumannIntegrand final : public Integrand {
 public:
  using Flux = std::function<double(const Vec2& x, const Vec2& normal)>;
  explicit NeumannIntegrand(Flux h) : h_(std::move(h)) {}
  Derivatives needs() const override { return Derivatives::values; }
  bool has_vector() const override { return true; }
  void add_vector(const ShapeEvaluation& s, const IntegrationPoint& p, Eigen::VectorXd& f) const override {
    f.noalias() += (p.weight * h_(p.x, p.normal)) * s.values;
  }

 private:
  Flux h_;
};

/// The local length scale at a point: the mean of the node scales (support half-widths) of
/// the PU functions that are non-zero there. Nitsche's and the penalty parameter divide by it.
double local_length_scale(const ApproximationSpace& space, const ShapeEvaluation& s);

/// Symmetric Nitsche on Γ_D (Nitsche 1971; Fries & Matthies §6.1):
///   a += −∫ (∂ψ_b/∂n ψ_a + ψ_b ∂ψ_a/∂n) ds + ∫ (β/ρ) ψ_b ψ_a ds,
///   l += −∫ g ∂ψ_a/∂n ds + ∫ (β/ρ) g ψ_a ds,
/// ρ = local_length_scale. β must exceed the inverse-inequality constant of the space;
/// the default β = 10 holds for the PUs' default dilatations (checked by the patch tests).
class NitscheIntegrand final : public Integrand {
 public:
  NitscheIntegrand(const ApproximationSpace& space, ScalarFunction g, double beta)
      : space_(space), g_(std::move(g)), beta_(beta) {}
  bool has_matrix() const override { return true; }
  bool has_vector() const override { return true; }
  void add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p, Eigen::MatrixXd& k) const override;
  void add_vector(const ShapeEvaluation& s, const IntegrationPoint& p, Eigen::VectorXd& f) const override;

 private:
  const ApproximationSpace& space_;
  ScalarFunction g_;
  double beta_;
};

/// Penalty: a += ∫ (α/ρ) ψ_b ψ_a ds, l += ∫ (α/ρ) g ψ_a ds. Consistent only as α → ∞: the
/// boundary error is O(ρ/α).
class PenaltyIntegrand final : public Integrand {
 public:
  PenaltyIntegrand(const ApproximationSpace& space, ScalarFunction g, double alpha)
      : space_(space), g_(std::move(g)), alpha_(alpha) {}
  Derivatives needs() const override { return Derivatives::values; }
  bool has_matrix() const override { return true; }
  bool has_vector() const override { return true; }
  void add_matrix(const ShapeEvaluation& s, const IntegrationPoint& p, Eigen::MatrixXd& k) const override;
  void add_vector(const ShapeEvaluation& s, const IntegrationPoint& p, Eigen::VectorXd& f) const override;

 private:
  const ApproximationSpace& space_;
  ScalarFunction g_;
  double alpha_;
};

}  // namespace pum
