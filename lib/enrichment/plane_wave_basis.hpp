#pragma once
// Plane waves for the Helmholtz equation (Melenk & Babuška 1996; Laghrouche & Bettess 2000;
// Fries & Matthies 2004, §5.7), kept real: over Q/2 directions d_q = (cos θ_q, sin θ_q),
// θ_q = θ₀ + 2πq/Q, q = 0..Q/2−1,
//   {cos(k d_q·(x − x_i)), sin(k d_q·(x − x_i))}                     (Q functions),
// which span the same space as the Q complex waves e^{i k d·(x − x_i)} over θ₀ + 2πq/Q,
// q = 0..Q−1 (the waves of d and −d are cos ± i sin of one phase). Each function solves
// −Δw − k²w = 0. Shifting the phase by x_i keeps the coefficients O(1) on every node.
#include <vector>

#include "enrichment/local_basis.hpp"

namespace pum {

class PlaneWaveBasis final : public LocalBasis {
 public:
  /// `directions` Q: even, 4..64; `k` > 0 finite (1/length); `theta0` finite (radians).
  /// InputError("enrichment.directions" | "enrichment.k" | "enrichment.theta0") otherwise.
  PlaneWaveBasis(int directions, double k, double theta0);

  /// Q: rows 2q and 2q + 1 are the cos and sin of direction q.
  int size() const override { return directions_; }
  /// `scale` is unused: the waves' length scale is 1/k.
  void evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                BasisEvaluation& out) const override;
  std::string name() const override;

  int directions() const { return directions_; }
  double wave_number() const { return k_; }
  double theta0() const { return theta0_; }

 private:
  int directions_;
  double k_, theta0_;
  std::vector<Vec2> d_;  ///< the Q/2 unit directions
};

}  // namespace pum
