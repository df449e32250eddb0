#pragma once
// Triangulation of simple polygons (no holes) for integration: a fan for convex polygons,
// ear clipping otherwise.
#include <array>
#include <vector>

#include "core/types.hpp"

namespace pum {

/// Triangles (counter-clockwise) covering the simple polygon `ring` (n vertices, open or closed,
/// either orientation; consecutive duplicates and collinear vertices allowed). Their areas sum to
/// the polygon's area; zero-area pieces are dropped. Throws NumericalError if the ring is not
/// simple enough for ear clipping to cover it (area mismatch > 1e-10 relative).
std::vector<std::array<Vec2, 3>> triangulate_simple_polygon(const std::vector<Vec2>& ring);

}  // namespace pum
