#pragma once
// Errors of a discrete solution against analytic fields, integrated on a given rule.
#include <optional>
#include <span>
#include <vector>

#include "post/analytic_field.hpp"
#include "quadrature/quadrature_point.hpp"
#include "space/approximation_space.hpp"

namespace pum {

/// Absolute and relative errors: l2 = ‖u − u_h‖_L2, h1 = |u − u_h|_H1 (seminorm),
/// energy = √(g·|e|²_H1 + v·‖e‖²_L2) with the weak form's EnergyWeights (Poisson: g = 1, v = 0,
/// so energy = h1; elasticity: √∫ ε(e):C:ε(e)), each relative to the same norm of u; the *_absolute fields are unscaled.
/// A field of several scalar parts (components, or the real and imaginary parts of a complex
/// field) is measured as a whole: ‖e‖² = Σ_parts ‖e_p‖².
struct ErrorNorms {
  double l2 = 0.0, h1 = 0.0, energy = 0.0;
  double l2_absolute = 0.0, h1_absolute = 0.0, energy_absolute = 0.0;
  double exact_l2 = 0.0, exact_h1 = 0.0;
  double solution_l2 = 0.0;  ///< ‖u_h‖_L2 (for the coefficient ratio ‖c‖/‖u_h‖)
};

/// Weights of the energy norm, √(gradient·|e|²_H1 + value·‖e‖²_L2), or with `strain_stiffness`
/// (a field of two parts, the displacement (e_x, e_y) of plane elasticity) √(∫ ε(e)ᵀ D ε(e)), D the
/// 3 × 3 Voigt matrix of σ = D ε, ε = (e_x,x, e_y,y, e_x,y + e_y,x); gradient and value unused then.
struct EnergyWeights {
  double gradient = 1.0;
  double value = 0.0;
  std::optional<Eigen::Matrix3d> strain_stiffness;
};

/// `coefficients`: dofs × parts, column p the coefficients of scalar part p. `exact`: one field per
/// part, or empty (then only solution_l2 is computed and the errors stay 0). `cells`: the rule
/// (typically the problem's cells with a raised degree). Threaded over chunks of cells (partial
/// sums merged in chunk order: the same numbers for any thread count).
ErrorNorms error_norms(const ApproximationSpace& space, const Eigen::MatrixXd& coefficients,
                       const std::vector<QuadratureCell>& cells, std::span<const AnalyticFieldParams> exact,
                       EnergyWeights weights = {});

/// One real scalar part (the Poisson case).
ErrorNorms error_norms(const ApproximationSpace& space, const Eigen::VectorXd& coefficients,
                       const std::vector<QuadratureCell>& cells, const AnalyticFieldParams& exact);

}  // namespace pum
