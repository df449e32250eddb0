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
// All results are node indices, ascending, without repeats.
#include <vector>

#include "geometry/crack.hpp"
#include "pu/partition_of_unity.hpp"

namespace pum {

/// Whether the open support `support` (∩ Ω) is cut completely by `crack`.
bool support_cut_by(const SupportGeometry& support, const Crack& crack);

/// Whether `point` lies strictly inside `support` (farther than 1e-12 of its size from its rim).
bool support_contains(const SupportGeometry& support, const Vec2& point);

std::vector<Index> nodes_cut_by_crack(const PartitionOfUnity& pu, const Crack& crack);

/// radius 0: topological; radius > 0 (length units): geometric. InputError
/// "enrichment.radius" for a negative or non-finite radius.
std::vector<Index> nodes_near_tip(const PartitionOfUnity& pu, const Vec2& tip, double radius = 0.0);

}  // namespace pum
