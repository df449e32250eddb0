#include "post/plane_elasticity.hpp"

#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace pum {

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace

void ElasticMaterial::validate(const std::string& prefix) const {
  if (!(youngs_modulus > 0.0) || !std::isfinite(youngs_modulus))
    throw InputError(prefix + "E", "expected a positive finite Young's modulus, got " + number(youngs_modulus));
  // ν → 0.5 makes λ infinite in plane strain; in plane stress ν ≥ 0.5 is no longer positive
  // definite for a 3D material either. ν ≤ −1 makes μ infinite or negative.
  if (!(poisson_ratio > -1.0 && poisson_ratio < 0.5))
    throw InputError(prefix + "nu", "expected a Poisson ratio in (-1, 0.5), got " + number(poisson_ratio));
}

double ElasticMaterial::shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }

double ElasticMaterial::lame_lambda() const {
  const double e = youngs_modulus, nu = poisson_ratio;
  return condition == PlaneCondition::strain ? e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)) : e * nu / (1.0 - nu * nu);
}

double ElasticMaterial::kolosov() const {
  const double nu = poisson_ratio;
  return condition == PlaneCondition::strain ? 3.0 - 4.0 * nu : (3.0 - nu) / (1.0 + nu);
}

double ElasticMaterial::effective_modulus() const {
  return condition == PlaneCondition::strain ? youngs_modulus / (1.0 - poisson_ratio * poisson_ratio) : youngs_modulus;
}

Eigen::Matrix3d ElasticMaterial::stiffness() const {
  const double l = lame_lambda(), m = shear_modulus();
  Eigen::Matrix3d d;
  d << l + 2.0 * m, l, 0.0,  //
      l, l + 2.0 * m, 0.0,   //
      0.0, 0.0, m;
  return d;
}

double ElasticMaterial::stiffness_scale() const { return 2.0 * (lame_lambda() + shear_modulus()); }

Voigt ElasticMaterial::stress(const Voigt& strain) const { return stiffness() * strain; }

Eigen::Matrix2d ElasticMaterial::stress_of_gradient(const Eigen::Matrix2d& g) const {
  const Voigt s = stress(strain(g.row(0).transpose(), g.row(1).transpose()));
  Eigen::Matrix2d sigma;
  sigma << s[0], s[2], s[2], s[1];
  return sigma;
}

double ElasticMaterial::out_of_plane_stress(const Voigt& s) const {
  return condition == PlaneCondition::strain ? poisson_ratio * (s[0] + s[1]) : 0.0;
}

double ElasticMaterial::von_mises(const Voigt& s) const {
  const double zz = out_of_plane_stress(s);
  const double a = s[0] - s[1], b = s[1] - zz, c = zz - s[0];
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * s[2] * s[2]);
}

}  // namespace pum
