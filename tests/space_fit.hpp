#pragma once
// Coefficients of a two-component field in a space by least squares on a grid of sample points:
// for tests whose u_h must be a given field (in the space) without a solve.
#include <functional>

#include <Eigen/Dense>

#include "space/approximation_space.hpp"

namespace pum::testing {

struct SpaceFit {
  Eigen::MatrixXd coefficients;  ///< dofs × 2
  double relative_residual = 0.0;
};

/// `n` × `n` samples spread over `box` shrunk by `inset` on each side (off the boundary, where
/// some PUs are not evaluated), the minimum-norm fit (enriched spaces are rank deficient).
inline SpaceFit fit_two_components(const ApproximationSpace& space, const Box& box, int n, double inset,
                                   const std::function<Vec2(const Vec2&)>& field) {
  const Index rows = static_cast<Index>(n) * n;
  Eigen::MatrixXd shapes = Eigen::MatrixXd::Zero(rows, space.dof_count());
  Eigen::MatrixXd values(rows, 2);
  ShapeEvaluation s;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const Index row = static_cast<Index>(a) * n + b;
      const Vec2 x(box.lo.x() + inset + (box.width() - 2.0 * inset) * a / (n - 1.0),
                   box.lo.y() + inset + (box.height() - 2.0 * inset) * b / (n - 1.0));
      space.evaluate(x, Derivatives::values, s);
      for (Index k = 0; k < s.size(); ++k) shapes(row, s.dofs[static_cast<std::size_t>(k)]) = s.values[k];
      values.row(row) = field(x).transpose();
    }
  SpaceFit fit;
  fit.coefficients = shapes.completeOrthogonalDecomposition().solve(values);
  fit.relative_residual = (shapes * fit.coefficients - values).norm() / values.norm();
  return fit;
}

}  // namespace pum::testing
