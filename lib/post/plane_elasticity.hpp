#pragma once
// Isotropic linear elasticity in the plane: the material constants the fracture post-processing
// (post/williams_field.hpp, post/stress_intensity.hpp) needs, plane strain or plane stress.
//
// σ = λ* tr(ε) I + 2μ ε with ε = sym ∇u, μ = E/(2(1+ν)) and λ* = Eν/((1+ν)(1−2ν)) (plane strain)
// or Eν/(1−ν²) (plane stress, the σ_33 = 0 condition eliminated). Kolosov's constant
// κ = 3 − 4ν (plane strain) or (3 − ν)/(1 + ν) (plane stress) and the effective modulus
// E' = E/(1 − ν²) (plane strain) or E (plane stress), with which J = (K_I² + K_II²)/E'.
#include <string>

#include <Eigen/Core>

namespace pum {

enum class PlaneCondition { strain, stress };

struct PlaneElasticMaterial {
  double youngs_modulus = 1.0;  ///< E > 0 (stress units)
  double poisson_ratio = 0.3;   ///< ν ∈ (−1, 0.5) (plane strain) or (−1, 0.5] (plane stress)
  PlaneCondition condition = PlaneCondition::strain;
};

/// Throws InputError(prefix + "E" | prefix + "nu") unless E > 0 is finite and −1 < ν < 1/2
/// (ν = 1/2 is admitted in plane stress, where λ* stays finite).
void check_material(const PlaneElasticMaterial& material, const std::string& prefix = "");

double shear_modulus(const PlaneElasticMaterial& material);
/// λ*: λ in plane strain, 2μλ/(λ + 2μ) = Eν/(1 − ν²) in plane stress.
double plane_lambda(const PlaneElasticMaterial& material);
double kolosov_constant(const PlaneElasticMaterial& material);
double effective_modulus(const PlaneElasticMaterial& material);

/// The in-plane stress σ (symmetric 2×2) of the displacement gradient G, G(i, j) = ∂u_i/∂x_j.
Eigen::Matrix2d plane_stress_of(const PlaneElasticMaterial& material, const Eigen::Matrix2d& gradient);

}  // namespace pum
