#include "pu/weight_function.hpp"

#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace pum {

namespace {

bool uses_k(WeightKind kind) {
  return kind == WeightKind::spline_2k || kind == WeightKind::singular ||
         kind == WeightKind::exponential1 || kind == WeightKind::exponential2;
}

bool uses_c(WeightKind kind) {
  return kind == WeightKind::exponential1 || kind == WeightKind::exponential2;
}

// x^n for a small non-negative integer n (std::pow with a double exponent is slower and
// pow(0, 0) must be 1 here).
double ipow(double x, int n) {
  double r = 1.0;
  for (; n > 0; n >>= 1, x *= x)
    if (n & 1) r *= x;
  return r;
}

// Gaussian part g = exp(−(q/c)^{2k}) with g' / q and g'' (exponential 1 and 2 share it).
struct Gaussian {
  double g, slope_over_q, d2g;
};

Gaussian gaussian(double q, double c, int k) {
  const double t = q / c;
  const double t2km2 = ipow(t, 2 * k - 2);  // (q/c)^{2k−2}
  const double g = std::exp(-t2km2 * t * t);
  const double a = 2.0 * k / (c * c);
  // g' = −(2k/c)(q/c)^{2k−1} g,  g'/q = −(2k/c²)(q/c)^{2k−2} g,
  // g'' = −(2k/c²)(2k−1)(q/c)^{2k−2} g + (2k/c)²(q/c)^{4k−2} g.
  const double soq = -a * t2km2 * g;
  const double d2g = -a * (2 * k - 1) * t2km2 * g + a * a * c * c * t2km2 * t2km2 * t * t * g;
  return {g, soq, d2g};
}

// The reference node's weight times c: c · (q^{−k} − 1) = 1 − q^k (evaluate_relative).
NodeWeight reference_weight(const NodeWeight& c) {
  NodeWeight w;
  w.value = 1.0 - c.value;
  w.gradient = -c.gradient;
  w.hessian = -c.hessian;
  return w;
}

// c · g with the product rule (evaluate_relative for the other nodes).
NodeWeight scaled_weight(const NodeWeight& c, const NodeWeight& g, Derivatives what) {
  NodeWeight w;
  w.value = c.value * g.value;
  if (!wants(what, Derivatives::gradients)) return w;
  w.gradient = c.value * g.gradient + g.value * c.gradient;
  if (!wants(what, Derivatives::hessians)) return w;
  w.hessian = c.value * g.hessian + g.value * c.hessian +
              Eigen::Vector3d(2.0 * c.gradient.x() * g.gradient.x(),
                              c.gradient.x() * g.gradient.y() + c.gradient.y() * g.gradient.x(),
                              2.0 * c.gradient.y() * g.gradient.y());
  return w;
}

}  // namespace

void validate(const WeightParams& p) {
  if (uses_k(p.kind) && p.k < 1)
    throw InputError("pu.weight.k", "expected an integer k >= 1 for the " + to_string(p.kind) +
                                        " weight, got " + std::to_string(p.k));
  if (uses_c(p.kind) && !(p.c > 0.0 && std::isfinite(p.c)))
    throw InputError("pu.weight.c", "expected a positive finite c for the " + to_string(p.kind) +
                                        " weight, got " + std::to_string(p.c));
}

std::string to_string(WeightKind kind) {
  switch (kind) {
    case WeightKind::cubic_spline: return "cubic_spline";
    case WeightKind::quartic_spline: return "quartic_spline";
    case WeightKind::spline_2k: return "spline_2k";
    case WeightKind::singular: return "singular";
    case WeightKind::exponential1: return "exponential1";
    case WeightKind::exponential2: return "exponential2";
    case WeightKind::exponential3: return "exponential3";
  }
  return "unknown";
}

int weight_continuity(const WeightParams& p) {
  switch (p.kind) {
    case WeightKind::cubic_spline:
    case WeightKind::quartic_spline: return 2;
    case WeightKind::spline_2k: return p.k - 1;
    case WeightKind::singular: return 0;
    case WeightKind::exponential1: return -1;
    case WeightKind::exponential2: return 0;
    case WeightKind::exponential3: return std::numeric_limits<int>::max();
  }
  return -1;
}

