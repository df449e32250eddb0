#pragma once
// Weight (window) functions of Fries & Matthies 2004, §4.5, as functions of q = |x − x_i|/ρ_i,
// and their d-dimensional forms on circular and tensor-product supports.
#include <string>

#include "core/types.hpp"
#include "geometry/supports.hpp"

namespace pum {

enum class WeightKind {
  cubic_spline,    ///< 3rd-order spline, C²
  quartic_spline,  ///< 4th-order spline 1 − 6q² + 8q³ − 3q⁴, C²
  spline_2k,       ///< (1 − q²)^k, C^{k−1}
  singular,        ///< q^{−k} − 1, C⁰, infinite at the node (interpolating MLS)
  exponential1,    ///< exp(−(q/c)^{2k}), discontinuous at q = 1
  exponential2,    ///< shifted and scaled exp(−(q/c)^{2k}), C⁰
  exponential3,    ///< exp(1/(q² − 1)), C^∞
};

/// Which weight and its parameters (k for spline_2k, singular, exponential1/2; c for exponential1/2).
struct WeightParams {
  WeightKind kind = WeightKind::cubic_spline;
  int k = 1;
  double c = 0.4;
};

/// w(q), w'(q), w''(q) for q ≥ 0 (zero for q ≥ 1).
struct WeightValue {
  double w = 0.0, dw = 0.0, d2w = 0.0;
};

/// Throws InputError("pu.weight.k", ...) unless k ≥ 1 for the kinds that use k (spline_2k,
/// singular, exponential1/2), and InputError("pu.weight.c", ...) unless c is positive and finite
/// for exponential1/2. Parameters a kind does not use are not checked.
void validate(const WeightParams& params);

/// w(q), w'(q), w''(q) at q ≥ 0 (dimensionless). Zero for q ≥ 1 (the support is open).
/// singular at q = 0 returns w = +inf, w' = −inf, w'' = +inf (never NaN): callers treat a point
/// on the node as the Kronecker-delta limit. Does not validate (call validate() once up front).
WeightValue evaluate_weight(const WeightParams& params, double q);

/// w'(q)/q, with its limit w''(0) at q = 0 for the kinds with w'(0) = 0 (all but singular).
/// Evaluated from closed forms, so there is no cancellation for small q.
double weight_slope_over_q(const WeightParams& params, double q);

/// l such that w ∈ C^l on [0, ∞) including the support boundary q = 1 (−1: discontinuous).
/// The PU built from w has the same continuity (Fries & Matthies 2004, §4.5).
int weight_continuity(const WeightParams& params);

/// The highest derivative of a PU built from this weight that is continuous across support
/// boundaries: values (C^{-1}), gradients (C^0), hessians (C^1 or smoother).
Derivatives weight_smoothness(const WeightParams& params);

/// "cubic_spline", "quartic_spline", "spline_2k", "singular", "exponential1", ...
std::string to_string(WeightKind kind);

/// A node's weight w_i(x) as a function of x, with its gradient and Hessian in x.
/// Shapes: gradient (∂x, ∂y), hessian (∂xx, ∂xy, ∂yy), units 1/length and 1/length².
struct NodeWeight {
  double value = 0.0;
  Vec2 gradient = Vec2::Zero();
  Eigen::Vector3d hessian = Eigen::Vector3d::Zero();
};

/// A supplied argument of the weight, q_i(x) = d_i(x)/ρ_i, with its gradient and Hessian in x
/// (dimensionless, 1/length, 1/length²; Hessian as (∂xx, ∂xy, ∂yy)). A support-modification
/// criterion (pu/distance_criterion.hpp) provides d_i in place of |x − x_i|.
struct WeightArgument {
  double value = 0.0;
  Vec2 gradient = Vec2::Zero();
  Eigen::Vector3d hessian = Eigen::Vector3d::Zero();
};

/// The Euclidean argument q = |offset|/ρ with ∇q = n/ρ and ∇²q = (I − n nᵀ)/(ρ |offset|),
/// n = offset/|offset| (`offset` = x − x_i, `radius` = ρ_i); zero derivatives at offset 0, where
/// ∇²q does not exist. For building modified distances (DistanceCriterion) from s_0 = |x − x_i|.
WeightArgument euclidean_argument(const Vec2& offset, double radius, Derivatives what);

/// The 2D weight of one node on its support (Fries & Matthies 2004, §4.5):
///   circle:    w_i(x) = w(|x − x_i| / ρ_i),
///   rectangle: w_i(x) = w(|x − x_i|_x / ρ_i) · w(|x − x_i|_y / ρ_i)  (tensor product).
/// Both are smooth through x = x_i and through Δx = 0 because w'(0) = 0 for every kind but
/// singular; singular is accepted on circles only (its tensor product is infinite along the
/// whole lines Δx = 0 and Δy = 0, so it would not give the Kronecker delta).
class WeightFunction {
 public:
  /// Validates the parameters (InputError "pu.weight.k", "pu.weight.c", "pu.weight.kind").
  WeightFunction(WeightParams params, SupportShape shape);

