#pragma once
// Named analytic fields with derivatives: exact solutions, and the sources and boundary data
// derived from them (for −Δu = f: f = −(u_xx + u_yy)).
#include "core/types.hpp"

namespace pum {

enum class AnalyticFieldKind {
  polynomial,       ///< Σ_{a+b≤degree} x^a y^b with coefficient 1/(1+a+b) (a fixed, full polynomial)
  sin_sinh,         ///< sin(πx)·sinh(πy)/sinh(π): harmonic
  exponential,      ///< exp(−a·|x − centre|²): a smooth bump
  linear,           ///< a0 + a1 x + a2 y: the patch test field
};

struct AnalyticFieldParams {
  AnalyticFieldKind kind = AnalyticFieldKind::sin_sinh;
  int degree = 2;                 ///< polynomial
  double a = 10.0;                ///< exponential: sharpness
  Vec2 centre{0.5, 0.5};          ///< exponential centre
  double c0 = 1.0, c1 = 2.0, c2 = -3.0;  ///< linear: c0 + c1 x + c2 y
};

/// Value, gradient and Hessian (xx, xy, yy) of a field at a point.
struct FieldValue {
  double value = 0.0;
  Vec2 gradient{0.0, 0.0};
  Eigen::Vector3d hessian{0.0, 0.0, 0.0};
  double laplacian() const { return hessian[0] + hessian[2]; }
};

/// Throws InputError("exact.degree" | "exact.a" | "exact.centre" | "exact.c0".., ...) unless
/// 0 ≤ degree ≤ 20 (polynomial), a > 0 and finite (exponential), centre and c0..c2 finite.
void validate(const AnalyticFieldParams& params);

/// Value, gradient and Hessian of the field at x (2-vector, same length unit as the domain).
/// Validates params; throws InputError("x", ...) for a non-finite point or a value that
/// overflows there (sin_sinh far outside the unit square).
FieldValue evaluate(const AnalyticFieldParams& params, const Vec2& x);

}  // namespace pum
