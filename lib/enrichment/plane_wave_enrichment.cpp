#include "enrichment/plane_wave_enrichment.hpp"

namespace pum {

PlaneWaveEnrichment::PlaneWaveEnrichment(int directions, double k, double theta0, int band_degree) {
  // PlaneWaveBasis checks the parameters (EnrichmentError naming the one out of range).
  basis_ = std::make_shared<PlaneWaveBasis>(directions, k, theta0, band_degree);
}

BasisPart PlaneWaveEnrichment::local_basis(const BasisContext&) const { return {basis_, false}; }

IntegrationNeeds PlaneWaveEnrichment::integration_needs() const {
  IntegrationNeeds needs;
  needs.wave_number = basis_->wave_number();
  needs.degree_increase = 2 * basis_->band_degree();
  return needs;
}

std::vector<EnrichmentParameter> PlaneWaveEnrichment::describe() const {
  return {{"directions", basis_->directions()}, {"k", basis_->wave_number()}, {"theta0", basis_->theta0()},
          {"band_degree", basis_->band_degree()}};
}

}  // namespace pum
