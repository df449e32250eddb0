#include "enrichment/corner_singular_basis.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"

namespace pum {

namespace {
constexpr double corner_radius = 1e-150;  // below: treated as the corner (r^{λ−2} would overflow)
}

CornerSingularBasis::CornerSingularBasis(const Vec2& corner, double theta0, double interior_angle,
                                         bool include_constant)
    : corner_(corner), theta0_(theta0), omega_(interior_angle), include_constant_(include_constant) {
  if (!corner.allFinite()) throw InputError("enrichment.corner", "the corner must be a finite point");
  if (!std::isfinite(theta0)) throw InputError("enrichment.theta0", "the edge direction must be finite");
  if (!(interior_angle > 0.0 && interior_angle <= 2.0 * std::numbers::pi))
    throw InputError("enrichment.interior_angle", "the interior angle must be in (0, 2π]");
  lambda_ = std::numbers::pi / omega_;
}

double CornerSingularBasis::angle(const Vec2& x) const {
  const Vec2 d = x - corner_;
  if (d.norm() < corner_radius) return 0.0;
  // Angle relative to the interior bisector, in (−π, π]: the cut of atan2 then lies on the exterior
  // bisector, outside the domain.
  const double bisector = theta0_ + 0.5 * omega_;
  const double c = std::cos(bisector), s = std::sin(bisector);
  const double alpha = std::atan2(-s * d.x() + c * d.y(), c * d.x() + s * d.y());
  return alpha + 0.5 * omega_;
}

double CornerSingularBasis::value(const Vec2& x) const {
  const double r = (x - corner_).norm();
  if (r < corner_radius) return 0.0;
  return std::pow(r, lambda_) * std::sin(lambda_ * angle(x));
}

void CornerSingularBasis::evaluate(const Vec2& x, const Vec2&, double, Derivatives what, BasisEvaluation& out) const {
  const Index n = size(), k = n - 1;  // row of g
  const bool grad = wants(what, Derivatives::gradients), hess = wants(what, Derivatives::hessians);
  out.values.resize(n);
  if (grad) out.gradients.setZero(n, 2);
  if (hess) out.hessians.setZero(n, 3);
  if (include_constant_) out.values[0] = 1.0;
  const double r = (x - corner_).norm();
  if (r < corner_radius) {
    out.values[k] = 0.0;
    return;
  }
  const double theta = angle(x);
  out.values[k] = std::pow(r, lambda_) * std::sin(lambda_ * theta);
  if (!grad) return;
  // g = Im F with F(z) = ζ^λ on the branch arg ζ = θ, ζ = (z − c) e^{−iθ0}. F is analytic off the
  // cut, so ∂x g = Im F', ∂y g = Re F', ∂xx g = Im F'', ∂xy g = Re F'', ∂yy g = −Im F'' with
  // F' = λ r^{λ−1} e^{i((λ−1)θ − θ0)},  F'' = λ(λ−1) r^{λ−2} e^{i((λ−2)θ − 2θ0)}.
  using Complex = std::complex<double>;
  // (std::polar needs a non-negative modulus and λ(λ−1) < 0 for λ < 1: multiply instead.)
  const Complex d1 = lambda_ * std::pow(r, lambda_ - 1.0) * std::polar(1.0, (lambda_ - 1.0) * theta - theta0_);
  out.gradients(k, 0) = d1.imag();
  out.gradients(k, 1) = d1.real();
  if (!hess) return;
  const Complex d2 = lambda_ * (lambda_ - 1.0) * std::pow(r, lambda_ - 2.0) *
                     std::polar(1.0, (lambda_ - 2.0) * theta - 2.0 * theta0_);
  out.hessians(k, 0) = d2.imag();
  out.hessians(k, 1) = d2.real();
  out.hessians(k, 2) = -d2.imag();
}

std::string CornerSingularBasis::name() const {
  std::ostringstream s;
  s << "corner_singular(exponent=" << lambda_ << ", constant=" << (include_constant_ ? "true" : "false") << ")";
  return s.str();
}

}  // namespace pum
