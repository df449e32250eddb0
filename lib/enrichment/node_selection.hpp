#pragma once
// Which nodes get which local basis ("enrich only what the scene requires"): geometric selections
// of PU nodes, and the per-node basis vector ApproximationSpace takes. Every result is a list of
// node indices, ascending and without repeats.
#include <memory>
#include <vector>

#include "enrichment/local_basis.hpp"
#include "pu/partition_of_unity.hpp"

namespace pum {

/// Nodes x_i with |x_i − centre| ≤ radius (closed disc). `radius` ≥ 0, finite, length units
/// (InputError "enrichment.where.radius").
std::vector<Index> nodes_inside_circle(const PartitionOfUnity& pu, const Vec2& centre, double radius);

/// Nodes x_i inside the closed box (InputError "enrichment.where.box" if lo > hi or not finite).
std::vector<Index> nodes_inside_box(const PartitionOfUnity& pu, const Box& box);

/// Nodes whose PU function is non-zero at `point` (the open support): the support boxes give the
/// candidates, one PU evaluation at the point decides exactly. A point on the boundary of a support
/// is not inside it: at a vertex of an FE-hat mesh only that vertex's node is returned. Throws what
/// the PU throws where it cannot be evaluated (PartitionOfUnityError, e.g. outside an FE mesh).
std::vector<Index> nodes_whose_support_contains(const PartitionOfUnity& pu, const Vec2& point);

/// Nodes whose support box (PartitionOfUnity::support_box, closed) contains `point`: a superset of
/// nodes_whose_support_contains, and the usual "nodes of every element touching the point" for
/// Q1 hats (for P1 hats it also holds the two nodes across the cell diagonals).
std::vector<Index> nodes_whose_support_box_contains(const PartitionOfUnity& pu, const Vec2& point);

/// The per-node basis vector for ApproximationSpace: `existing` (node_count entries, or empty for
/// all nullptr = {1}) with `basis` put on each of `nodes`, replacing what was there. One basis per
/// node: call it once per enrichment, later calls win. InputError "enrichment.basis" for a null
/// basis, "enrichment.where" for a node index outside 0..node_count−1, "enrichment" for an
/// `existing` of the wrong length.
std::vector<std::shared_ptr<const LocalBasis>> assign_basis(
    Index node_count, const std::vector<Index>& nodes, std::shared_ptr<const LocalBasis> basis,
    std::vector<std::shared_ptr<const LocalBasis>> existing = {});

}  // namespace pum
