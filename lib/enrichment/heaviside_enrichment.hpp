#pragma once
// The jump kind ("heaviside", Fries & Matthies 2004, §6.4.4: a jump function along the
// discontinuity in the extrinsic basis): on a node whose support the crack cuts completely, the
// shifted step
//   H(φ(x)) − H(φ(x_i)),   H(φ) = +1 for φ ≥ 0, −1 for φ < 0,
// with φ the crack's normal level set (geometry/crack.hpp: nearest-feature side rule; points on
// the crack count as the + side) and x_i the node. The shift makes the function vanish at the node
// (so nodal values keep their meaning for interpolating PUs) and keeps it zero on the node's side
// of the crack. Its gradient is zero off the crack: the jump itself is integrated by cells split
// along the crack (quadrature points strictly on one side), not by the function's derivatives.
#include <memory>

#include "enrichment/enrichment_functions.hpp"
#include "geometry/crack.hpp"

namespace pum {

class HeavisideBasis final : public LocalBasis {
 public:
  explicit HeavisideBasis(std::shared_ptr<const Crack> crack);
  int size() const override { return 1; }
  /// H(φ(x)) − H(φ(centre)) ∈ {−2, 0, 2}; gradient and Hessian 0. `scale` is ignored.
  void evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                BasisEvaluation& out) const override;
  std::string name() const override { return "heaviside"; }

 private:
  std::shared_ptr<const Crack> crack_;
};

class HeavisideEnrichment final : public EnrichmentFunctions {
 public:
  /// The jump across crack number `crack` (≥ 0: EnrichmentError "crack"), geometry `geometry`
  /// (not null: std::invalid_argument).
  HeavisideEnrichment(int crack, std::shared_ptr<const Crack> geometry);

  std::string_view kind() const override { return "heaviside"; }
  /// After the polynomial, harmonic, corner (30) and plane-wave (40) parts, before crack_tip (60).
  int basis_place() const override { return 50; }
  BasisPart local_basis(const BasisContext&) const override { return {basis_, false}; }
  /// Piecewise constant: nothing beyond the PU's rule (the cut cells handle the jump).
  IntegrationNeeds integration_needs() const override { return {}; }
  int polynomial_degree() const override { return 0; }
  /// crack (int).
  std::vector<EnrichmentParameter> describe() const override { return {{"crack", crack_}}; }

  int crack() const { return crack_; }
  const Crack& geometry() const { return *geometry_; }

 private:
  int crack_;
  std::shared_ptr<const Crack> geometry_;
  std::shared_ptr<const HeavisideBasis> basis_;
};

}  // namespace pum
