#pragma once
// The crack-tip kind ("crack_tip", Fries & Matthies 2004, §6.4.4: the tip solution in the
// extrinsic basis): branch functions in the frame of one tip (geometry/crack.hpp, CrackTip),
// r and θ about the tip, θ ∈ (−π, π] from the direction of extension, cut along the crack (for a
// kinked crack continued into (−2π, 2π) beyond the kink, so that the cut still follows the crack).
//  * scalar (antiplane shear, −Δu = 0 with ∂u/∂n = 0 on the faces): the first `terms` terms of
//    the tip expansion, r^{k−1/2} sin((2k−1)θ/2), k = 1..terms: √r sin(θ/2), r^{3/2} sin(3θ/2), ...
//    Each is harmonic with zero normal derivative on both faces.
//  * elastic (Moës, Dolbow & Belytschko 1999): the four √r {sin θ/2, cos θ/2, sin θ/2 sin θ,
//    cos θ/2 sin θ}, which span the leading terms of the mode I and II displacements.
// The functions are global (unshifted): they ignore the node they are evaluated for. Their
// gradients are O(r^{−1/2}) at the tip: integration grades its cells towards it.
//
// Blending (the elements where some nodes carry the branch functions and others do not, where
// Σ_{i enriched} φ_i ≠ 1 and the products φ_i·F do not reproduce F, which caps the rate of
// geometric enrichment): "cutoff" multiplies every function by a cut-off χ(r) about the tip
// (Chahine, Laborde & Renard 2008), χ = 1 for r ≤ r0, 0 for r ≥ r1 and the C² quintic step
// 1 − (10t³ − 15t⁴ + 6t⁵), t = (r − r0)/(r1 − r0), between; the nodes are those whose supports
// meet the disc r < r1 (crack_selection.hpp). Then every point where χF ≠ 0 lies only in enriched
// supports, Σ φ_i·χF = χF exactly, and what is left of the field, u − K·χF, is smooth on each side:
// no blending layer. Being a function of the point alone it needs nothing from the PU.
#include <memory>
#include <string>

#include "enrichment/enrichment_functions.hpp"
#include "geometry/crack.hpp"

namespace pum {

enum class BranchFunctions { scalar, elastic };

/// The cut-off of the branch functions (see above): none (inner = outer = 0), or the radii
/// 0 ≤ inner < outer (length units) of χ.
struct TipCutoff {
  double inner = 0.0, outer = 0.0;
  bool active() const { return outer > 0.0; }
  /// χ(r), dχ/dr, d²χ/dr².
  struct Value {
    double chi, d1, d2;
  };
  Value operator()(double r) const;
};

class CrackTipBasis final : public LocalBasis {
 public:
  /// `tip`: the tip frame; `functions` which family; `terms` 1..max_terms (scalar only; elastic
  /// has its 4 functions: terms must be 1); `cutoff` inactive or 0 ≤ inner < outer.
  /// std::invalid_argument otherwise (the enrichment's constructor checks first, with
  /// EnrichmentError).
  CrackTipBasis(const CrackTip& tip, BranchFunctions functions, int terms = 1, TipCutoff cutoff = {});

  static constexpr int max_terms = 5;

  int size() const override { return size_; }
  /// Values, gradients and Hessians from the polar derivatives (f = r^a g(θ)). At r < 1e-150
  /// (the tip itself, e.g. a grid point of the VTU output) values, gradients and Hessians are 0
  /// instead of inf/NaN. On the crack behind the tip θ = +π (the + side). `centre`, `scale`
  /// are ignored.
  void evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                BasisEvaluation& out) const override;
  /// "crack_tip(scalar, terms=2)" or "crack_tip(elastic)"; ", cutoff=[r0, r1]" inside the
  /// parentheses with a cut-off.
  std::string name() const override;

  const CrackTip& tip() const { return tip_; }
  BranchFunctions functions() const { return functions_; }
  int terms() const { return terms_; }
  const TipCutoff& cutoff() const { return cutoff_; }

 private:
  CrackTip tip_;
  BranchFunctions functions_;
  int terms_;
  TipCutoff cutoff_;
  int size_;
};

class CrackTipEnrichment final : public EnrichmentFunctions {
 public:
  /// The tip `end` of crack number `crack` (geometry `tip`); `terms` 1..CrackTipBasis::max_terms
  /// for scalar functions, 1 for elastic (EnrichmentError "terms"); `crack` ≥ 0 ("crack");
  /// `cutoff` inactive or finite with 0 ≤ inner < outer ("cutoff_radii").
  CrackTipEnrichment(int crack, CrackEnd end, const CrackTip& tip, BranchFunctions functions = BranchFunctions::scalar,
                     int terms = 1, TipCutoff cutoff = {});

  std::string_view kind() const override { return "crack_tip"; }
  /// After the corner (30), plane-wave (40) and Heaviside (50) parts.
  int basis_place() const override { return 60; }
  BasisPart local_basis(const BasisContext&) const override { return {basis_, false}; }
  /// Degree increase 4 (as the corner function), singular at the tip.
  IntegrationNeeds integration_needs() const override { return {4, true, {tip_.point}}; }
  int polynomial_degree() const override { return 0; }
  /// crack (int), tip ("start" | "end"), functions ("scalar" | "elastic"), terms (int); with a
  /// cut-off also blending ("cutoff") and cutoff_radii (a pair r0, r1 as a point).
  std::vector<EnrichmentParameter> describe() const override;

  int crack() const { return crack_; }
  CrackEnd end() const { return end_; }
  const CrackTip& tip() const { return tip_; }
  const TipCutoff& cutoff() const { return cutoff_; }

 private:
  int crack_;
  CrackEnd end_;
  CrackTip tip_;
  BranchFunctions functions_;
  int terms_;
  TipCutoff cutoff_;
  std::shared_ptr<const CrackTipBasis> basis_;
};

/// "start" / "end", "scalar" / "elastic": the names problem files use.
std::string_view end_name(CrackEnd end);
std::string_view functions_name(BranchFunctions functions);

}  // namespace pum
