#pragma once
// Small computations on polygon rings and segments shared by geometry, quadrature, assembly and
// io: signed areas, point–segment projection, ring cleaning. A ring is an open list of vertices
// (the first is not repeated at the end), in either orientation unless stated.
#include <vector>

#include "core/types.hpp"

namespace pum {

/// Shoelace formula: the signed area of `ring` (#ring × 2 vertices, ≥ 0 of them) with the
/// cross products taken about `origin`, positive for counter-clockwise rings. About a point of
/// the ring (or near it) a small ring far from (0, 0) keeps its digits: about (0, 0) the terms
/// are ~|x|² and cancel to the area, losing log10(|x|²/area) digits.
double signed_area(const std::vector<Vec2>& ring, const Vec2& origin);

/// signed_area(ring, ring[0]) (0 for fewer than 3 vertices).
double signed_area(const std::vector<Vec2>& ring);

/// The point of segment [a, b] nearest x: point = a + t·(b − a), t ∈ [0, 1], and its distance to
/// x. A degenerate segment (a == b) gives t = 0.
struct SegmentProjection {
  Vec2 point;
  double t = 0.0;
  double distance = 0.0;
};
SegmentProjection project_to_segment(const Vec2& x, const Vec2& a, const Vec2& b);

enum class RingOrientation { keep, counter_clockwise, clockwise };

struct RingCleaning {
  /// Vertices closer than tolerance · extent (max-norm, extent the largest coordinate distance
  /// from the first vertex) to the previous kept vertex are repeats; 0: exact repeats only.
  double tolerance = 0.0;
  /// Also drop vertices within tolerance · extent of the line through their neighbours (with
  /// tolerance 0: exactly collinear ones), including spikes that turn back along it.
  bool drop_collinear = false;
  RingOrientation orientation = RingOrientation::keep;
};

/// `ring` without repeated vertices, a closing copy of the first vertex and (if asked) collinear
/// vertices, oriented as asked (a ring of zero area is left as it is). May return fewer than 3
/// vertices: the caller decides whether that is an error.
std::vector<Vec2> clean_ring(std::vector<Vec2> ring, const RingCleaning& options = {});

}  // namespace pum
