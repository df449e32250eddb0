#pragma once
// Polynomial local bases of total degree ≤ p in the node's shifted and scaled coordinates
//   ξ = (x − x_i)/ρ_i,  η = (y − y_i)/ρ_i,
// the classical p-enrichment of a low-order PU (Fries & Matthies 2004, §5.7 PUM and §5.8 hp-clouds).
//
// The two approximation forms of the overview and how a space realises them:
//  * PUM (§5.7):       u_h = Σ_i φ_i p_iᵀ v_i           with p_i = {1, ...}: PolynomialBasis(p, f, true).
//  * hp-cloud (§5.8):  u_h = Σ_i φ_i (u_i + p_iᵀ v_i)    with p_i = {ξ, η, ...} (no constant).
// The basis with include_constant = true is, function by function, {1} followed by the basis with
// include_constant = false (the first function of either family is P_0(ξ)P_0(η) = ξ⁰η⁰ = 1), so the
// hp-cloud form of degree p *is* PolynomialBasis(p, f, true) with u_i the coefficient of node i's
// first DOF: same span, same DOF numbering, same solution. What differs is only how a DOF is read:
// with the monomial family every non-constant function vanishes at ξ = η = 0, so for an interpolating
// PU (FE hats) u_h(x_i) = u_i is the nodal value; with the Legendre family P_a(0)P_b(0) ≠ 0 for even
// a, b ≥ 2, so u_i is not a nodal value there. include_constant = false alone gives the pure
// enrichment part p_iᵀ v_i, for combining with another basis on the same node. With the constant
// both families span all polynomials of degree ≤ p; without it they span different complements of
// {1} (monomials vanish at the node, P_2(ξ) = (3ξ² − 1)/2 does not), so only the full bases agree.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "enrichment/local_basis.hpp"

namespace pum {

enum class PolynomialFamily {
  monomial,  ///< ξ^a η^b
  legendre,  ///< P_a(ξ) P_b(η), Legendre polynomials on [−1, 1]: same span, better conditioned Gram matrices
};

/// "monomial" or "legendre": the family's name in basis names and problem files.
constexpr std::string_view family_name(PolynomialFamily family) {
  return family == PolynomialFamily::monomial ? "monomial" : "legendre";
}

class PolynomialBasis final : public LocalBasis {
 public:
  /// `degree` p in 0..10 (InputError "enrichment.degree"; p = 0 needs include_constant). The
  /// functions are all (a, b) with a + b ≤ p (a + b ≥ 1 without the constant), ordered by total
  /// degree a + b, then by a descending: 1, ξ, η, ξ², ξη, η², ... Size (p+1)(p+2)/2, minus one
  /// without the constant (p = 3: 10 or 9).
  PolynomialBasis(int degree, PolynomialFamily family, bool include_constant = true);
  /// The functions of total degree lowest..degree only (0 ≤ lowest ≤ degree ≤ 10, InputError
  /// "enrichment.degree"): the hierarchical enrichment of a PU that already reproduces the degrees
  /// below `lowest` (hp-clouds, Fries & Matthies 2004, §5.8: a PU of consistency k needs only the
  /// monomials of degree k+1..p). lowest = 0 is the full basis, lowest = 1 include_constant = false.
  static PolynomialBasis with_degrees(int lowest, int degree, PolynomialFamily family);

  int size() const override { return static_cast<int>(exponents_.size()); }
  /// `scale` ρ_i > 0 (length); gradients carry 1/ρ_i, Hessians 1/ρ_i² (analytic, no differencing).
  void evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what,
                BasisEvaluation& out) const override;
  /// e.g. "polynomial(degree=3, family=legendre, constant=true)".
  std::string name() const override;

  int degree() const { return degree_; }
  PolynomialFamily family() const { return family_; }
  bool includes_constant() const { return lowest_ == 0; }
  /// The lowest total degree a + b of the basis.
  int lowest_degree() const { return lowest_; }
  /// The exponent pair (a, b) of function k (a: in ξ, b: in η), k < size().
  std::pair<int, int> exponents(int k) const { return exponents_[static_cast<std::size_t>(k)]; }

 private:
  int degree_;
  PolynomialFamily family_;
  int lowest_;
  std::vector<std::pair<int, int>> exponents_;
};

}  // namespace pum