  /// `offset` = x − x_i (length), `radius` = ρ_i > 0 (length). Fills what is asked for; the rest
  /// stays zero. Outside the open support everything is zero. At offset 0 the singular weight is
  /// +inf (never NaN); use is_at_node() first.
  NodeWeight evaluate(const Vec2& offset, double radius, Derivatives what) const;

  /// True where the singular weight makes the node dominate every other weight to machine
  /// precision, q^k ≤ ε (q = |x − x_i|/ρ_i): there a PU returns the Kronecker-delta limit.
  /// Always false for the other kinds.
  bool is_at_node(const Vec2& offset, double radius) const;

  /// The weight times a common factor for all nodes at x: for the singular weight
  /// c(x) = q_m(x)^k of a reference node m (the PUs pass the neighbour with the smallest q), so
  /// that w̃_m = 1 − q_m^k and w̃_i = q_m^k w_i stay bounded near x_m; for every other kind c = 1,
  /// i.e. evaluate(offset, radius, what). Shepard and MLS functions are unchanged by a common
  /// positive factor, and with it their derivatives near a singular node do not come from
  /// cancelling terms of size q^{−k−2}. `reference_offset` = x − x_m, `reference_radius` = ρ_m;
  /// `is_reference`: this node is m.
  NodeWeight evaluate_relative(const Vec2& offset, double radius, const Vec2& reference_offset,
                               double reference_radius, bool is_reference, Derivatives what) const;

  /// w(q(x)) for a supplied argument q (circle semantics: zero for q ≥ 1), by the chain rule
  /// ∇w = w'(q) ∇q, ∇²w = w''(q) ∇q ∇qᵀ + w'(q) ∇²q. With q = |x − x_i|/ρ_i this is
  /// evaluate(offset, radius, what) up to rounding (∇²q is singular at the node, so the supplied
  /// form is for modified distances; the offset form stays the fast path).
  NodeWeight evaluate(const WeightArgument& q, Derivatives what) const;
  /// evaluate_relative for supplied arguments: the common factor is c = q_m^k of the reference
  /// argument (singular weight only; every other kind returns evaluate(q, what)).
  NodeWeight evaluate_relative(const WeightArgument& q, const WeightArgument& reference_q, bool is_reference,
                               Derivatives what) const;
  /// is_at_node for a supplied q = d_i/ρ_i: q^k ≤ ε for the singular weight, else false.
  bool is_at_node(double q) const;

  const WeightParams& params() const { return params_; }
  SupportShape shape() const { return shape_; }

 private:
  WeightParams params_;
  SupportShape shape_;
};

/// The reference node m of evaluate_relative among the neighbours of x: for the singular weight
/// the neighbour with the smallest q, else the first. `local` indexes `nodes`; `at_node` is
/// is_at_node() for m, where a PU returns the Kronecker delta.
struct WeightReference {
  Index local = 0;
  Vec2 offset = Vec2::Zero();  ///< x − x_m
  double radius = 0.0;         ///< ρ_m
  bool at_node = false;
};
/// `nodes`: the neighbours of x (non-empty).
WeightReference weight_reference(const WeightFunction& weight, const Supports& supports, const Vec2& x,
                                 const std::vector<Index>& nodes);

}  // namespace pum
