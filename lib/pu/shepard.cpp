#include "pu/shepard.hpp"

#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace pum {

Shepard::Shepard(Supports supports, WeightParams weight, std::shared_ptr<const DistanceCriterion> criterion)
    : WeightedPartitionOfUnity(std::move(supports), weight, std::move(criterion)) {}

std::string Shepard::name() const { return "shepard(" + description() + ")"; }

void Shepard::check_neighbour_count(const Vec2& x, Index n) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (n == 0) throw PartitionOfUnityError("Shepard: no support contains the point", x, 0, 0, nan, nan);
}

void Shepard::combine_weights(const Vec2& x, Derivatives what, PuEvaluation& out) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const Index n = out.size();
  const bool grad = wants(what, Derivatives::gradients), hess = wants(what, Derivatives::hessians);
  // Fries & Matthies 2004, §4.2.5: φ_i = w_i / W, W = Σ w_j; the derivatives follow from
  // φ_i W = w_i by the product rule. The sums run in node order (bit-for-bit as before the
  // weights moved to WeightedPartitionOfUnity).
  double W = 0.0;
  Vec2 dW = Vec2::Zero();
  Eigen::Vector3d d2W = Eigen::Vector3d::Zero();
  for (Index a = 0; a < n; ++a) {
    W += out.values(a);
    if (grad) dW += out.gradients.row(a).transpose();
    if (hess) d2W += out.hessians.row(a).transpose();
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
