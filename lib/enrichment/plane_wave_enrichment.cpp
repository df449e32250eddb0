#include "enrichment/plane_wave_enrichment.hpp"

#include <cmath>

namespace pum {

PlaneWaveEnrichment::PlaneWaveEnrichment(int directions, double k, double theta0) {
  if (directions < 4 || directions > 64 || directions % 2 != 0)
    throw EnrichmentError("directions", directions, "an even integer 4..64");
  if (!(k > 0.0) || !std::isfinite(k)) throw EnrichmentError("k", k, "a positive finite wave number");
  if (!std::isfinite(theta0)) throw EnrichmentError("theta0", theta0, "a finite angle (radians)");
  basis_ = std::make_shared<PlaneWaveBasis>(directions, k, theta0);
}

BasisPart PlaneWaveEnrichment::local_basis(const BasisContext&) const { return {basis_, false}; }

IntegrationNeeds PlaneWaveEnrichment::integration_needs() const {
  IntegrationNeeds needs;
  needs.wave_number = basis_->wave_number();
  return needs;
}

std::vector<EnrichmentParameter> PlaneWaveEnrichment::describe() const {
  return {{"directions", basis_->directions()}, {"k", basis_->wave_number()}, {"theta0", basis_->theta0()}};
}

}  // namespace pum
