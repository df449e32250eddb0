#pragma once
// Harmonic polynomials for Laplace problems (Melenk & Babuška 1996; Fries & Matthies 2004, §5.8):
// with w = ((x − x_i) + i(y − y_i))/ρ_i,
//   {1, Re w, Im w, Re w², Im w², ..., Re w^p, Im w^p}   (2p + 1 functions).
// Each is harmonic, so a PU times this basis spends no unknowns on non-harmonic polynomials:
// 2p + 1 functions per node instead of (p+1)(p+2)/2 for the same order of approximation of
// harmonic solutions.
#include "enrichment/local_basis.hpp"

namespace pum {

class HarmonicBasis final : public LocalBasis {
 public:
  /// `degree` p in 0..10 (InputError "enrichment.degree"); p = 0 is the constant basis.
  explicit HarmonicBasis(int degree);

  int size() const override { return 2 * degree_ + 1; }
  /// `scale` ρ_i > 0 (length). Analytic derivatives through complex arithmetic: for analytic
  /// f(z), ∂x f = f', ∂y f = i f', ∂xx f = f'', ∂xy f = i f'', ∂yy f = −f''.
  void evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                BasisEvaluation& out) const override;
  std::string name() const override { return "harmonic(degree=" + std::to_string(degree_) + ")"; }
  int degree() const { return degree_; }

 private:
  int degree_;
};

}  // namespace pum
