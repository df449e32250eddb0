#include "enrichment/enrichment_plan.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

#include "enrichment/composite_basis.hpp"

namespace pum {

namespace {

/// Per node, the entry of each kind it holds after replacement. The kinds are numbered by their
/// place in a node's basis; `entry(i, k)` is the index into the plan of node i's entry of the
/// k-th kind in that order (−1: none).
class NodeEntries {
 public:
  NodeEntries(Index node_count, const std::vector<Enrichment>& enrichments) {
    std::vector<const EnrichmentFunctions*> kinds;  // one entry of each kind, in basis order
    for (const Enrichment& e : enrichments) {
      if (!e.functions) throw std::invalid_argument("build_node_bases: an enrichment without functions");
      const auto same_kind = [&](const EnrichmentFunctions* k) { return k->kind() == e.functions->kind(); };
      if (std::none_of(kinds.begin(), kinds.end(), same_kind)) kinds.push_back(e.functions.get());
    }
    std::stable_sort(kinds.begin(), kinds.end(), [](const EnrichmentFunctions* a, const EnrichmentFunctions* b) {
      return a->basis_place() != b->basis_place() ? a->basis_place() < b->basis_place() : a->kind() < b->kind();
    });
    kind_count_ = kinds.size();
    slots_.assign(static_cast<std::size_t>(node_count) * kind_count_, -1);
    for (std::size_t e = 0; e < enrichments.size(); ++e) {
      const std::string_view kind = enrichments[e].functions->kind();
      const std::size_t k = static_cast<std::size_t>(
          std::find_if(kinds.begin(), kinds.end(), [&](const EnrichmentFunctions* f) { return f->kind() == kind; }) -
          kinds.begin());
      for (Index node : enrichments[e].nodes) {
        if (node < 0 || node >= node_count)
          throw EnrichmentError("nodes", static_cast<double>(node),
                                "a node index in 0.." + std::to_string(node_count - 1), static_cast<int>(e));
        slots_[static_cast<std::size_t>(node) * kind_count_ + k] = static_cast<int>(e);
      }
    }
  }

  /// Node i's entries, one per kind in basis order (−1: none of that kind).
  std::vector<int> of(Index i) const {
    const auto first = slots_.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(i) * kind_count_);
    return {first, first + static_cast<std::ptrdiff_t>(kind_count_)};
  }

 private:
  std::size_t kind_count_ = 0;
  std::vector<int> slots_;  // node-major, node_count × kind_count_
};

bool none(const std::vector<int>& entries) {
  return std::all_of(entries.begin(), entries.end(), [](int e) { return e < 0; });
}

}  // namespace

std::vector<std::shared_ptr<const LocalBasis>> build_node_bases(Index node_count,
                                                                const std::vector<Enrichment>& enrichments,
                                                                ApproximationForm form, int pu_order) {
  const NodeEntries entries(node_count, enrichments);
  std::map<std::vector<int>, std::shared_ptr<const LocalBasis>> shared;
  std::vector<std::shared_ptr<const LocalBasis>> bases(static_cast<std::size_t>(node_count));
  for (Index i = 0; i < node_count; ++i) {
    std::vector<int> held = entries.of(i);
    if (none(held)) continue;
    auto& basis = shared[held];
    if (!basis) {
      std::vector<std::shared_ptr<const LocalBasis>> parts;
      BasisContext context{form, pu_order, false};
      if (form == ApproximationForm::hp_cloud) {
        parts.push_back(std::make_shared<ConstantBasis>());
        context.has_constant = true;
      }
      bool constant_first = context.has_constant;
      for (int e : held) {
        if (e < 0) continue;
        const EnrichmentFunctions& f = *enrichments[static_cast<std::size_t>(e)].functions;
        BasisPart part = f.local_basis(context);
        if (!part.basis) continue;
        if (part.starts_with_constant && context.has_constant)
          throw std::invalid_argument("build_node_bases: kind \"" + std::string(f.kind()) +
                                      "\" adds a constant to a node that has one");
        constant_first = constant_first || part.starts_with_constant;
        context.has_constant = true;  // the node has the constant now, or gets {1} first below
        parts.push_back(std::move(part.basis));
      }
      if (!constant_first) parts.insert(parts.begin(), std::make_shared<ConstantBasis>());
      basis = parts.size() == 1 ? parts.front() : std::make_shared<CompositeBasis>(std::move(parts));
    }
    bases[static_cast<std::size_t>(i)] = basis;
  }
  return bases;
}

int max_enrichment_degree(Index node_count, const std::vector<Enrichment>& enrichments) {
  const NodeEntries entries(node_count, enrichments);
  int degree = 0;
  for (Index i = 0; i < node_count; ++i)
    for (int e : entries.of(i))
      if (e >= 0) degree = std::max(degree, enrichments[static_cast<std::size_t>(e)].functions->polynomial_degree());
  return degree;
}

}  // namespace pum
