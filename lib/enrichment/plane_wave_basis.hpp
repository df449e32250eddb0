#pragma once
// Plane waves for the Helmholtz equation (Melenk & Babuška 1996; Laghrouche & Bettess 2000;
// Fries & Matthies 2004, §5.7), kept real: over Q/2 directions d_q = (cos θ_q, sin θ_q),
// θ_q = θ₀ + 2πq/Q, q = 0..Q/2−1,
//   {cos(k d_q·(x − x_i)), sin(k d_q·(x − x_i))}                     (Q functions),
// which span the same space as the Q complex waves e^{i k d·(x − x_i)} over θ₀ + 2πq/Q,
// q = 0..Q−1 (the waves of d and −d are cos ± i sin of one phase). Each function solves
// −Δw − k²w = 0. Shifting the phase by x_i keeps the coefficients O(1) on every node.
//
// Wave-band bases (band degree B = 1, 2): every wave W_q times every Legendre product P_a(ξ)P_b(η),
// a + b ≤ B, ξ = (x − x_i)/ρ_i, η = (y − y_i)/ρ_i (PolynomialBasis(B, legendre), the polynomial
// kind's functions): W_q·P_ab, Q·(B+1)(B+2)/2 functions. They no longer solve Helmholtz one by one,
// but the local space now holds waves whose amplitude varies linearly (B = 1) or quadratically
// across the support, which a wave off every basis direction needs (its phase error is linear in
// x − x_i). B = 0 is the plain basis above, evaluated by the same code (bit-identical).
#include <optional>
#include <vector>

#include "enrichment/local_basis.hpp"
#include "enrichment/polynomial_basis.hpp"

namespace pum {

class PlaneWaveBasis final : public LocalBasis {
 public:
  static constexpr int max_band_degree = 2;

  /// `directions` Q: even, 4..64; `k` > 0 finite (1/length); `theta0` finite (radians);
  /// `band_degree` B in 0..2. EnrichmentError ("directions" | "k" | "theta0" |
  /// "band_degree", an InputError) otherwise.
  PlaneWaveBasis(int directions, double k, double theta0, int band_degree = 0);

  /// Q·(B+1)(B+2)/2: row m·Q + 2q (+ 1) is the cos (sin) of direction q times Legendre product m
  /// of PolynomialBasis(B, legendre) (m = 0: the constant, so the first Q rows are the plain waves).
  int size() const override { return directions_ * bands(); }
  /// `scale` ρ_i scales the Legendre factor only (B = 0: unused; the waves' length scale is 1/k).
  /// Gradients and Hessians of the products by the product rule.
  void evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                BasisEvaluation& out) const override;
  std::string name() const override;

  int directions() const { return directions_; }
  double wave_number() const { return k_; }
  double theta0() const { return theta0_; }
  int band_degree() const { return band_ ? band_->degree() : 0; }

 private:
  /// (B+1)(B+2)/2: the number of Legendre factors.
  int bands() const { return band_ ? band_->size() : 1; }
  /// The Q plain waves at r = x − x_i.
  void evaluate_waves(const Vec2& r, Derivatives what, BasisEvaluation& out) const;

  int directions_;
  double k_, theta0_;
  std::vector<Vec2> d_;  ///< the Q/2 unit directions
  std::optional<PolynomialBasis> band_;  ///< the Legendre factors (B ≥ 1 only)
};

}  // namespace pum
