#include "post/error_norms.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace pum {

ErrorNorms error_norms(const ApproximationSpace& space, const Eigen::VectorXd& coefficients,
                       const std::vector<QuadratureCell>& cells, const AnalyticFieldParams& exact) {
  if (coefficients.size() < space.dof_count())
    throw InputError("coefficients", "expected one coefficient per DOF");
  double e0 = 0.0, e1 = 0.0, u0 = 0.0, u1 = 0.0, uh0 = 0.0;
  ShapeEvaluation s;
  for (const QuadratureCell& cell : cells)
    for (const QuadraturePoint& q : cell.points) {
      space.evaluate(q.x, Derivatives::gradients, s);
      const FieldValue u = evaluate(exact, q.x);
      const double uh = space.value(coefficients, s);
      const double eh = u.value - uh;
      const Vec2 gh = u.gradient - space.gradient(coefficients, s);
      e0 += q.weight * eh * eh;
      e1 += q.weight * gh.squaredNorm();
      u0 += q.weight * u.value * u.value;
      uh0 += q.weight * uh * uh;
      u1 += q.weight * u.gradient.squaredNorm();
    }
  ErrorNorms n;
  n.l2_absolute = std::sqrt(e0);
  n.h1_absolute = std::sqrt(e1);
  n.energy_absolute = n.h1_absolute;
  n.exact_l2 = std::sqrt(u0);
  n.exact_h1 = std::sqrt(u1);
  n.solution_l2 = std::sqrt(uh0);
  // A zero exact norm (u ≡ 0, or ∇u ≡ 0) has no relative error: report the absolute one.
  n.l2 = n.exact_l2 > 0 ? n.l2_absolute / n.exact_l2 : n.l2_absolute;
  n.h1 = n.exact_h1 > 0 ? n.h1_absolute / n.exact_h1 : n.h1_absolute;
  n.energy = n.h1;
  return n;
}

}  // namespace pum
