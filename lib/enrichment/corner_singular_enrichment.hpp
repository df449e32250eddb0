#pragma once
// The corner enrichment kind ("corner_singular"): the handbook function g = r^λ sin(λθ) of a
// corner (CornerSingularBasis, without a constant of its own), added after the node's polynomial
// parts. Its gradient is unbounded at the corner: integration grades its cells towards it.
#include <numbers>

#include "enrichment/corner_singular_basis.hpp"
#include "enrichment/enrichment_functions.hpp"

namespace pum {

class CornerSingularEnrichment final : public EnrichmentFunctions {
 public:
  /// `corner` c (length units, finite: EnrichmentError "corner"); `theta0` the first edge's
  /// direction (radians from +x, finite: "theta0"); `interior_angle` ω in (0, 2π]
  /// ("interior_angle"). See CornerSingularBasis.
  CornerSingularEnrichment(const Vec2& corner, double theta0, double interior_angle = 1.5 * std::numbers::pi);

  std::string_view kind() const override { return "corner_singular"; }
  int basis_place() const override { return 30; }
  /// {g}, the same object on every node (the function ignores the node).
  BasisPart local_basis(const BasisContext&) const override { return {basis_, false}; }
  /// Degree increase 4, singular at the corner.
  IntegrationNeeds integration_needs() const override { return {4, true, {corner_}}; }
  int polynomial_degree() const override { return 0; }
  /// corner (point), theta0, interior_angle (double).
  std::vector<EnrichmentParameter> describe() const override;

  const Vec2& corner() const { return corner_; }
  double theta0() const { return theta0_; }
  double interior_angle() const { return interior_angle_; }

 private:
  Vec2 corner_;
  double theta0_;
  double interior_angle_;
  std::shared_ptr<const CornerSingularBasis> basis_;
};

}  // namespace pum
