#include "enrichment/node_selection.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace pum {

std::vector<Index> nodes_inside_circle(const PartitionOfUnity& pu, const Vec2& centre, double radius) {
  if (!centre.allFinite()) throw InputError("enrichment.where.centre", "the centre must be a finite point");
  if (!(radius >= 0.0 && std::isfinite(radius)))
    throw InputError("enrichment.where.radius", "the radius must be finite and >= 0");
  std::vector<Index> out;
  for (Index i = 0; i < pu.node_count(); ++i)
    if ((pu.node(i) - centre).squaredNorm() <= radius * radius) out.push_back(i);
  return out;
}

std::vector<Index> nodes_inside_box(const PartitionOfUnity& pu, const Box& box) {
  if (!box.lo.allFinite() || !box.hi.allFinite() || box.lo.x() > box.hi.x() || box.lo.y() > box.hi.y())
    throw InputError("enrichment.where.box", "the box needs finite corners with lo <= hi");
  std::vector<Index> out;
  for (Index i = 0; i < pu.node_count(); ++i)
    if (box.contains(pu.node(i))) out.push_back(i);
  return out;
}

std::vector<Index> nodes_whose_support_box_contains(const PartitionOfUnity& pu, const Vec2& point) {
  if (!point.allFinite()) throw InputError("enrichment.where.point", "the point must be finite");
  std::vector<Index> out;
  for (Index i = 0; i < pu.node_count(); ++i)
    if (pu.support_box(i).contains(point)) out.push_back(i);
  return out;
}

std::vector<Index> nodes_whose_support_contains(const PartitionOfUnity& pu, const Vec2& point) {
  const std::vector<Index> candidates = nodes_whose_support_box_contains(pu, point);
  if (candidates.empty()) return {};
  PuEvaluation ev;
  pu.evaluate(point, Derivatives::values, ev);
  std::vector<Index> out;
  for (Index a = 0; a < ev.size(); ++a) {
    const Index node = ev.nodes[static_cast<std::size_t>(a)];
    // Some PUs list nodes whose function vanishes at the point (weights exactly 0 on a support's rim).
    if (ev.values[a] != 0.0 && std::binary_search(candidates.begin(), candidates.end(), node)) out.push_back(node);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::shared_ptr<const LocalBasis>> assign_basis(Index node_count, const std::vector<Index>& nodes,
                                                            std::shared_ptr<const LocalBasis> basis,
                                                            std::vector<std::shared_ptr<const LocalBasis>> existing) {
  if (!basis) throw InputError("enrichment.basis", "no basis given");
  if (node_count < 0) throw InputError("enrichment", "negative node count");
  if (existing.empty()) existing.resize(static_cast<std::size_t>(node_count));
  if (static_cast<Index>(existing.size()) != node_count)
    throw InputError("enrichment", "existing bases: " + std::to_string(existing.size()) + " entries for " +
                                       std::to_string(node_count) + " nodes");
  for (Index node : nodes) {
    if (node < 0 || node >= node_count)
      throw InputError("enrichment.where", "node " + std::to_string(node) + " outside 0.." + std::to_string(node_count - 1));
    existing[static_cast<std::size_t>(node)] = basis;
  }
  return existing;
}

}  // namespace pum
