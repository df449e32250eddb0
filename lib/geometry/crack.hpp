#pragma once
// Cracks as polylines in Ω (Fries & Matthies 2004, §6.4.4): the geometry the crack enrichments
// (enrichment/heaviside_enrichment.hpp, enrichment/crack_tip_enrichment.hpp) and their node
// selection (enrichment/crack_selection.hpp) are built from.
//
// A crack is a polyline x_0, ..., x_n (n ≥ 1 segments, length units) from its start x_0 to its
// end x_n. An end strictly inside Ω is a crack tip; an end on ∂Ω is where an edge crack leaves the
// boundary (not a tip). Its two faces are the boundary part "crack:K" (traction-free by default).
//
// Level sets (Stolarska et al. 2001, as in Fries & Matthies §6.4.4):
//  * φ(x), the normal signed distance: |φ| is the distance from x to the polyline, its sign the
//    side. The side is that of the nearest feature: nearest point inside segment k — the sign of
//    (x_{k+1} − x_k) × (x − x_k) (left of the crack's direction is +); nearest point a kink x_k —
//    the sign of (x − x_k)·(n_{k−1} + n_k) with the two segments' left unit normals (the
//    pseudo-normal: continuous across the Voronoi boundaries of the features); nearest point an
//    end — the side of the line of the end segment. A straight crack therefore gives exactly the
//    half-plane side of its line, beyond its ends too. side(x) = +1 for φ ≥ 0 (points ON the crack
//    count as the + side), −1 for φ < 0.
//  * per tip, the frame (CrackTip): origin the tip, e1 the direction of extension (the last
//    segment's direction, out of the crack), e2 = e1 turned by +90°; ψ = (x − tip)·e1 (tangential
//    signed distance, < 0 behind the tip), and the polar coordinates r = |x − tip|,
//    θ = atan2((x − tip)·e2, ψ) ∈ (−π, π]: for a straight crack the cut of θ is the crack (and its
//    straight extension beyond the other end). On the cut itself (e2-coordinate exactly 0, ψ < 0)
//    θ = +π, the + side as for φ. For a kinked crack the straight backward ray leaves the crack at
//    the first kink; there θ is continued across the ray and cut along the crack instead: where the
//    segment from the tip to x crosses the crack beyond the kink an odd number of times (the crack's
//    "shadow" seen from the tip), θ −= 2π·sign(θ), so θ ∈ (−2π, 2π) and the branch functions
//    (in the frame of the last segment) are continuous except across the crack — and across the
//    ray from the tip through the crack's far end, beyond that end (outside Ω for an edge crack;
//    for an interior crack a cut has to go somewhere past the other tip).
//
// Geometric predicates are evaluated in double precision: exact for coordinates whose cross
// products round exactly (integers, short binary fractions), to rounding otherwise. Where a
// region is involved, a point within 1e-12 of the region's size from its boundary counts as on the
// boundary, so that grid coordinates like −1 + 2·4/9 that miss a line by an ulp still touch it.
#include <array>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/types.hpp"
#include "geometry/domain.hpp"

namespace pum {

/// Bad crack geometry: crack `crack` (index in the problem, −1 unknown), point `point` of its
/// polyline (−1: the crack as a whole). path() is "points" or "points.J"; io puts
/// "cracks.K." in front. An InputError, so one that escapes still reads as bad input (exit 2).
class CrackError : public InputError {
 public:
  CrackError(int crack, int point, std::string detail);
  const std::string& detail() const { return detail_; }
  int crack;
  int point;

