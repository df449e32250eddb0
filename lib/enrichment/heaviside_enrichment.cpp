#include "enrichment/heaviside_enrichment.hpp"

#include <stdexcept>

namespace pum {

HeavisideBasis::HeavisideBasis(std::shared_ptr<const Crack> crack) : crack_(std::move(crack)) {
  if (!crack_) throw std::invalid_argument("HeavisideBasis: no crack");
}

void HeavisideBasis::evaluate(const Vec2& x, const Vec2& centre, double, Derivatives what, BasisEvaluation& out) const {
  out.values.resize(1);
  out.values[0] = double(crack_->side(x) - crack_->side(centre));
  if (wants(what, Derivatives::gradients)) out.gradients.setZero(1, 2);
  if (wants(what, Derivatives::hessians)) out.hessians.setZero(1, 3);
}

HeavisideEnrichment::HeavisideEnrichment(int crack, std::shared_ptr<const Crack> geometry)
    : crack_(crack), geometry_(std::move(geometry)) {
  if (crack < 0) throw EnrichmentError("crack", crack, "a crack index >= 0");
  if (!geometry_) throw std::invalid_argument("HeavisideEnrichment: no crack geometry");
  basis_ = std::make_shared<HeavisideBasis>(geometry_);
}

}  // namespace pum
