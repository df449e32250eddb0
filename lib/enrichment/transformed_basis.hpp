#pragma once
// A local basis replaced by linear combinations of its functions, L'_j = Σ_k T_kj L_k: what the
// per-node orthonormalisation of space/local_orthonormalisation.hpp makes of a node's basis (each
// node its own T, from the Gram matrix of φ_i L_ik over its support). The span of L' is the span
// of the kept columns of T; nothing about the inner basis is assumed but its evaluate().
#include <memory>

#include <Eigen/Core>

#include "enrichment/local_basis.hpp"

namespace pum {

class TransformedBasis final : public LocalBasis {
 public:
  /// `inner`: not null; `transform` T: inner->size() × m, m ≥ 1 (std::invalid_argument otherwise).
  TransformedBasis(std::shared_ptr<const LocalBasis> inner, Eigen::MatrixXd transform);

  /// m, the columns of T.
  int size() const override { return static_cast<int>(transform_.cols()); }
  /// Tᵀ times the inner values (m), gradients (m×2) and Hessians (m×3). Thread-safe.
  void evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                BasisEvaluation& out) const override;
  /// "orthonormalised(<inner name>, m of n)".
  std::string name() const override;

  const LocalBasis& inner() const { return *inner_; }
  const Eigen::MatrixXd& transform() const { return transform_; }

 private:
  std::shared_ptr<const LocalBasis> inner_;
  Eigen::MatrixXd transform_;
};

}  // namespace pum
