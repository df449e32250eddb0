#include "enrichment/harmonic_basis.hpp"

#include <complex>

#include "core/errors.hpp"

namespace pum {

HarmonicBasis::HarmonicBasis(int degree) : HarmonicBasis(0, degree) {}

HarmonicBasis::HarmonicBasis(int lowest, int degree) : degree_(degree), lowest_(lowest) {
  if (degree < 0 || degree > 10)
    throw InputError("enrichment.degree", "harmonic degree must be in 0..10, got " + std::to_string(degree));
  if (lowest < 0 || lowest > degree || (lowest > 0 && degree < 1))
    throw InputError("enrichment.degree", "the lowest harmonic degree must be in 0.." + std::to_string(degree) +
                                              ", got " + std::to_string(lowest));
}

void HarmonicBasis::evaluate(const Vec2 &x, const Vec2 &centre, double scale, Derivatives what,
                             BasisEvaluation &out) const {
  using Complex = std::complex<double>;
  const double inv = 1.0 / scale;
  const Complex w((x.x() - centre.x()) * inv, (x.y() - centre.y()) * inv);
  const Index n = size();
  const bool grad = wants(what, Derivatives::gradients), hess = wants(what, Derivatives::hessians);
  out.values.resize(n);
  if (grad) out.gradients.resize(n, 2);
  if (hess) out.hessians.resize(n, 3);
  // Function rows: the constant (lowest = 0) at row 0, then Re w^k, Im w^k for
  // k ≥ max(lowest, 1).
  const int first = std::max(lowest_, 1);
  const Index offset = lowest_ == 0 ? 1 : 0;
  if (lowest_ == 0) {
    out.values[0] = 1.0;
    if (grad) out.gradients.row(0).setZero();
    if (hess) out.hessians.row(0).setZero();
  }
  // Powers by repeated multiplication (no std::pow branch issues): w^k, and
  // with d/dz = (1/ρ) d/dw, f' = k w^{k−1}/ρ, f'' = k(k−1) w^{k−2}/ρ².
  Complex wk_2(0.0), wk_1(1.0), wk = w;  // w^{k−2}, w^{k−1}, w^k for k = 1
  for (int k = 1; k <= degree_; ++k) {
    if (k >= first) {
      const Index re = offset + 2 * (k - first), im = re + 1;
      out.values[re] = wk.real();
      out.values[im] = wk.imag();
      if (grad) {
        const Complex d = static_cast<double>(k) * inv * wk_1;
        out.gradients(re, 0) = d.real();
        out.gradients(re, 1) = -d.imag();  // Re(i f')
        out.gradients(im, 0) = d.imag();
        out.gradients(im, 1) = d.real();  // Im(i f')
      }
      if (hess) {
        const Complex dd = static_cast<double>(k * (k - 1)) * inv * inv * wk_2;
        out.hessians(re, 0) = dd.real();
        out.hessians(re, 1) = -dd.imag();
        out.hessians(re, 2) = -dd.real();
        out.hessians(im, 0) = dd.imag();
        out.hessians(im, 1) = dd.real();
        out.hessians(im, 2) = -dd.imag();
      }
    }
    wk_2 = wk_1;
    wk_1 = wk;
    wk *= w;
  }
}

}  // namespace pum
