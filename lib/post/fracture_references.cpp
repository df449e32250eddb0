#include "post/fracture_references.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/errors.hpp"

namespace pum {

double tada_edge_crack_factor(double r) {
  if (!(r > 0.0 && r <= 0.6))
    throw InputError("a_over_w", "Tada's edge-crack fit holds for 0 < a/W ≤ 0.6, got " + std::to_string(r));
  return 1.12 + r * (-0.231 + r * (10.55 + r * (-21.72 + r * 30.39)));
}

double edge_crack_k_i(double sigma, double a, double width) {
  return sigma * std::sqrt(std::numbers::pi * a) * tada_edge_crack_factor(a / width);
}

PlaneFactors inclined_centre_crack(double sigma, double a, double beta) {
  const double k0 = sigma * std::sqrt(std::numbers::pi * a), c = std::cos(beta), s = std::sin(beta);
  return {k0 * c * c, k0 * s * c};
}

}  // namespace pum
