#pragma once
// Errors of a discrete solution against an analytic field, integrated on a given rule.
#include <vector>

#include "post/analytic_field.hpp"
#include "quadrature/quadrature_point.hpp"
#include "space/approximation_space.hpp"

namespace pum {

/// Absolute and relative errors: l2 = ‖u − u_h‖_L2, h1 = |u − u_h|_H1 (seminorm),
/// energy = √a(e, e) (for Poisson a(e,e) = |e|²_H1, so energy = h1), each relative to the same
/// norm of u; the *_absolute fields are unscaled.
struct ErrorNorms {
  double l2 = 0.0, h1 = 0.0, energy = 0.0;
  double l2_absolute = 0.0, h1_absolute = 0.0, energy_absolute = 0.0;
  double exact_l2 = 0.0, exact_h1 = 0.0;
  double solution_l2 = 0.0;  ///< ‖u_h‖_L2 (for the coefficient ratio ‖c‖/‖u_h‖)
};

/// `coefficients`: one per DOF of `space`. `cells`: the integration rule (typically the
/// problem's cells with a raised degree).
ErrorNorms error_norms(const ApproximationSpace& space, const Eigen::VectorXd& coefficients,
                       const std::vector<QuadratureCell>& cells, const AnalyticFieldParams& exact);

}  // namespace pum
