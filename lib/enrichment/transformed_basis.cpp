#include "enrichment/transformed_basis.hpp"

#include <stdexcept>

namespace pum {

TransformedBasis::TransformedBasis(std::shared_ptr<const LocalBasis> inner, Eigen::MatrixXd transform)
    : inner_(std::move(inner)), transform_(std::move(transform)) {
  if (!inner_) throw std::invalid_argument("TransformedBasis: null inner basis");
  if (transform_.rows() != inner_->size() || transform_.cols() < 1)
    throw std::invalid_argument("TransformedBasis: the transform must be " + std::to_string(inner_->size()) +
                                " × m with m ≥ 1, got " + std::to_string(transform_.rows()) + " × " +
                                std::to_string(transform_.cols()));
}

void TransformedBasis::evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                                BasisEvaluation& out) const {
  thread_local BasisEvaluation inner;  // the inner functions; `out` may be any caller's scratch
  inner_->evaluate(x, centre, scale, what, inner);
  out.values.noalias() = transform_.transpose() * inner.values;
  if (wants(what, Derivatives::gradients)) out.gradients.noalias() = transform_.transpose() * inner.gradients;
  if (wants(what, Derivatives::hessians)) out.hessians.noalias() = transform_.transpose() * inner.hessians;
}

std::string TransformedBasis::name() const {
  return "orthonormalised(" + inner_->name() + ", " + std::to_string(transform_.cols()) + " of " +
         std::to_string(transform_.rows()) + ")";
}

}  // namespace pum