Derivatives weight_smoothness(const WeightParams& p) {
  const int l = weight_continuity(p);
  if (l < 0) return Derivatives::values;
  if (l == 0) return Derivatives::gradients;
  return Derivatives::hessians;
}

// Fries & Matthies 2004, §4.5: the weight functions listed there, with their derivatives.
WeightValue evaluate_weight(const WeightParams& p, double q) {
  q = std::abs(q);
  if (!(q < 1.0)) return {};
  switch (p.kind) {
    case WeightKind::cubic_spline:
      if (q <= 0.5) return {2.0 / 3.0 - 4.0 * q * q + 4.0 * q * q * q, -8.0 * q + 12.0 * q * q, -8.0 + 24.0 * q};
      return {4.0 / 3.0 - 4.0 * q + 4.0 * q * q - 4.0 / 3.0 * q * q * q, -4.0 + 8.0 * q - 4.0 * q * q,
              8.0 - 8.0 * q};
    case WeightKind::quartic_spline:
      return {1.0 - 6.0 * q * q + 8.0 * q * q * q - 3.0 * q * q * q * q,
              -12.0 * q + 24.0 * q * q - 12.0 * q * q * q, -12.0 + 48.0 * q - 36.0 * q * q};
    case WeightKind::spline_2k: {
      const int k = p.k;
      const double u = 1.0 - q * q;
      const double ukm1 = ipow(u, k - 1);
      const double ukm2 = k >= 2 ? ipow(u, k - 2) : 0.0;
      return {ukm1 * u, -2.0 * k * q * ukm1, -2.0 * k * ukm1 + 4.0 * k * (k - 1) * q * q * ukm2};
    }
    case WeightKind::singular: {
      const int k = p.k;
      if (q == 0.0) {
        const double inf = std::numeric_limits<double>::infinity();
        return {inf, -inf, inf};
      }
      const double qmk = 1.0 / ipow(q, k);
      return {qmk - 1.0, -k * qmk / q, k * (k + 1) * qmk / (q * q)};
    }
    case WeightKind::exponential1: {
      const Gaussian g = gaussian(q, p.c, p.k);
      return {g.g, g.slope_over_q * q, g.d2g};
    }
    case WeightKind::exponential2: {
      // (g − g(1)) / (1 − g(1)); expm1 keeps 1 − g(1) accurate when c is large.
      const Gaussian g = gaussian(q, p.c, p.k);
      const double s = ipow(1.0 / p.c, 2 * p.k);
      const double g1 = std::exp(-s), denom = -std::expm1(-s);
      return {(g.g - g1) / denom, g.slope_over_q * q / denom, g.d2g / denom};
    }
    case WeightKind::exponential3: {
      // exp(1/(q² − 1)); u = (q − 1)(q + 1) avoids cancellation near q = 1.
      const double u = (q - 1.0) * (q + 1.0);
      const double w = std::exp(1.0 / u);
      if (w == 0.0) return {};  // underflow near q = 1: w and all derivatives vanish there
      const double u2 = u * u;
      return {w, -2.0 * q / u2 * w, w * (-2.0 / u2 + 8.0 * q * q / (u2 * u) + 4.0 * q * q / (u2 * u2))};
    }
  }
  return {};
}

double weight_slope_over_q(const WeightParams& p, double q) {
  q = std::abs(q);
  if (!(q < 1.0)) return 0.0;
  switch (p.kind) {
    case WeightKind::cubic_spline:
      if (q <= 0.5) return -8.0 + 12.0 * q;
      return (-4.0 + 8.0 * q - 4.0 * q * q) / q;
    case WeightKind::quartic_spline: return -12.0 + 24.0 * q - 12.0 * q * q;
    case WeightKind::spline_2k: return -2.0 * p.k * ipow(1.0 - q * q, p.k - 1);
    case WeightKind::singular:
      if (q == 0.0) return -std::numeric_limits<double>::infinity();
      return -p.k / (ipow(q, p.k) * q * q);
    case WeightKind::exponential1: return gaussian(q, p.c, p.k).slope_over_q;
    case WeightKind::exponential2: {
      const double s = ipow(1.0 / p.c, 2 * p.k);
      return gaussian(q, p.c, p.k).slope_over_q / -std::expm1(-s);
    }
    case WeightKind::exponential3: {
      const double u = (q - 1.0) * (q + 1.0);
      const double w = std::exp(1.0 / u);
      if (w == 0.0) return 0.0;
      return -2.0 / (u * u) * w;
    }
  }
  return 0.0;
}

