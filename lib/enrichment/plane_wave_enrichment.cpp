#include "enrichment/plane_wave_enrichment.hpp"

#include <cmath>

namespace pum {

PlaneWaveEnrichment::PlaneWaveEnrichment(int directions, double k, double theta0, int band_degree) {
  if (directions < 4 || directions > 64 || directions % 2 != 0)
    throw EnrichmentError("directions", directions, "an even integer 4..64");
  if (!(k > 0.0) || !std::isfinite(k)) throw EnrichmentError("k", k, "a positive finite wave number");
  if (!std::isfinite(theta0)) throw EnrichmentError("theta0", theta0, "a finite angle (radians)");
  if (band_degree < 0 || band_degree > PlaneWaveBasis::max_band_degree)
    throw EnrichmentError("band_degree", band_degree, "an integer 0.." + std::to_string(PlaneWaveBasis::max_band_degree));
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
