#pragma once
// The harmonic enrichment kind ("harmonic"): HarmonicBasis of degree p for Laplace problems
// (Melenk & Babuška 1996), 2p + 1 functions per node in the PUM form. In the hp-cloud form, or
// after a polynomial part that holds the constant, only the degrees the node lacks.
#include "enrichment/enrichment_functions.hpp"
#include "enrichment/harmonic_basis.hpp"

namespace pum {

class HarmonicEnrichment final : public EnrichmentFunctions {
 public:
  static constexpr int default_degree = 2;
  static constexpr int max_degree = 10;

  /// `degree` p in 1..max_degree (EnrichmentError "degree").
  explicit HarmonicEnrichment(int degree = default_degree);

  std::string_view kind() const override { return "harmonic"; }
  int basis_place() const override { return 20; }
  /// HarmonicBasis of the degrees lowest_added_degree(context)..p (the constant when that is 0).
  BasisPart local_basis(const BasisContext& context) const override;
  /// Degree increase 2p, smooth.
  IntegrationNeeds integration_needs() const override { return {2 * degree_, false, {}}; }
  int polynomial_degree() const override { return degree_; }
  /// degree (int).
  std::vector<EnrichmentParameter> describe() const override { return {{"degree", degree_}}; }

  int degree() const { return degree_; }

 private:
  int degree_;
};

}  // namespace pum
