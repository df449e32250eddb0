#pragma once
// The polynomial enrichment kind ("polynomial"): the p-enrichment of a low-order PU by
// PolynomialBasis (Fries & Matthies 2004, §5.7 PUM, §5.8 hp-clouds). In the PUM form a node gets
// the full basis of degree ≤ p, constant included; in the hp-cloud form only the degrees k+1..p a
// PU of consistency order k cannot reproduce (nothing for p ≤ k).
#include "enrichment/enrichment_functions.hpp"
#include "enrichment/polynomial_basis.hpp"

namespace pum {

class PolynomialEnrichment final : public EnrichmentFunctions {
 public:
  static constexpr int default_degree = 2;
  static constexpr int max_degree = 10;
  static constexpr PolynomialFamily default_family = PolynomialFamily::legendre;

  /// `degree` p in 1..max_degree (EnrichmentError "degree").
  explicit PolynomialEnrichment(int degree = default_degree, PolynomialFamily family = default_family);

  std::string_view kind() const override { return "polynomial"; }
  int basis_place() const override { return 10; }
  /// PolynomialBasis of the degrees lowest_added_degree(context)..p; it holds the constant when
  /// the lowest degree is 0 (PUM form, first part).
  BasisPart local_basis(const BasisContext& context) const override;
  /// Degree increase 2p, smooth.
  IntegrationNeeds integration_needs() const override { return {2 * degree_, false, {}}; }
  int polynomial_degree() const override { return degree_; }
  /// degree (int), family (its name).
  std::vector<EnrichmentParameter> describe() const override;

  int degree() const { return degree_; }
  PolynomialFamily family() const { return family_; }

 private:
  int degree_;
  PolynomialFamily family_;
};

}  // namespace pum
