#pragma once
// Integration points: a position and a weight (area or length measure already included).
#include <vector>

#include "core/types.hpp"

namespace pum {

struct QuadraturePoint {
  Vec2 x;
  double weight = 0.0;
};

/// A point on the boundary: weight is a length measure, normal the outward unit normal,
/// segment the index of the boundary segment it lies on (Domain::segments()).
struct BoundaryQuadraturePoint {
  Vec2 x;
  double weight = 0.0;
  Vec2 normal;
  Index segment = 0;
};

/// The points of one integration cell (a background cell, its clipped part, or a mesh element),
/// kept together so that neighbour searches and PU evaluations can be reused cell-wise.
struct QuadratureCell {
  Box bounds;
  std::vector<QuadraturePoint> points;
};

}  // namespace pum