 private:
  std::string detail_;
};

enum class CrackEnd { start, end };

/// Polar coordinates about a tip in its frame: r (length units) and θ ∈ (−π, π] (radians).
struct TipPolar {
  double r = 0.0;
  double theta = 0.0;
};

/// The frame of one crack tip (see the file comment).
struct CrackTip {
  Vec2 point{0.0, 0.0};
  Vec2 direction{1.0, 0.0};  ///< e1, unit: the direction in which the crack would extend
  /// The crack beyond the tip's own segment: its vertices from the first kink to the far end
  /// (empty for a straight crack), for the cut of θ (file comment).
  std::vector<Vec2> beyond{};
  /// (ψ, e2-coordinate) = ((x − point)·e1, (x − point)·e2).
  Vec2 local(const Vec2& x) const;
  /// r and θ; at the tip itself (r = 0) θ = 0; on the backward ray θ = +π; θ continued into
  /// (−2π, 2π) in the shadow of a kinked crack.
  TipPolar polar(const Vec2& x) const;
  /// The tangential level set ψ(x) = (x − point)·e1.
  double tangential_distance(const Vec2& x) const { return local(x).x(); }
};

/// The part of a crack strictly inside an open region: arc lengths `from` < `to` along the
/// polyline (0 at its start), and whether each end of the piece is an end of the crack lying
/// inside the region (else that end of the piece is on the region's boundary).
struct CrackPiece {
  double from = 0.0;
  double to = 0.0;
  bool from_crack_end = false;
  bool to_crack_end = false;
};

class Crack {
 public:
  /// `points`: ≥ 2 finite points; no zero-length segment, no two segments meeting other than
  /// consecutive ones at their common point, no segment folding back onto the previous one.
  /// `tips`: whether the start / the end is a tip (false: it lies on ∂Ω). `index` names the crack
  /// in errors. Throws CrackError.
  explicit Crack(std::vector<Vec2> points, std::array<bool, 2> tips = {true, true}, int index = 0);

  const std::vector<Vec2>& points() const { return points_; }
  Index segment_count() const { return static_cast<Index>(points_.size()) - 1; }
  double length() const { return arc_.back(); }
  /// Arc length at point k of the polyline.
  double arc_length(Index k) const { return arc_[static_cast<std::size_t>(k)]; }
  bool is_tip(CrackEnd end) const { return tips_[end == CrackEnd::start ? 0 : 1]; }
  /// The frame at an end (whether or not it is a tip): the end point and the direction out of the
  /// crack along its end segment.
  CrackTip frame(CrackEnd end) const;
  /// The ends that are tips, start first.
  std::vector<CrackEnd> tip_ends() const;

  /// φ(x): signed distance to the polyline, sign by the nearest-feature rule (file comment).
  double signed_distance(const Vec2& x) const;
  /// +1 where φ ≥ 0 (on the crack too), −1 where φ < 0.
  int side(const Vec2& x) const { return signed_distance(x) >= 0.0 ? 1 : -1; }
  /// Distance from x to the polyline.
  double distance(const Vec2& x) const;

  /// The pieces of the crack inside the open disc |x − centre| < radius, the open box, or the
  /// open polygon `ring` (≥ 3 vertices, either orientation, simple, possibly non-convex), in
  /// ascending arc length; consecutive segments' pieces that meet at a kink inside the region are
  /// one piece. Touching the boundary (within the tolerance of the file comment) is not inside.
  std::vector<CrackPiece> pieces_in_circle(const Vec2& centre, double radius) const;
  std::vector<CrackPiece> pieces_in_box(const Box& box) const;
  std::vector<CrackPiece> pieces_in_polygon(const std::vector<Vec2>& ring) const;

  /// Whether the pieces split their region: some piece reaches the region's boundary at both of
  /// its ends, counting an end of the crack on ∂Ω (not a tip) as the boundary (S ∩ Ω is what a
  /// support holds: an edge crack splits it from ∂Ω on). A piece ending at a tip inside the region
  /// does not split it. A crack running along the region's boundary or touching it gives no piece.
  bool splits(const std::vector<CrackPiece>& pieces) const;

 private:
  std::vector<Vec2> points_;
  std::vector<double> arc_;  // arc length at each point
  std::array<bool, 2> tips_;
};

/// Cracks in a domain, validated and with their tips found: every point inside the closed Ω, no
/// segment crossing or touching ∂Ω except at an end of the crack (an end on ∂Ω — within 1e-12 of
/// the domain's size — makes an edge crack; an end outside Ω, or a crack crossing ∂Ω in its middle,
/// is an error), no two cracks meeting (junctions are not supported). Throws CrackError naming the
/// crack (and the point where one is to blame).
std::vector<Crack> place_cracks(const std::vector<std::vector<Vec2>>& polylines, const Domain& domain);

/// Whether the closed segments [a, b] and [c, d] have a point in common (touching included),
/// with double-precision orientation tests (exact for exactly representable cross products).
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

}  // namespace pum
