#pragma once
// The plane-wave enrichment kind ("plane_wave"): PlaneWaveBasis of Q directions and wave number k
// on the selected nodes (the PUM of Melenk & Babuška for Helmholtz; Fries & Matthies 2004, §5.7).
// `k` is required in the entry (it is not taken from pde.k: a scene may enrich with another k, and
// a basis without one is bad input). The part holds no constant, so a node that has no other part
// gets {1} first (build_node_bases): the PU itself stays in the space.
//
// Integration: the waves are not polynomials, so the rule is sized by the oscillation instead of
// a degree: integration_needs() reports the wave number, and default_integration gives each cell
// direction the PU's Gauss points plus ⌈10·k·h_cell/(2π)⌉ more (10 points per wavelength of the
// waves, 5 per wavelength of their products, above Gauss–Legendre's limit of about π).
// `band_degree` B (0..2, default 0): the waves times the Legendre products of degree ≤ B
// (PlaneWaveBasis); the rule then also grows by the polynomial part's 2B, as the polynomial kind's.
#include "enrichment/enrichment_functions.hpp"
#include "enrichment/plane_wave_basis.hpp"

namespace pum {

class PlaneWaveEnrichment final : public EnrichmentFunctions {
 public:
  static constexpr int default_directions = 8;

  /// `directions` Q even in 4..64 (EnrichmentError "directions"), `k` > 0 finite ("k"),
  /// `theta0` finite ("theta0"), `band_degree` in 0..2 ("band_degree").
  PlaneWaveEnrichment(int directions, double k, double theta0 = 0.0, int band_degree = 0);

  std::string_view kind() const override { return "plane_wave"; }
  int basis_place() const override { return 40; }
  /// The Q waves on every node (the same part in both forms: the waves are not hierarchical).
  BasisPart local_basis(const BasisContext& context) const override;
  /// Wave number k, degree increase 2B (0 for the plain waves).
  IntegrationNeeds integration_needs() const override;
  /// B, the band degree (0 for the plain waves).
  int polynomial_degree() const override { return basis_->band_degree(); }
  /// directions (int), k, theta0 (double), band_degree (int).
  std::vector<EnrichmentParameter> describe() const override;

 private:
  std::shared_ptr<const PlaneWaveBasis> basis_;
};

}  // namespace pum
