#pragma once
// Weight (window) functions of Fries & Matthies 2004, §4.5, as functions of q = |x − x_i|/ρ_i,
// and their d-dimensional forms on circular and tensor-product supports.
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

}  // namespace pum
