#pragma once
// Shared checks for local bases: analytic gradients and Hessians against central differences.
#include <algorithm>
#include <cmath>

#include "enrichment/local_basis.hpp"

namespace pum::test {

/// Largest relative deviation of the analytic gradients (from values) and Hessians (from
/// gradients) of `basis` at x from fourth-order central differences with step h,
/// f' ≈ (f(x−2h) − 8f(x−h) + 8f(x+h) − f(x+2h))/(12h) (degree-10 polynomials have large third
/// derivatives, which the second-order stencil's h² error would show). A function's deviation is
/// measured relative to the largest entry of its own gradient (Hessian) row, so entries that are
/// exactly zero do not make the ratio meaningless.
inline double max_derivative_error(const LocalBasis& basis, const Vec2& x, const Vec2& centre, double scale, double h) {
  BasisEvaluation at, p1, m1, p2, m2;
  basis.evaluate(x, centre, scale, Derivatives::hessians, at);
  double worst = 0.0;
  for (int d = 0; d < 2; ++d) {
    const Vec2 e = h * Vec2::Unit(d);
    basis.evaluate(x + e, centre, scale, Derivatives::gradients, p1);
    basis.evaluate(x - e, centre, scale, Derivatives::gradients, m1);
    basis.evaluate(x + 2 * e, centre, scale, Derivatives::gradients, p2);
    basis.evaluate(x - 2 * e, centre, scale, Derivatives::gradients, m2);
    const auto diff = [h](double fm2, double fm1, double fp1, double fp2) {
      return (fm2 - 8 * fm1 + 8 * fp1 - fp2) / (12 * h);
    };
    for (int k = 0; k < basis.size(); ++k) {
      const double gscale = std::max(at.gradients.row(k).cwiseAbs().maxCoeff(), 1e-300);
      const double hscale = std::max(at.hessians.row(k).cwiseAbs().maxCoeff(), 1e-300);
      const double fd_grad = diff(m2.values[k], m1.values[k], p1.values[k], p2.values[k]);
      const bool constant = at.gradients.row(k).isZero(0.0) && at.hessians.row(k).isZero(0.0);
      if (constant) {  // an exactly constant function: differences must vanish absolutely
        worst = std::max(worst, std::abs(fd_grad));
        continue;
      }
      worst = std::max(worst, std::abs(fd_grad - at.gradients(k, d)) / gscale);
      // Hessian columns xx (0), xy (1), yy (2): ∂x of ∂x → xx; ∂y of ∂x → xy; ∂y of ∂y → yy.
      const double fd_dx = diff(m2.gradients(k, 0), m1.gradients(k, 0), p1.gradients(k, 0), p2.gradients(k, 0));
      const double fd_dy = diff(m2.gradients(k, 1), m1.gradients(k, 1), p1.gradients(k, 1), p2.gradients(k, 1));
      if (at.hessians.row(k).isZero(0.0)) {  // linear function: differences of gradients vanish
        worst = std::max(worst, std::max(std::abs(fd_dx), std::abs(fd_dy)) / gscale);
        continue;
      }
      if (d == 0) worst = std::max(worst, std::abs(fd_dx - at.hessians(k, 0)) / hscale);
      if (d == 1) {
        worst = std::max(worst, std::abs(fd_dx - at.hessians(k, 1)) / hscale);
        worst = std::max(worst, std::abs(fd_dy - at.hessians(k, 2)) / hscale);
      }
    }
  }
  return worst;
}

}  // namespace pum::test
