#include "post/williams_field.hpp"

#include <cmath>
#include <complex>
#include <numbers>

namespace pum {

WilliamsValue evaluate_williams(const WilliamsField& f, const Vec2& x) {
  using C = std::complex<double>;
  const Vec2 e1 = f.direction.normalized(), e2(-e1.y(), e1.x());
  const Vec2 d = x - f.tip;
  // + 0.0 turns a −0 onto +0: a point on the crack line behind the tip is on the + face (θ = +π).
  const C z(d.dot(e1), d.dot(e2) + 0.0);
  WilliamsValue out;
  if (!(std::abs(z) > 1e-300)) return out;
  const double mu = f.material.shear_modulus(), kappa = f.material.kolosov();
  const C a = C(f.k_i, -f.k_ii) / std::sqrt(2.0 * std::numbers::pi);
  const C b = std::conj(a) - 0.5 * a;
  const C s = std::sqrt(z);
  // φ = a s, φ' = a/(2s), φ'' = −a/(4 s z), φ''' = 3a/(8 s z²); ψ likewise with b.
  const C phi = a * s, dphi = a / (2.0 * s), ddphi = -a / (4.0 * s * z), dddphi = 3.0 * a / (8.0 * s * z * z);
  const C psi = b * s, dpsi = b / (2.0 * s), ddpsi = -b / (4.0 * s * z);
  const C i(0.0, 1.0);
  const double scale = 1.0 / (2.0 * mu);
  // D = u₁ + i u₂ and its derivatives (∂z/∂x₂ = i, ∂z̄/∂x₂ = −i).
  const C D = scale * (kappa * phi - z * std::conj(dphi) - std::conj(psi));
  const C D1 = scale * (kappa * dphi - std::conj(dphi) - z * std::conj(ddphi) - std::conj(dpsi));
  const C D2 = scale * i * (kappa * dphi - std::conj(dphi) + z * std::conj(ddphi) + std::conj(dpsi));
  const C D11 = scale * (kappa * ddphi - 2.0 * std::conj(ddphi) - z * std::conj(dddphi) - std::conj(ddpsi));
  const C D12 = scale * i * (kappa * ddphi + z * std::conj(dddphi) + std::conj(ddpsi));
  const C D22 = scale * (-kappa * ddphi - 2.0 * std::conj(ddphi) + z * std::conj(dddphi) + std::conj(ddpsi));
  // Local → global: u = R u', G = R G' Rᵀ, H_i = Σ_k R_ik R H'_k Rᵀ with R = [e1 e2].
  Eigen::Matrix2d r;
  r.col(0) = e1;
  r.col(1) = e2;
  Eigen::Matrix2d g_local;
  g_local << D1.real(), D2.real(), D1.imag(), D2.imag();
  out.displacement = r * Vec2(D.real(), D.imag());
  out.gradient = r * g_local * r.transpose();
  std::array<Eigen::Matrix2d, 2> h_local;
  h_local[0] << D11.real(), D12.real(), D12.real(), D22.real();
  h_local[1] << D11.imag(), D12.imag(), D12.imag(), D22.imag();
  for (int c = 0; c < 2; ++c) {
    const Eigen::Matrix2d h = r * (r(c, 0) * h_local[0] + r(c, 1) * h_local[1]) * r.transpose();
    out.hessian[static_cast<std::size_t>(c)] = Eigen::Vector3d(h(0, 0), h(0, 1), h(1, 1));
  }
  out.stress = f.material.stress_of_gradient(out.gradient);
  return out;
}

}  // namespace pum
