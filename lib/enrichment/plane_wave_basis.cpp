#include "enrichment/plane_wave_basis.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "enrichment/enrichment_functions.hpp"

namespace pum {

PlaneWaveBasis::PlaneWaveBasis(int directions, double k, double theta0, int band_degree)
    : directions_(directions), k_(k), theta0_(theta0) {
  if (directions < 4 || directions > 64 || directions % 2 != 0)
    throw EnrichmentError("directions", directions, "an even integer 4..64");
  if (!(k > 0.0) || !std::isfinite(k)) throw EnrichmentError("k", k, "a positive finite wave number");
  if (!std::isfinite(theta0)) throw EnrichmentError("theta0", theta0, "a finite angle (radians)");
  if (band_degree < 0 || band_degree > max_band_degree)
    throw EnrichmentError("band_degree", band_degree, "an integer 0.." + std::to_string(max_band_degree));
  if (band_degree > 0) band_.emplace(band_degree, PolynomialFamily::legendre, true);
  for (int q = 0; q < directions / 2; ++q) {
    const double theta = theta0 + 2.0 * std::numbers::pi * q / directions;
    d_.emplace_back(std::cos(theta), std::sin(theta));
  }
}

void PlaneWaveBasis::evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                              BasisEvaluation& out) const {
  if (!band_) {
    evaluate_waves(x - centre, what, out);
    return;
  }
  // W_q·P_m: values W P, gradients ∇W P + W ∇P, Hessians H_W P + W H_P + ∇W ⊗ ∇P + ∇P ⊗ ∇W
  // (xx: 2 W_x P_x, xy: W_x P_y + W_y P_x, yy: 2 W_y P_y). The two factors are evaluated into
  // thread_local scratch (evaluate is const and called concurrently; their sizes are fixed per
  // basis, so nothing is reallocated after the first call of a size on a thread).
  thread_local BasisEvaluation w, p;
  evaluate_waves(x - centre, what, w);
  band_->evaluate(x, centre, scale, what, p);
  const bool grad = wants(what, Derivatives::gradients), hess = wants(what, Derivatives::hessians);
  const Index n = size(), q = directions_;
  out.values.resize(n);
  if (grad) out.gradients.resize(n, 2);
  if (hess) out.hessians.resize(n, 3);
  for (Index m = 0; m < band_->size(); ++m) {
    const double pm = p.values[m];
    out.values.segment(m * q, q) = pm * w.values;
    if (grad) {
      auto g = out.gradients.middleRows(m * q, q);
      g = pm * w.gradients;
      g += w.values * p.gradients.row(m);
    }
    if (hess) {  // (Hessians come with gradients)
      const double px = p.gradients(m, 0), py = p.gradients(m, 1);
      auto h = out.hessians.middleRows(m * q, q);
      h = pm * w.hessians;
      h += w.values * p.hessians.row(m);
      h.col(0) += 2.0 * px * w.gradients.col(0);
      h.col(1) += py * w.gradients.col(0) + px * w.gradients.col(1);
      h.col(2) += 2.0 * py * w.gradients.col(1);
    }
  }
}

void PlaneWaveBasis::evaluate_waves(const Vec2& r, Derivatives what, BasisEvaluation& out) const {
  const bool grad = wants(what, Derivatives::gradients), hess = wants(what, Derivatives::hessians);
  out.values.resize(directions_);
  if (grad) out.gradients.resize(directions_, 2);
  if (hess) out.hessians.resize(directions_, 3);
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
  s << "plane_wave(Q=" << directions_ << ", k=" << k_ << ", theta0=" << theta0_;
  if (band_) s << ", band_degree=" << band_->degree();
  s << ")";
  return s.str();
}

}  // namespace pum
