#include "enrichment/plane_wave_basis.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"

namespace pum {

PlaneWaveBasis::PlaneWaveBasis(int directions, double k, double theta0)
    : directions_(directions), k_(k), theta0_(theta0) {
  if (directions < 4 || directions > 64 || directions % 2 != 0)
    throw InputError("enrichment.directions", "expected an even integer 4..64, got " + std::to_string(directions));
  if (!(k > 0.0) || !std::isfinite(k))
    throw InputError("enrichment.k", "expected a positive finite wave number, got " + std::to_string(k));
  if (!std::isfinite(theta0)) throw InputError("enrichment.theta0", "expected a finite angle");
  for (int q = 0; q < directions / 2; ++q) {
    const double theta = theta0 + 2.0 * std::numbers::pi * q / directions;
    d_.emplace_back(std::cos(theta), std::sin(theta));
  }
}

void PlaneWaveBasis::evaluate(const Vec2& x, const Vec2& centre, double, Derivatives what,
                              BasisEvaluation& out) const {
  const bool grad = wants(what, Derivatives::gradients), hess = wants(what, Derivatives::hessians);
  out.values.resize(directions_);
  if (grad) out.gradients.resize(directions_, 2);
  if (hess) out.hessians.resize(directions_, 3);
  const Vec2 r = x - centre;
  const double kk = k_ * k_;
  for (std::size_t q = 0; q < d_.size(); ++q) {
    const Vec2& d = d_[q];
    const double phase = k_ * d.dot(r), c = std::cos(phase), s = std::sin(phase);
    const Index a = 2 * static_cast<Index>(q), b = a + 1;
    out.values[a] = c;
    out.values[b] = s;
    if (grad) {
      out.gradients.row(a) = (-k_ * s) * d.transpose();
      out.gradients.row(b) = (k_ * c) * d.transpose();
    }
    if (hess) {
      // ∂²/∂x_m∂x_n of cos/sin(k d·r) = −k² d_m d_n cos/sin.
      const Eigen::RowVector3d dd(d.x() * d.x(), d.x() * d.y(), d.y() * d.y());
      out.hessians.row(a) = (-kk * c) * dd;
      out.hessians.row(b) = (-kk * s) * dd;
    }
  }
}

std::string PlaneWaveBasis::name() const {
  std::ostringstream s;
  s << "plane_wave(Q=" << directions_ << ", k=" << k_ << ", theta0=" << theta0_ << ")";
  return s.str();
}

}  // namespace pum