WeightFunction::WeightFunction(WeightParams params, SupportShape shape)
    : params_(params), shape_(shape) {
  validate(params_);
  if (params_.kind == WeightKind::singular && shape_ == SupportShape::rectangle)
    throw InputError("pu.weight.kind",
                     "the singular weight needs circular supports: its tensor product is infinite "
                     "along the whole lines through the node, not only at the node");
}

bool WeightFunction::is_at_node(const Vec2& offset, double radius) const {
  if (params_.kind != WeightKind::singular) return false;
  const double q = offset.norm() / radius;
  return ipow(q, params_.k) <= std::numeric_limits<double>::epsilon();
}

NodeWeight WeightFunction::evaluate(const Vec2& offset, double radius, Derivatives what) const {
  NodeWeight out;
  const double inv_r = 1.0 / radius;
  if (shape_ == SupportShape::circle) {
    const double r = offset.norm();
    const double q = r * inv_r;
    if (!(q < 1.0)) return out;
    const WeightValue v = evaluate_weight(params_, q);
    out.value = v.w;
    if (!wants(what, Derivatives::gradients)) return out;
    // ∇w = w'(q) d/(rρ) = (w'(q)/q) d/ρ²: no division by r, exact at the node.
    const double soq = weight_slope_over_q(params_, q);
    const double s = soq * inv_r * inv_r;
    out.gradient = s * offset;
    if (!wants(what, Derivatives::hessians)) return out;
    // ∇²w = (w'/q)/ρ² I + (w'' − w'/q)/ρ² n nᵀ, n = d/r; the second term vanishes at r = 0.
    double a = 0.0;
    Vec2 n = Vec2::Zero();
    if (r > 0.0) {
      a = (v.d2w - soq) * inv_r * inv_r;
      n = offset / r;
    }
    out.hessian = Eigen::Vector3d(s + a * n.x() * n.x(), a * n.x() * n.y(), s + a * n.y() * n.y());
    return out;
  }
  // Tensor product f(a) f(b), f(t) = w(|t|): f'(t) = sign(t) w'(|t|), f''(t) = w''(|t|).
  const double a = offset.x() * inv_r, b = offset.y() * inv_r;
  if (!(std::abs(a) < 1.0 && std::abs(b) < 1.0)) return out;
  const WeightValue wa = evaluate_weight(params_, a), wb = evaluate_weight(params_, b);
  out.value = wa.w * wb.w;
  if (!wants(what, Derivatives::gradients)) return out;
  const double sa = a > 0.0 ? 1.0 : (a < 0.0 ? -1.0 : 0.0);
  const double sb = b > 0.0 ? 1.0 : (b < 0.0 ? -1.0 : 0.0);
  const double fa1 = sa * wa.dw * inv_r, fb1 = sb * wb.dw * inv_r;
  out.gradient = Vec2(fa1 * wb.w, wa.w * fb1);
  if (!wants(what, Derivatives::hessians)) return out;
  out.hessian = Eigen::Vector3d(wa.d2w * inv_r * inv_r * wb.w, fa1 * fb1, wa.w * wb.d2w * inv_r * inv_r);
  return out;
}

