#pragma once
// Which nodes the crack enrichments go to (Fries & Matthies 2004, §6.4.4), from the exact
// supports the PU reports (PartitionOfUnity::support_geometry: circles and boxes for Shepard/MLS,
// the union of the elements for FE hats; the support box where a PU knows no better, which selects
// a superset). A support is the open set where the PU function may be non-zero, intersected with Ω.
//  * heaviside: the supports the crack cuts completely (Crack::splits): some piece of the crack
//    inside the support runs from its boundary to its boundary — a kink inside the support does
//    not interrupt a piece; an end on ∂Ω (an edge crack) counts as boundary; a piece ending at a
//    tip inside the support does not cut it; a crack along the support's boundary or touching it
//    does not either. The tip-enriched nodes are removed by the caller (problem/build_problem.cpp).
//  * crack_tip, topological: the supports that contain the tip (open: a tip on an FE node is in
//    that node's support only, a tip on an element edge in the supports of the edge's two nodes).
//  * crack_tip, geometric (Laborde et al. 2005, Béchet et al. 2005): every node x_i with
//    |x_i − tip| ≤ radius, together with the topological ones (so that a radius smaller than the
//    spacing still enriches the supports around the tip).
//  * crack_tip with a cut-off χ (crack_tip_enrichment.hpp): geometric with the radius r1 where χ
//    vanishes; the jump then leaves only the nodes whose supports lie inside the disc r ≤ r0, where
//    χ = 1. (Every node whose support meets r < r1 would make Σ φ_i = 1 wherever χ ≠ 0, but the
//    nodes whose supports only graze the disc carry functions of size χ ~ (δ/(r1 − r0))³ on a
//    sliver, which the cell rule resolves so badly relative to their size that their large
//    coefficients put gradient spikes of O(1) at r ≈ r1 that do not shrink with h. Without them
//    Σ φ_i ≠ 1 only where χ ≤ 10(ρ/(r1 − r0))³, ρ the support size: an O(h^{5/2}) energy error.)
// All results are node indices, ascending, without repeats.
#include <vector>

#include "geometry/crack.hpp"
#include "pu/partition_of_unity.hpp"

namespace pum {

/// Whether the open support `support` (∩ Ω) is cut completely by `crack`.
bool support_cut_by(const SupportGeometry& support, const Crack& crack);

/// Whether `point` lies strictly inside `support` (farther than 1e-12 of its size from its rim).
bool support_contains(const SupportGeometry& support, const Vec2& point);

/// Whether the support lies inside the closed disc |x − centre| ≤ radius.
bool support_inside_disc(const SupportGeometry& support, const Vec2& centre, double radius);

/// The nodes whose supports lie inside the disc (radius ≥ 0).
std::vector<Index> nodes_inside_disc(const PartitionOfUnity& pu, const Vec2& centre, double radius);

std::vector<Index> nodes_cut_by_crack(const PartitionOfUnity& pu, const Crack& crack);

/// radius 0: topological; radius > 0 (length units): geometric. InputError
/// "enrichment.radius" for a negative or non-finite radius.
std::vector<Index> nodes_near_tip(const PartitionOfUnity& pu, const Vec2& tip, double radius = 0.0);

}  // namespace pum
