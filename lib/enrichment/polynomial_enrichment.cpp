#include "enrichment/polynomial_enrichment.hpp"

namespace pum {

PolynomialEnrichment::PolynomialEnrichment(int degree, PolynomialFamily family) : degree_(degree), family_(family) {
  if (degree < 1 || degree > max_degree)
    throw EnrichmentError("degree", degree, "an integer 1.." + std::to_string(max_degree));
}

BasisPart PolynomialEnrichment::local_basis(const BasisContext& context) const {
  const int lowest = lowest_added_degree(context);
  if (lowest > degree_) return {};
  return {std::make_shared<PolynomialBasis>(PolynomialBasis::with_degrees(lowest, degree_, family_)), lowest == 0};
}

std::vector<EnrichmentParameter> PolynomialEnrichment::describe() const {
  return {{"degree", degree_}, {"family", std::string(family_name(family_))}};
}

}  // namespace pum
