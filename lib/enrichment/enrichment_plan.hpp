#pragma once
// Which nodes get which extrinsic functions, as typed data (what io makes of a problem file's
// "enrichment" section), and the per-node local bases ApproximationSpace takes.
//
// The two approximation forms of the overview (Fries & Matthies 2004):
//  * PUM (§5.7):      u_h = Σ_i φ_i p_iᵀ v_i. The local basis p_i is the whole polynomial (or
//                     harmonic) basis of degree p, constant included: PU × P_p.
//  * hp-cloud (§5.8): u_h = Σ_i φ_i (u_i + p_iᵀ v_i). Every node keeps its PU function with the
//                     unknown u_i, and p_i holds only what the PU cannot already reproduce: the
//                     functions of degree k+1..p for a PU of consistency order k (Duarte & Oden's
//                     hierarchical enrichment). Fewer unknowns, and none of the trivial
//                     dependencies of PUM (P1 hats × {1, ξ, η} has 3, the hp-cloud form none).
// With a Shepard PU (k = 0) the two forms span the same space; for k ≥ 1 the hp-cloud space is a
// subspace of the PUM space of the same p. Singular (handbook) functions are added as they are,
// without a constant of their own, after the polynomial part. A node never enriched keeps the
// plain PU function (basis {1}).
#include <memory>
#include <numbers>
#include <vector>

#include "enrichment/local_basis.hpp"
#include "enrichment/polynomial_basis.hpp"

namespace pum {

enum class ApproximationForm { pum, hp_cloud };

enum class EnrichmentKind {
  polynomial,       ///< PolynomialBasis of `degree` and `family`
  harmonic,         ///< HarmonicBasis of `degree`
  corner_singular,  ///< r^λ sin(λθ) about `corner` (CornerSingularBasis, without constant)
};

/// One enrichment: a kind of functions on a set of nodes.
struct Enrichment {
  EnrichmentKind kind = EnrichmentKind::polynomial;
  int degree = 2;                                        ///< polynomial, harmonic: 1..10
  PolynomialFamily family = PolynomialFamily::legendre;  ///< polynomial
  Vec2 corner{0.0, 0.0};                                 ///< corner_singular (length units)
  double theta0 = 0.0;                                   ///< corner_singular: first edge direction (rad)
  double interior_angle = 1.5 * std::numbers::pi;        ///< corner_singular: ω in (0, 2π]
  std::vector<Index> nodes;                              ///< the enriched nodes, each in 0..node_count−1
};

/// The per-node bases of `enrichments` (node_count entries; nullptr = the plain PU function).
/// A node holds at most one enrichment of each kind: a later one of the same kind replaces an
/// earlier one on its nodes, so "degree 2 everywhere, then degree 5 near the corner" gives p
/// varying per node. The parts of a node are ordered polynomial, harmonic, corner_singular, and
/// every node's first function is its PU function times a constant (the dependency detector
/// relies on this to keep PU functions before enrichment functions). Nodes with the same parts
/// share one basis object. `pu_order` k is the consistency order of the PU (hp_cloud form).
/// InputError "enrichment.<k>.where" for a node index out of range, "enrichment.<k>.degree" for a
/// degree outside 1..10.
std::vector<std::shared_ptr<const LocalBasis>> build_node_bases(Index node_count,
                                                                const std::vector<Enrichment>& enrichments,
                                                                ApproximationForm form, int pu_order);

/// The largest polynomial or harmonic degree any node carries after replacement (0: none), which
/// sizes the integration rule and the Nitsche parameter.
int max_enrichment_degree(Index node_count, const std::vector<Enrichment>& enrichments);

}  // namespace pum
