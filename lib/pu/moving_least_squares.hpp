#pragma once
// Moving least-squares partition of unity of order n = 0..3 in 2D (Fries & Matthies 2004, §4.2.1,
// §4.6): φ_i(x) = pᵀ(x) M(x)⁻¹ w_i(x) p(x_i), M(x) = Σ_j w_j(x) p(x_j) pᵀ(x_j). Supports,
// search, weights and the distance criterion: WeightedPartitionOfUnity.
#include <memory>

#include "pu/weighted_partition_of_unity.hpp"

namespace pum {

/// The checks made at every evaluation (Fries & Matthies 2004, §4.6). Both are dimensionless:
/// the basis is the complete monomial basis in ξ = (y − x)/s (centre frozen at the evaluation
/// point x, s = mean ρ of the neighbours), and M is Jacobi-equilibrated (D M D, D = diag(M)^{-1/2})
/// before it is factorised, so neither check depends on the length unit or on the basis scaling.
struct MlsTolerances {
  /// Smallest accepted reciprocal condition estimate (1-norm, LAPACK-style) of D M D.
  /// Collinear or too few neighbours give rcond ≈ 1e-17 or a failed factorisation; φ and its
  /// derivatives lose roughly log10(1/rcond) digits (n = 3 with ρ = 3h at a corner: rcond ≈ 4e-7,
  /// PU to ~1e-12), which the consistency check below bounds.
  double min_rcond = 1e-12;
  /// Largest accepted consistency residual (Fries & Matthies 2004, eqs. 2.2–2.3): the max over
  /// the basis p_k of |Σ_i φ_i p_k(ξ_i) − p_k(0)| and, where derivatives are requested, of
  /// |Σ_i φ_i,l p_k(ξ_i) − p_k,l(0)| / max(1/s, Σ_i |φ_i,l|) (Hessians alike with 1/s²), i.e. the
  /// derivative conditions relative to the size of their terms.
  double max_consistency_residual = 1e-8;
};

class MovingLeastSquares final : public WeightedPartitionOfUnity {
 public:
  /// `supports`: N nodes, N radii ρ_i (length), one shape; the PU owns them and builds the rtree.
  /// `weight`: validated (InputError "pu.weight.*"). `order`: n ∈ {0, 1, 2, 3}, basis size
  /// k = (n+1)(n+2)/2 (InputError "pu.order"). `tol`: see MlsTolerances (InputError "pu.mls.*").
  /// `criterion`: optional support modification (§6.4; circular supports only, InputError
  /// "pu.support"); modified supports overlap less, so the k × k system may need larger ρ (§6.4.1).
  ///
  /// evaluate() throws PartitionOfUnityError (point, neighbour count, order, rcond, residual)
  /// where fewer than k supports hold x, where D M D is not positive definite or
  /// rcond < min_rcond, and where the consistency residual exceeds max_consistency_residual.
  /// Derivatives by the product rule, eqs. 4.2–4.3, with one Cholesky factorisation of D M D.
  /// With the singular weight, within q^k ≤ ε of a node the Kronecker-delta limit is returned
  /// (values e_j, zero derivatives).
  MovingLeastSquares(Supports supports, WeightParams weight, int order, MlsTolerances tol = {},
                     std::shared_ptr<const DistanceCriterion> criterion = nullptr);

  int consistency_order() const override { return order_; }
  std::string name() const override;

  /// k = (n+1)(n+2)/2: the number of monomials of degree ≤ n in 2D.
  static int basis_size(int order) { return (order + 1) * (order + 2) / 2; }
  int order() const { return order_; }
  const MlsTolerances& tolerances() const { return tol_; }

 private:
  void check_neighbour_count(const Vec2& x, Index n) const override;
  void combine_weights(const Vec2& x, Derivatives what, PuEvaluation& out) const override;

  int order_;
  MlsTolerances tol_;
};

}  // namespace pum
