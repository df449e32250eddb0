#include "fracture/growth_criteria.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"

namespace pum {

double max_hoop_stress_angle(double k_i, double k_ii) {
  if (k_ii == 0.0) return 0.0;
  const double root = std::sqrt(k_i * k_i + 8.0 * k_ii * k_ii);
  // (K_I − root)/(4K_II) = −2K_II/(K_I + root): no cancellation for small K_II/K_I.
  const double sum = k_i + root;
  if (sum > 0.0) return -2.0 * std::atan(2.0 * k_ii / sum);
  return 2.0 * std::atan((k_i - root) / (4.0 * k_ii));
}

KinkFactors kink_factors(double k_i, double k_ii, double theta) {
  const double pi = std::numbers::pi, c = std::cos(theta), s = std::sin(theta);
  const double g = 4.0 / (3.0 + c * c) * std::pow((1.0 - theta / pi) / (1.0 + theta / pi), theta / (2.0 * pi));
  return {g * (k_i * c - 1.5 * k_ii * s), g * (k_ii * c + 0.5 * k_i * s)};
}

namespace {

/// G(θ)·E' of an opening kink (k_I(θ) ≥ 0); −1 for a kink that would close.
double release(double k_i, double k_ii, double theta) {
  const KinkFactors k = kink_factors(k_i, k_ii, theta);
  return k.k_i >= 0.0 ? k.k_i * k.k_i + k.k_ii * k.k_ii : -1.0;
}

}  // namespace

double max_energy_release_rate_angle(double k_i, double k_ii) {
  if (k_ii == 0.0 && k_i >= 0.0) return 0.0;
  const double pi = std::numbers::pi;
  constexpr int n = 720;
  int best = 1;
  double g_best = -1.0;
  for (int k = 1; k < n; ++k) {
    const double theta = -pi + 2.0 * pi * k / n;
    const double g = release(k_i, k_ii, theta);
    if (g > g_best) g_best = g, best = k;
  }
  if (!(g_best > 0.0)) return 0.0;  // no opening kink (K_I ≤ 0, K_II = 0)
  // Golden sections on the bracket around the best scan point (G is smooth and unimodal there).
  double a = -pi + 2.0 * pi * (best - 1) / n, b = -pi + 2.0 * pi * (best + 1) / n;
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - r * (b - a), x2 = a + r * (b - a);
  double g1 = release(k_i, k_ii, x1), g2 = release(k_i, k_ii, x2);
  while (b - a > 1e-13) {
    if (g1 > g2) {
      b = x2, x2 = x1, g2 = g1;
      x1 = b - r * (b - a), g1 = release(k_i, k_ii, x1);
    } else {
      a = x1, x1 = x2, g1 = g2;
      x2 = a + r * (b - a), g2 = release(k_i, k_ii, x2);
    }
  }
  return 0.5 * (a + b);
}

GrowthDirection growth_direction(DirectionCriterion criterion, double k_i, double k_ii) {
  GrowthDirection d;
  if (criterion != DirectionCriterion::max_energy_release_rate) {
    d.theta = max_hoop_stress_angle(k_i, k_ii);
    // σ_θθ of the singular field at θ_c, as a mode-I factor.
    const double h = 0.5 * d.theta;
    d.k_eq = std::cos(h) * (k_i * std::cos(h) * std::cos(h) - 1.5 * k_ii * std::sin(d.theta));
  } else {
    d.theta = max_energy_release_rate_angle(k_i, k_ii);
    d.k_eq = std::sqrt(std::max(release(k_i, k_ii, d.theta), 0.0));
  }
  return d;
}

double ParisLaw::rate(double delta_k) const {
  if (!(c > 0.0) || !(m > 0.0)) throw InputError("paris", "expected C > 0 and m > 0");
  return delta_k > 0.0 ? c * std::pow(delta_k, m) : 0.0;
}

std::vector<double> scaled_increments(const std::vector<double>& rates, double da) {
  const double top = rates.empty() ? 0.0 : *std::max_element(rates.begin(), rates.end());
  std::vector<double> out(rates.size(), 0.0);
  if (!(top > 0.0)) return out;
  for (std::size_t k = 0; k < rates.size(); ++k) out[k] = da * std::max(rates[k], 0.0) / top;
  return out;
}

}  // namespace pum
