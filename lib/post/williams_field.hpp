#pragma once
// The Williams near-tip field of plane elasticity: the leading (r^{1/2}) term of the displacement
// about a traction-free straight crack tip, for given K_I and K_II, in plane strain or plane stress.
//
// In the tip frame (x₁ along the crack's extension, x₂ its left normal, z = x₁ + i x₂, the crack
// on θ = ±π) with Kolosov–Muskhelishvili potentials φ(z) = a z^{1/2}, ψ(z) = b z^{1/2}:
//   2μ (u₁ + i u₂) = κ φ(z) − z·conj(φ'(z)) − conj(ψ(z)),
//   a = (K_I − i K_II)/√(2π),  b = conj(a) − a/2 (the faces traction-free),
// which is u₁ = (K_I/2μ)√(r/2π) cos(θ/2)(κ − 1 + 2 sin²(θ/2)) + (K_II/2μ)√(r/2π) sin(θ/2)(κ + 1 + 2 cos²(θ/2)),
//        u₂ = (K_I/2μ)√(r/2π) sin(θ/2)(κ + 1 − 2 cos²(θ/2)) − (K_II/2μ)√(r/2π) cos(θ/2)(κ − 1 − 2 sin²(θ/2)),
// and σ₂₂ + i σ₁₂ = (K_I + i K_II)/√(2πr) ahead of the tip. z^{1/2} is the principal root, so θ is
// atan2 in (−π, π] as in geometry/crack.hpp (θ = +π on the crack: the + face). The derivatives come
// from the potentials in closed form (no differencing): the gradient and, per component, the
// Hessian, so that sources and tractions derived from the field are exact.
#include <array>

#include <Eigen/Core>

#include "core/types.hpp"
#include "post/plane_elasticity.hpp"

namespace pum {

struct WilliamsField {
  Vec2 tip{0.0, 0.0};
  Vec2 direction{1.0, 0.0};  ///< the crack's extension direction (normalised on use)
  double k_i = 1.0;
  double k_ii = 0.0;
  ElasticMaterial material;
};

struct WilliamsValue {
  Vec2 displacement{0.0, 0.0};
  Eigen::Matrix2d gradient = Eigen::Matrix2d::Zero();  ///< G(i, j) = ∂u_i/∂x_j (global axes)
  /// Per component i: (∂²u_i/∂x², ∂²u_i/∂x∂y, ∂²u_i/∂y²).
  std::array<Eigen::Vector3d, 2> hessian{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Matrix2d stress = Eigen::Matrix2d::Zero();  ///< σ of `gradient` by the field's material
};

/// The field at x (global coordinates). At the tip itself (r ≤ 1e-300) every entry is 0 (the
/// derivatives are singular there, as for the crack_antiplane field). The material is not
/// validated here (ElasticMaterial::validate).
WilliamsValue evaluate_williams(const WilliamsField& field, const Vec2& x);

}  // namespace pum
