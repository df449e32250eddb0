#include "post/plane_elasticity.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace pum {

void check_material(const PlaneElasticMaterial& m, const std::string& prefix) {
  if (!(m.youngs_modulus > 0.0) || !std::isfinite(m.youngs_modulus))
    throw InputError(prefix + "E", "expected a finite Young's modulus > 0, got " + std::to_string(m.youngs_modulus));
  const bool strain = m.condition == PlaneCondition::strain;
  const double nu = m.poisson_ratio;
  if (!(nu > -1.0) || !(strain ? nu < 0.5 : nu <= 0.5))
    throw InputError(prefix + "nu", std::string("expected a Poisson ratio in (−1, 0.5") + (strain ? ")" : "]") +
                                        " for plane " + (strain ? "strain" : "stress") + ", got " + std::to_string(nu));
}

double shear_modulus(const PlaneElasticMaterial& m) { return m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio)); }

double plane_lambda(const PlaneElasticMaterial& m) {
  const double e = m.youngs_modulus, nu = m.poisson_ratio;
  return m.condition == PlaneCondition::strain ? e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)) : e * nu / (1.0 - nu * nu);
}

double kolosov_constant(const PlaneElasticMaterial& m) {
  const double nu = m.poisson_ratio;
  return m.condition == PlaneCondition::strain ? 3.0 - 4.0 * nu : (3.0 - nu) / (1.0 + nu);
}

double effective_modulus(const PlaneElasticMaterial& m) {
  return m.condition == PlaneCondition::strain ? m.youngs_modulus / (1.0 - m.poisson_ratio * m.poisson_ratio)
                                               : m.youngs_modulus;
}

Eigen::Matrix2d plane_stress_of(const PlaneElasticMaterial& m, const Eigen::Matrix2d& g) {
  const Eigen::Matrix2d strain = 0.5 * (g + g.transpose());
  return plane_lambda(m) * strain.trace() * Eigen::Matrix2d::Identity() + 2.0 * shear_modulus(m) * strain;
}

}  // namespace pum