NodeWeight WeightFunction::evaluate_relative(const Vec2& offset, double radius, const Vec2& reference_offset,
                                             double reference_radius, bool is_reference, Derivatives what) const {
  if (params_.kind != WeightKind::singular) return evaluate(offset, radius, what);
  // c = q^k as a radial function of x (circle supports only): c'/q = k q^{k−2},
  // c'' − c'/q = k(k−2) q^{k−2}; the same gradient and Hessian formulas as in evaluate().
  const int k = params_.k;
  const double inv_r = 1.0 / reference_radius;
  const double r = reference_offset.norm(), q = r * inv_r;
  NodeWeight c;
  c.value = ipow(q, k);
  if (wants(what, Derivatives::gradients) && q > 0.0) {
    const double qkm2 = c.value / (q * q);
    const double soq = k * qkm2 * inv_r * inv_r;
    c.gradient = soq * reference_offset;
    const double a = k * (k - 2) * qkm2 * inv_r * inv_r;
    const Vec2 n = reference_offset / r;
    c.hessian = Eigen::Vector3d(soq + a * n.x() * n.x(), a * n.x() * n.y(), soq + a * n.y() * n.y());
  }
  if (is_reference) return reference_weight(c);
  return scaled_weight(c, evaluate(offset, radius, what), what);
}

bool WeightFunction::is_at_node(double q) const {
  return params_.kind == WeightKind::singular && ipow(q, params_.k) <= std::numeric_limits<double>::epsilon();
}

NodeWeight WeightFunction::evaluate(const WeightArgument& q, Derivatives what) const {
  NodeWeight out;
  if (!(q.value < 1.0)) return out;
  const WeightValue v = evaluate_weight(params_, q.value);
  out.value = v.w;
  if (!wants(what, Derivatives::gradients)) return out;
  out.gradient = v.dw * q.gradient;
  if (!wants(what, Derivatives::hessians)) return out;
  const Vec2& g = q.gradient;
  out.hessian = v.d2w * Eigen::Vector3d(g.x() * g.x(), g.x() * g.y(), g.y() * g.y()) + v.dw * q.hessian;
  return out;
}

NodeWeight WeightFunction::evaluate_relative(const WeightArgument& q, const WeightArgument& reference_q,
                                             bool is_reference, Derivatives what) const {
  if (params_.kind != WeightKind::singular) return evaluate(q, what);
  // c = q_m^k by the chain rule: ∇c = k q_m^{k−1} ∇q_m, ∇²c = k(k−1) q_m^{k−2} ∇q_m ∇q_mᵀ + k q_m^{k−1} ∇²q_m.
  const int k = params_.k;
  const double qm = reference_q.value;
  NodeWeight c;
  c.value = ipow(qm, k);
  if (wants(what, Derivatives::gradients)) {
    const double d1 = k * ipow(qm, k - 1), d2 = k >= 2 ? k * (k - 1) * ipow(qm, k - 2) : 0.0;
    const Vec2& g = reference_q.gradient;
    c.gradient = d1 * g;
    c.hessian = d2 * Eigen::Vector3d(g.x() * g.x(), g.x() * g.y(), g.y() * g.y()) + d1 * reference_q.hessian;
  }
  if (is_reference) return reference_weight(c);
  return scaled_weight(c, evaluate(q, what), what);
}

WeightArgument euclidean_argument(const Vec2& offset, double radius, Derivatives what) {
  WeightArgument q;
  const double r = offset.norm(), inv_r = 1.0 / radius;
  q.value = r * inv_r;
  if (!wants(what, Derivatives::gradients) || r == 0.0) return q;
  const Vec2 n = offset / r;
  q.gradient = n * inv_r;
  q.hessian = Eigen::Vector3d(1.0 - n.x() * n.x(), -n.x() * n.y(), 1.0 - n.y() * n.y()) * (inv_r / r);
  return q;
}

WeightReference weight_reference(const WeightFunction& weight, const Supports& supports, const Vec2& x,
                                 const std::vector<Index>& nodes) {
  WeightReference ref;
  if (weight.params().kind == WeightKind::singular) {
    double qmin = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < nodes.size(); ++a) {
      const std::size_t i = static_cast<std::size_t>(nodes[a]);
      const double q = (x - supports.nodes.points[i]).norm() / supports.radius[i];
      if (q < qmin) qmin = q, ref.local = static_cast<Index>(a);
    }
  }
  const std::size_t m = static_cast<std::size_t>(nodes[static_cast<std::size_t>(ref.local)]);
  ref.offset = x - supports.nodes.points[m];
  ref.radius = supports.radius[m];
  ref.at_node = weight.is_at_node(ref.offset, ref.radius);
  return ref;
}

}  // namespace pum
