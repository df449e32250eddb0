#pragma once
// An isotropic linear elastic material in two dimensions: Hooke's law σ = C : ε in Voigt notation
// (σ = (σxx, σyy, σxy), ε = (εxx, εyy, 2εxy)), for plane strain (εzz = 0) or plane stress (σzz = 0).
#include <Eigen/Core>

#include "core/types.hpp"
#include "post/plane_elasticity.hpp"

namespace pum {

enum class PlaneModel { plane_strain, plane_stress };

/// Voigt vectors (xx, yy, xy): stresses σ, and strains with the engineering shear γ = 2εxy.
using Voigt = Eigen::Vector3d;

struct ElasticMaterial {
  double youngs_modulus = 1.0;  ///< E > 0 (stress)
  double poisson_ratio = 0.3;   ///< ν: −1 < ν < 0.5 (both models)
  PlaneModel model = PlaneModel::plane_strain;

  /// Throws InputError("pde.E" | "pde.nu") outside the ranges above (also for non-finite values).
  void validate() const;
  /// The same constants as the fracture post-processing's material, which owns the formulas for
  /// μ, λ and κ (post/plane_elasticity.hpp).
  PlaneElasticMaterial plane() const;
  /// Lamé's μ = E / (2(1 + ν)) (stress).
  double shear_modulus() const;
  /// The in-plane λ: λ = Eν/((1 + ν)(1 − 2ν)) (plane strain), 2λμ/(λ + 2μ) = Eν/(1 − ν²) (plane stress).
  double lame_lambda() const;
  /// Kolosov's κ = 3 − 4ν (plane strain), (3 − ν)/(1 + ν) (plane stress).
  double kolosov() const;
  /// The 3 × 3 Voigt matrix D with σ = D ε (symmetric positive definite).
  Eigen::Matrix3d stiffness() const;
  /// The largest eigenvalue of D, 2(λ + μ): the material's scale in the Nitsche and penalty
  /// parameters (E alone would let coercivity fail as ν → 0.5 in plane strain, where λ → ∞).
  double stiffness_scale() const;
  /// σ = D ε.
  Voigt stress(const Voigt& strain) const;
  /// σzz: ν(σxx + σyy) in plane strain, 0 in plane stress.
  double out_of_plane_stress(const Voigt& stress) const;
  /// The von Mises stress √(½[(σxx−σyy)² + (σyy−σzz)² + (σzz−σxx)²] + 3σxy²), σzz by the model.
  double von_mises(const Voigt& stress) const;
};

/// ε(u) in Voigt form from the displacement gradients ∇u_x, ∇u_y.
inline Voigt strain(const Vec2& grad_ux, const Vec2& grad_uy) {
  return Voigt(grad_ux.x(), grad_uy.y(), grad_ux.y() + grad_uy.x());
}

}  // namespace pum
