#include "physics/elastic_material.hpp"

#include <cmath>
#include <sstream>
#include <string>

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

void ElasticMaterial::validate() const {
  if (!(youngs_modulus > 0.0) || !std::isfinite(youngs_modulus))
    throw InputError("pde.E", "expected a positive finite Young's modulus, got " + number(youngs_modulus));
  // ν → 0.5 makes λ infinite in plane strain; in plane stress ν ≥ 0.5 is no longer positive
  // definite for a 3D material either. ν ≤ −1 makes μ infinite or negative.
  if (!(poisson_ratio > -1.0 && poisson_ratio < 0.5))
    throw InputError("pde.nu", "expected a Poisson ratio in (-1, 0.5), got " + number(poisson_ratio));
}

PlaneElasticMaterial ElasticMaterial::plane() const {
  return {youngs_modulus, poisson_ratio,
          model == PlaneModel::plane_strain ? PlaneCondition::strain : PlaneCondition::stress};
}

double ElasticMaterial::shear_modulus() const { return pum::shear_modulus(plane()); }

double ElasticMaterial::lame_lambda() const { return plane_lambda(plane()); }

double ElasticMaterial::kolosov() const { return kolosov_constant(plane()); }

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

double ElasticMaterial::out_of_plane_stress(const Voigt& s) const {
  return model == PlaneModel::plane_strain ? poisson_ratio * (s[0] + s[1]) : 0.0;
}

double ElasticMaterial::von_mises(const Voigt& s) const {
  const double zz = out_of_plane_stress(s);
  const double a = s[0] - s[1], b = s[1] - zz, c = zz - s[0];
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * s[2] * s[2]);
}

}  // namespace pum
