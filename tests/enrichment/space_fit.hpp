#pragma once
// Least-squares fits of a function by an approximation space: how the enrichment tests check
// that a space contains (reproduces) a function.
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "space/approximation_space.hpp"

namespace pum::test {

/// Relative residual ‖A c − u‖/‖u‖ of the least-squares fit of u at the points x by the space
/// (A: points × DOFs; rank deficient for FE hats × polynomials, hence the complete orthogonal
/// decomposition).
inline double fit_residual(const ApproximationSpace& space, const std::vector<Vec2>& x,
                           const std::function<double(const Vec2&)>& u) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(static_cast<Index>(x.size()), space.dof_count());
  Eigen::VectorXd b(static_cast<Index>(x.size()));
  ShapeEvaluation s;
  for (std::size_t p = 0; p < x.size(); ++p) {
    space.evaluate(x[p], Derivatives::values, s);
    for (Index k = 0; k < s.size(); ++k) a(static_cast<Index>(p), s.dofs[static_cast<std::size_t>(k)]) = s.values[k];
    b[static_cast<Index>(p)] = u(x[p]);
  }
  const Eigen::VectorXd c = a.completeOrthogonalDecomposition().solve(b);
  return (a * c - b).norm() / b.norm();
}

}  // namespace pum::test
