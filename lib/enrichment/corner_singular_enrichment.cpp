#include "enrichment/corner_singular_enrichment.hpp"

#include <cmath>

namespace pum {

CornerSingularEnrichment::CornerSingularEnrichment(const Vec2& corner, double theta0, double interior_angle)
    : corner_(corner), theta0_(theta0), interior_angle_(interior_angle) {
  if (!std::isfinite(corner.x())) throw EnrichmentError("corner", corner.x(), "a finite point");
  if (!std::isfinite(corner.y())) throw EnrichmentError("corner", corner.y(), "a finite point");
  if (!std::isfinite(theta0)) throw EnrichmentError("theta0", theta0, "a finite angle");
  if (!(interior_angle > 0.0 && interior_angle <= 2.0 * std::numbers::pi))
    throw EnrichmentError("interior_angle", interior_angle, "a number in (0, 2π]");
  basis_ = std::make_shared<CornerSingularBasis>(corner_, theta0_, interior_angle_, false);
}

std::vector<EnrichmentParameter> CornerSingularEnrichment::describe() const {
  return {{"corner", corner_}, {"theta0", theta0_}, {"interior_angle", interior_angle_}};
}

}  // namespace pum
