#include "pu/shepard.hpp"

#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace pum {

Shepard::Shepard(Supports supports, WeightParams weight)
    : supports_(std::make_unique<const Supports>(std::move(supports))),
      search_(*supports_),
      weight_(weight, supports_->shape) {}

std::string Shepard::name() const {
  return "shepard(weight=" + to_string(weight_.params().kind) +
         ", support=" + (supports_->shape == SupportShape::circle ? "circle" : "rectangle") + ")";
}

void Shepard::evaluate(const Vec2& x, Derivatives what, PuEvaluation& out) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  search_.find(x, out.nodes);
  const Index n = out.size();
  const bool grad = wants(what, Derivatives::gradients), hess = wants(what, Derivatives::hessians);
  out.values.resize(n);
  out.gradients.resize(grad ? n : 0, 2);
  out.hessians.resize(hess ? n : 0, 3);
  if (n == 0) throw PartitionOfUnityError("Shepard: no support contains the point", x, 0, 0, nan, nan);

  // Singular weight: on (or within q^k ≤ ε of) the nearest node, the Kronecker-delta limit.
  const WeightReference reference = weight_reference(weight_, *supports_, x, out.nodes);
  if (reference.at_node) {
    out.set_kronecker_delta(reference.local);
    return;
  }

  // Fries & Matthies 2004, §4.2.5: φ_i = w_i / W, W = Σ w_j; the derivatives follow from
  // φ_i W = w_i by the product rule.
  double W = 0.0;
  Vec2 dW = Vec2::Zero();
  Eigen::Vector3d d2W = Eigen::Vector3d::Zero();
  for (Index a = 0; a < n; ++a) {
    const Index i = out.nodes[static_cast<std::size_t>(a)];
    const NodeWeight w = weight_.evaluate_relative(x - node(i), supports_->radius[static_cast<std::size_t>(i)],
                                                   reference.offset, reference.radius, a == reference.local,
                                                   what);
    out.values(a) = w.value;
    W += w.value;
    if (grad) {
      out.gradients.row(a) = w.gradient.transpose();
      dW += w.gradient;
    }
    if (hess) {
      out.hessians.row(a) = w.hessian.transpose();
      d2W += w.hessian;
    }
  }
  if (!(W > 0.0) || !std::isfinite(W))
    throw PartitionOfUnityError("Shepard: the weights sum to zero or overflow", x, n, 0, nan, nan);
  const double inv = 1.0 / W;
  out.values *= inv;
  if (grad) {
    for (Index a = 0; a < n; ++a) out.gradients.row(a) = (out.gradients.row(a) - out.values(a) * dW.transpose()) * inv;
  }
  if (hess) {
    for (Index a = 0; a < n; ++a) {
      const Vec2 g = out.gradients.row(a).transpose();
      const Eigen::Vector3d cross(2.0 * g.x() * dW.x(), g.x() * dW.y() + g.y() * dW.x(), 2.0 * g.y() * dW.y());
      out.hessians.row(a) = (out.hessians.row(a).transpose() - cross - out.values(a) * d2W).transpose() * inv;
    }
  }
}

}  // namespace pum
