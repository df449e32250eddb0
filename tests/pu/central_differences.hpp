#pragma once
// Finite-difference gradients of a PU's values for the natural-neighbour tests.
#include <optional>

#include "pu/partition_of_unity.hpp"

namespace pum {

/// Central differences (step 1e-7) of the values of `pu` at x, for the nodes of `e` (the
/// evaluation at x). std::nullopt where the stencil may cross a Delaunay circle: a value of e at or
/// below 1e-5 (a neighbour about to enter or leave), or a neighbour set at x ± step that differs.
/// ep, em: scratch evaluations.
inline std::optional<Eigen::MatrixX2d> central_differences(const PartitionOfUnity& pu, const Vec2& x,
                                                           const PuEvaluation& e, PuEvaluation& ep,
                                                           PuEvaluation& em) {
  const double step = 1e-7;
  if (e.values.minCoeff() <= 1e-5) return std::nullopt;
  Eigen::MatrixX2d fd(e.size(), 2);
  for (int d = 0; d < 2; ++d) {
    const Vec2 h = step * Vec2::Unit(d);
    pu.evaluate(x + h, Derivatives::values, ep);
    pu.evaluate(x - h, Derivatives::values, em);
    if (ep.nodes != e.nodes || em.nodes != e.nodes) return std::nullopt;
    fd.col(d) = (ep.values - em.values) / (2.0 * step);
  }
  return fd;
}

}  // namespace pum
