#include "enrichment/enrichment_plan.hpp"

#include <array>
#include <map>
#include <string>

#include "core/errors.hpp"
#include "enrichment/composite_basis.hpp"
#include "enrichment/corner_singular_basis.hpp"
#include "enrichment/harmonic_basis.hpp"

namespace pum {

namespace {

/// Per node, the index into `enrichments` of the one enrichment of each kind it holds (−1: none).
using NodeSlots = std::array<int, 3>;

std::vector<NodeSlots> resolve_slots(Index node_count, const std::vector<Enrichment>& enrichments) {
  std::vector<NodeSlots> slots(static_cast<std::size_t>(node_count), NodeSlots{-1, -1, -1});
  for (std::size_t e = 0; e < enrichments.size(); ++e) {
    const Enrichment& en = enrichments[e];
    const std::string path = "enrichment." + std::to_string(e);
    if (en.kind != EnrichmentKind::corner_singular && (en.degree < 1 || en.degree > 10))
      throw InputError(path + ".degree", "expected an integer 1..10, got " + std::to_string(en.degree));
    for (Index node : en.nodes) {
      if (node < 0 || node >= node_count)
        throw InputError(path + ".where", "node index " + std::to_string(node) + " outside 0.." +
                                              std::to_string(node_count - 1));
      slots[static_cast<std::size_t>(node)][static_cast<std::size_t>(en.kind)] = static_cast<int>(e);
    }
  }
  return slots;
}

}  // namespace

std::vector<std::shared_ptr<const LocalBasis>> build_node_bases(Index node_count,
                                                                const std::vector<Enrichment>& enrichments,
                                                                ApproximationForm form, int pu_order) {
  const std::vector<NodeSlots> slots = resolve_slots(node_count, enrichments);
  const int lowest_enriched = form == ApproximationForm::pum ? 0 : std::max(pu_order, 0) + 1;
  std::map<NodeSlots, std::shared_ptr<const LocalBasis>> shared;
  std::vector<std::shared_ptr<const LocalBasis>> bases(static_cast<std::size_t>(node_count));
  for (Index i = 0; i < node_count; ++i) {
    const NodeSlots& s = slots[static_cast<std::size_t>(i)];
    if (s == NodeSlots{-1, -1, -1}) continue;
    auto& basis = shared[s];
    if (!basis) {
      std::vector<std::shared_ptr<const LocalBasis>> parts;
      bool has_constant = false;
      const auto add_lowest = [&](int lowest) { return has_constant ? std::max(lowest, 1) : lowest; };
      if (form == ApproximationForm::hp_cloud) {
        parts.push_back(std::make_shared<ConstantBasis>());
        has_constant = true;
      }
      if (s[0] >= 0) {
        const Enrichment& e = enrichments[static_cast<std::size_t>(s[0])];
        const int lowest = add_lowest(lowest_enriched);
        if (lowest <= e.degree)
          parts.push_back(std::make_shared<PolynomialBasis>(PolynomialBasis::with_degrees(lowest, e.degree, e.family)));
        has_constant = has_constant || lowest == 0;
      }
      if (s[1] >= 0) {
        const Enrichment& e = enrichments[static_cast<std::size_t>(s[1])];
        const int lowest = add_lowest(lowest_enriched);
        if (lowest <= e.degree) parts.push_back(std::make_shared<HarmonicBasis>(lowest, e.degree));
        has_constant = has_constant || lowest == 0;
      }
      if (!has_constant) parts.insert(parts.begin(), std::make_shared<ConstantBasis>());
      if (s[2] >= 0) {
        const Enrichment& e = enrichments[static_cast<std::size_t>(s[2])];
        parts.push_back(std::make_shared<CornerSingularBasis>(e.corner, e.theta0, e.interior_angle, false));
      }
      basis = parts.size() == 1 ? parts.front() : std::make_shared<CompositeBasis>(std::move(parts));
    }
    bases[static_cast<std::size_t>(i)] = basis;
  }
  return bases;
}

int max_enrichment_degree(Index node_count, const std::vector<Enrichment>& enrichments) {
  int degree = 0;
  for (const NodeSlots& s : resolve_slots(node_count, enrichments))
    for (int kind : {0, 1})
      if (s[static_cast<std::size_t>(kind)] >= 0)
        degree = std::max(degree, enrichments[static_cast<std::size_t>(s[static_cast<std::size_t>(kind)])].degree);
  return degree;
}

}  // namespace pum
