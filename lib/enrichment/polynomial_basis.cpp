#include "enrichment/polynomial_basis.hpp"

#include <array>

#include "core/errors.hpp"

namespace pum {

namespace {

constexpr int max_degree = 10;

/// Values, first and second derivatives of the 1D family members 0..p at t.
struct Univariate {
  std::array<double, max_degree + 1> f{}, df{}, ddf{};
};

void univariate(PolynomialFamily family, int p, double t, Univariate& u) {
  u.f[0] = 1.0;
  u.df[0] = 0.0;
  u.ddf[0] = 0.0;
  if (p == 0) return;
  u.f[1] = t;
  u.df[1] = 1.0;
  u.ddf[1] = 0.0;
  for (int n = 1; n < p; ++n) {
    if (family == PolynomialFamily::monomial) {
      u.f[n + 1] = u.f[n] * t;
      u.df[n + 1] = (n + 1) * u.f[n];
      u.ddf[n + 1] = (n + 1) * u.df[n];
    } else {
      // Bonnet's recurrence (n+1) P_{n+1} = (2n+1) t P_n − n P_{n−1}, and its derivatives
      // P'_{n+1} = P'_{n−1} + (2n+1) P_n,  P''_{n+1} = P''_{n−1} + (2n+1) P'_n.
      u.f[n + 1] = ((2 * n + 1) * t * u.f[n] - n * u.f[n - 1]) / (n + 1);
      u.df[n + 1] = u.df[n - 1] + (2 * n + 1) * u.f[n];
      u.ddf[n + 1] = u.ddf[n - 1] + (2 * n + 1) * u.df[n];
    }
  }
}

}  // namespace

PolynomialBasis::PolynomialBasis(int degree, PolynomialFamily family, bool include_constant)
    : degree_(degree), family_(family), lowest_(include_constant ? 0 : 1) {
  if (degree < 0 || degree > max_degree)
    throw InputError("enrichment.degree", "polynomial degree must be in 0.." + std::to_string(max_degree) +
                                              ", got " + std::to_string(degree));
  if (degree == 0 && !include_constant)
    throw InputError("enrichment.degree", "a polynomial basis without the constant needs degree >= 1");
  for (int total = lowest_; total <= degree; ++total)
    for (int a = total; a >= 0; --a) exponents_.emplace_back(a, total - a);
}

PolynomialBasis PolynomialBasis::with_degrees(int lowest, int degree, PolynomialFamily family) {
  if (lowest < 0 || lowest > degree)
    throw InputError("enrichment.degree", "the lowest degree of a polynomial basis must be in 0.." +
                                              std::to_string(degree) + ", got " + std::to_string(lowest));
  PolynomialBasis basis(degree, family, true);
  basis.lowest_ = lowest;
  std::erase_if(basis.exponents_, [lowest](const std::pair<int, int>& e) { return e.first + e.second < lowest; });
  return basis;
}

void PolynomialBasis::evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                               BasisEvaluation& out) const {
  const double inv = 1.0 / scale;
  Univariate u, v;
  univariate(family_, degree_, (x.x() - centre.x()) * inv, u);
  univariate(family_, degree_, (x.y() - centre.y()) * inv, v);
  const Index k = size();
  out.values.resize(k);
  const bool grad = wants(what, Derivatives::gradients), hess = wants(what, Derivatives::hessians);
  if (grad) out.gradients.resize(k, 2);
  if (hess) out.hessians.resize(k, 3);
  for (Index m = 0; m < k; ++m) {
    const auto [a, b] = exponents_[static_cast<std::size_t>(m)];
    out.values[m] = u.f[a] * v.f[b];
    if (grad) {
      out.gradients(m, 0) = u.df[a] * v.f[b] * inv;
      out.gradients(m, 1) = u.f[a] * v.df[b] * inv;
    }
    if (hess) {
      const double inv2 = inv * inv;
      out.hessians(m, 0) = u.ddf[a] * v.f[b] * inv2;
      out.hessians(m, 1) = u.df[a] * v.df[b] * inv2;
      out.hessians(m, 2) = u.f[a] * v.ddf[b] * inv2;
    }
  }
}

std::string PolynomialBasis::name() const {
  return "polynomial(degree=" + std::to_string(degree_) +
         ", family=" + std::string(family_name(family_)) +
         (lowest_ <= 1 ? std::string(", constant=") + (lowest_ == 0 ? "true" : "false")
                       : ", lowest=" + std::to_string(lowest_)) +
         ")";
}

}  // namespace pum
