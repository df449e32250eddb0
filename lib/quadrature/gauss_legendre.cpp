#include "quadrature/gauss_legendre.hpp"

#include <cmath>
#include <numbers>

#include "core/errors.hpp"

namespace pum {

namespace {

// P_n(x) and P_n'(x) by the three-term recurrence (k+1) P_{k+1} = (2k+1) x P_k − k P_{k−1}.
void legendre(Index n, double x, double& p, double& dp) {
  double p0 = 1.0, p1 = x;
  if (n == 0) {
    p = 1.0;
    dp = 0.0;
    return;
  }
  for (Index k = 1; k < n; ++k) {
    const double p2 = ((2.0 * k + 1.0) * x * p1 - k * p0) / (k + 1.0);
    p0 = p1;
    p1 = p2;
  }
  p = p1;
  dp = n * (x * p1 - p0) / (x * x - 1.0);
}

}  // namespace

GaussRule1D gauss_legendre(Index n) {
  if (n < 1) throw InputError("n", "expected at least 1 Gauss point, got " + std::to_string(n));
  GaussRule1D rule;
  rule.nodes.assign(static_cast<size_t>(n), 0.0);
  rule.weights.assign(static_cast<size_t>(n), 0.0);
  // Compute the upper half (roots in (0, 1)) and mirror them so that the rule is exactly symmetric.
  for (Index i = 0; i < (n + 1) / 2; ++i) {
    // Tricomi's initial guess for the (i+1)-th largest root.
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double p = 0.0, dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      legendre(n, x, p, dp);
      const double dx = p / dp;
      x -= dx;
      if (std::abs(dx) < 1e-15) {  // quadratic convergence: one more step reaches the last bit
        legendre(n, x, p, dp);
        x -= p / dp;
        break;
      }
    }
    legendre(n, x, p, dp);
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    const size_t hi = static_cast<size_t>(n - 1 - i);
    const size_t lo = static_cast<size_t>(i);
    if (hi == lo) x = 0.0;  // middle node of odd n
    rule.nodes[hi] = x;
    rule.nodes[lo] = -x;
    rule.weights[hi] = w;
    rule.weights[lo] = w;
  }
  return rule;
}

Index gauss_points_for_degree(int degree) { return degree <= 0 ? 1 : (degree + 2) / 2; }

void append_tensor_rule(const Box& box, const GaussRule1D& rule, std::vector<QuadraturePoint>& out) {
  const Vec2 centre = 0.5 * (box.lo + box.hi);
  const Vec2 half = 0.5 * (box.hi - box.lo);
  const double jac = half.x() * half.y();
  for (Index j = 0; j < rule.size(); ++j) {
    for (Index i = 0; i < rule.size(); ++i) {
      QuadraturePoint q;
      q.x = Vec2(centre.x() + half.x() * rule.nodes[i], centre.y() + half.y() * rule.nodes[j]);
      q.weight = jac * rule.weights[i] * rule.weights[j];
      out.push_back(q);
    }
  }
}

void append_segment_rule(const Vec2& a, const Vec2& b, const GaussRule1D& rule,
                         std::vector<QuadraturePoint>& out) {
  const Vec2 centre = 0.5 * (a + b);
  const Vec2 half = 0.5 * (b - a);
  const double jac = half.norm();
  for (Index i = 0; i < rule.size(); ++i) out.push_back({centre + rule.nodes[i] * half, jac * rule.weights[i]});
}

}  // namespace pum
