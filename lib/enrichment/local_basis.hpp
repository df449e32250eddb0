#pragma once
// Per-node extrinsic bases L_i = {L_i1, ..., L_ik} (Fries & Matthies 2004, §5.7–5.8): the
// approximation space multiplies each PU function φ_i by the functions of node i's basis.
// A basis is evaluated relative to its node: x, the node centre x_i and a length scale ρ_i
// (the support size), so that polynomial bases can be shifted and scaled, (x − x_i)/ρ_i.
#include <string>

#include <Eigen/Core>

#include "core/types.hpp"

namespace pum {

/// Values (k), gradients (k×2) and Hessians (k×3: xx, xy, yy) of one node's basis at a point.
struct BasisEvaluation {
  Eigen::VectorXd values;
  Eigen::MatrixX2d gradients;
  Eigen::MatrixX3d hessians;
};

class LocalBasis {
 public:
  virtual ~LocalBasis() = default;
  /// Number of functions k.
  virtual int size() const = 0;
  /// Fills `out` with what `what` asks for; `centre` and `scale` (> 0, length unit) are node i's.
  virtual void evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                        BasisEvaluation& out) const = 0;
  virtual std::string name() const = 0;
};

/// The basis {1}: the space is the PU itself (one unknown per node).
class ConstantBasis final : public LocalBasis {
 public:
  int size() const override { return 1; }
  void evaluate(const Vec2&, const Vec2&, double, Derivatives what, BasisEvaluation& out) const override {
    out.values.setOnes(1);
    if (wants(what, Derivatives::gradients)) out.gradients.setZero(1, 2);
    if (wants(what, Derivatives::hessians)) out.hessians.setZero(1, 3);
  }
  std::string name() const override { return "constant"; }
};

}  // namespace pum
