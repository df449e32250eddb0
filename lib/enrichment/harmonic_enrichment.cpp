#include "enrichment/harmonic_enrichment.hpp"

namespace pum {

HarmonicEnrichment::HarmonicEnrichment(int degree) : degree_(degree) {
  if (degree < 1 || degree > max_degree)
    throw EnrichmentError("degree", degree, "an integer 1.." + std::to_string(max_degree));
}

BasisPart HarmonicEnrichment::local_basis(const BasisContext& context) const {
  const int lowest = lowest_added_degree(context);
  if (lowest > degree_) return {};
  return {std::make_shared<HarmonicBasis>(lowest, degree_), lowest == 0};
}

}  // namespace pum
