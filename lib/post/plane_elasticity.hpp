#pragma once
// The isotropic linear elastic material of plane elasticity, plane strain or plane stress: the one
// owner of Hooke's law for the weak form (physics/elasticity_form.hpp), the data (body force,
// traction), the output (VTU stresses, von Mises) and the fracture post-processing
// (post/williams_field.hpp, post/stress_intensity.hpp).
//
// σ = λ* tr(ε) I + 2μ ε with ε = sym ∇u, μ = E/(2(1+ν)) and λ* = Eν/((1+ν)(1−2ν)) (plane strain)
// or Eν/(1−ν²) (plane stress, the σ_33 = 0 condition eliminated); in Voigt notation σ = D ε with
// σ = (σxx, σyy, σxy), ε = (εxx, εyy, 2εxy). Kolosov's constant κ = 3 − 4ν (plane strain) or
// (3 − ν)/(1 + ν) (plane stress) and the effective modulus E' = E/(1 − ν²) (plane strain) or E
// (plane stress), with which J = (K_I² + K_II²)/E'.
#include <string>

#include <Eigen/Core>

#include "core/types.hpp"

namespace pum {

enum class PlaneCondition { strain, stress };

/// Voigt vectors (xx, yy, xy): stresses σ, and strains with the engineering shear γ = 2εxy.
using Voigt = Eigen::Vector3d;

struct ElasticMaterial {
  double youngs_modulus = 1.0;  ///< E > 0 (stress units)
  double poisson_ratio = 0.3;   ///< ν ∈ (−1, 0.5), both conditions
  PlaneCondition condition = PlaneCondition::strain;

  /// Throws InputError(prefix + "E" | prefix + "nu") unless E > 0 is finite and −1 < ν < 1/2.
  void validate(const std::string& prefix = "") const;
  /// Lamé's μ = E / (2(1 + ν)).
  double shear_modulus() const;
  /// λ*: λ in plane strain, 2μλ/(λ + 2μ) = Eν/(1 − ν²) in plane stress.
  double lame_lambda() const;
  /// Kolosov's κ.
  double kolosov() const;
  /// E': E/(1 − ν²) in plane strain, E in plane stress.
  double effective_modulus() const;
  /// The 3 × 3 Voigt matrix D with σ = D ε (symmetric positive definite).
  Eigen::Matrix3d stiffness() const;
  /// The largest eigenvalue of D, 2(λ* + μ): the material's scale in the Nitsche and penalty
  /// parameters (E alone would let coercivity fail as ν → 0.5 in plane strain, where λ → ∞).
  double stiffness_scale() const;
  /// σ = D ε (Voigt).
  Voigt stress(const Voigt& strain) const;
  /// The in-plane stress σ (symmetric 2×2) of the displacement gradient G, G(i, j) = ∂u_i/∂x_j:
  /// the same law as stress(Voigt).
  Eigen::Matrix2d stress_of_gradient(const Eigen::Matrix2d& gradient) const;
  /// σzz: ν(σxx + σyy) in plane strain, 0 in plane stress.
  double out_of_plane_stress(const Voigt& stress) const;
  /// The von Mises stress √(½[(σxx−σyy)² + (σyy−σzz)² + (σzz−σxx)²] + 3σxy²), σzz by the condition.
  double von_mises(const Voigt& stress) const;
};

/// ε(u) in Voigt form from the displacement gradients ∇u_x, ∇u_y.
inline Voigt strain(const Vec2& grad_ux, const Vec2& grad_uy) {
  return Voigt(grad_ux.x(), grad_uy.y(), grad_ux.y() + grad_uy.x());
}

}  // namespace pum
