#pragma once
// The hook through which a geometric criterion modifies the supports of a weighted PU (Shepard,
// MLS) near a discontinuity or a non-convex boundary (Fries & Matthies 2004, §6.4): it replaces
// the distance d_I = |x − x_I| in the weight w(d_I/ρ_I) of node I at x, or declares node I
// invisible from x. The criteria of §6.4.1–6.4.3 fit it:
//   visibility (§6.4.1):    d_I = |x − x_I| where the segment x_I x does not cross the crack,
//                           else invisible;
//   diffraction (§6.4.2):   d_I = ((s_1 + s_2)/s_0)^γ s_0 around the tip, s_0 = |x − x_I|,
//                           s_1 = |x_c − x_I|, s_2 = |x − x_c|;
//   transparency (§6.4.3):  d_I = s_0 + ρ_I (s_c / s̄_c)^γ.
// The PU forms the weights of modified distances from (d, ∇d, ∇²d) by the chain rule
// (WeightFunction::evaluate of a WeightArgument); for the nodes a criterion leaves Euclidean, and
// without a criterion, it runs its Euclidean fast path unchanged.
#include <string>

#include "core/types.hpp"

namespace pum {

/// A modified distance d_I(x) of node I with its gradient and Hessian in x.
/// Shapes and units: value (length), gradient (∂x, ∂y; dimensionless), hessian (∂xx, ∂xy, ∂yy;
/// 1/length). Only what the PU asks for (Derivatives) needs to be filled in.
struct NodeDistance {
  double value = 0.0;
  Vec2 gradient = Vec2::Zero();
  Eigen::Vector3d hessian = Eigen::Vector3d::Zero();
};

/// What a criterion says about node I at x.
enum class DistanceStatus {
  euclidean,  ///< d_I = |x − x_I|: the PU's own fast path (exact at x = x_I, where |·| has no Hessian)
  modified,   ///< d_I as filled into the NodeDistance
  invisible,  ///< node I does not influence x: weight and PU function zero, left out of the neighbours
};

class DistanceCriterion {
 public:
  virtual ~DistanceCriterion() = default;

  /// The distance of node `i` (centre `node` = x_I, length units) at the point x. For
  /// `modified`, fills `out` with d_I(x), ∇d_I where `what` ≥ gradients and ∇²d_I where
  /// `what` = hessians (out is ignored otherwise). d_I ≥ ρ_I removes the node like `invisible`.
  ///
  /// Called only for x strictly inside the unmodified circular support |x − x_I| < ρ_I (the
  /// rtree holds the unmodified support boxes), so a criterion may only shrink supports:
  /// d_I(x) ≥ ρ_I must hold wherever |x − x_I| ≥ ρ_I; d_I ≥ |x − x_I|, as in §6.4.1–6.4.3, is
  /// enough. A modified d_I must be twice differentiable where it is returned, and the
  /// derivatives must be its own (the PU's are as accurate as they are); near x_I, where the
  /// Euclidean distance has no Hessian, return `euclidean` (e.g. wherever the ray x_I x does not
  /// meet the discontinuity). Thread-safe: const and without shared scratch, as PU evaluation is.
  virtual DistanceStatus distance(Index i, const Vec2& node, const Vec2& x, Derivatives what,
                                  NodeDistance& out) const = 0;

  /// A short name for the PU's name(), e.g. "visibility".
  virtual std::string name() const = 0;
};

}  // namespace pum
