#pragma once
// Gauss–Legendre rules on [−1, 1] and their tensor products on boxes.
#include <vector>

#include "core/types.hpp"
#include "quadrature/quadrature_point.hpp"

namespace pum {

/// n nodes (ascending, exactly antisymmetric: nodes[i] = −nodes[n−1−i]) and positive weights
/// (summing to 2) of the n-point Gauss–Legendre rule on [−1, 1], exact for degree 2n − 1.
struct GaussRule1D {
  std::vector<double> nodes;
  std::vector<double> weights;
  Index size() const { return static_cast<Index>(nodes.size()); }
};

/// The n-point rule (n ≥ 1, else InputError("n")), nodes by Newton's method on the Legendre
/// three-term recurrence to the last bit (relative error of nodes and weights ~1e-16).
GaussRule1D gauss_legendre(Index n);

/// Points per direction for exactness up to polynomial degree `degree` ≥ 0: ⌈(degree + 1)/2⌉.
Index gauss_points_for_degree(int degree);

/// Appends the tensor rule rule × rule mapped to the box (weights include the box area).
void append_tensor_rule(const Box& box, const GaussRule1D& rule, std::vector<QuadraturePoint>& out);

/// Appends the rule mapped to the segment a → b (weights include the length |b − a|).
void append_segment_rule(const Vec2& a, const Vec2& b, const GaussRule1D& rule,
                         std::vector<QuadraturePoint>& out);

}  // namespace pum
