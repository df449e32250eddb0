#pragma once
// Harmonic polynomials for Laplace problems (Melenk & Babuška 1996; Fries & Matthies 2004, §5.8):
// with w = ((x − x_i) + i(y − y_i))/ρ_i,
//   {1, Re w, Im w, Re w², Im w², ..., Re w^p, Im w^p}   (2p + 1 functions).
// Each is harmonic, so a PU times this basis spends no unknowns on non-harmonic polynomials:
// 2p + 1 functions per node instead of (p+1)(p+2)/2 for the same order of approximation of
// harmonic solutions.
#include <algorithm>

#include "enrichment/local_basis.hpp"

namespace pum {

class HarmonicBasis final : public LocalBasis {
 public:
  /// `degree` p in 0..10 (InputError "enrichment.degree"); p = 0 is the constant basis.
  explicit HarmonicBasis(int degree);
  /// Only the functions of degree lowest..degree (Re w^k, Im w^k for k ≥ lowest; the constant
  /// only if lowest = 0): the hierarchical enrichment of a PU that reproduces degree lowest − 1.
  /// 0 ≤ lowest ≤ degree, lowest ≤ degree (InputError "enrichment.degree"); degree ≥ 1 if lowest ≥ 1.
  HarmonicBasis(int lowest, int degree);

  int size() const override { return 2 * (degree_ - std::max(lowest_, 1) + 1) + (lowest_ == 0 ? 1 : 0); }
  /// `scale` ρ_i > 0 (length). Analytic derivatives through complex arithmetic: for analytic
  /// f(z), ∂x f = f', ∂y f = i f', ∂xx f = f'', ∂xy f = i f'', ∂yy f = −f''.
  void evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                BasisEvaluation& out) const override;
  std::string name() const override {
    return "harmonic(degree=" + std::to_string(degree_) + (lowest_ > 0 ? ", lowest=" + std::to_string(lowest_) : "") + ")";
  }
  int degree() const { return degree_; }
  int lowest_degree() const { return lowest_; }

 private:
  int degree_;
  int lowest_ = 0;
};

}  // namespace pum
