#pragma once
// Per-node orthonormalisation of an enriched space by the SVD of each node's local Gram matrix
// (issue 10; the regularised-SVD idea of Huybrechs, Parolin & Moiola: plane waves of one node
// become numerically dependent as Q grows at fixed k·h, and what destroys the accuracy is the size
// of the coefficients that a nearly singular basis needs, not the condition number itself).
//
// For node i with functions ψ_ik = φ_i L_ik, k = 0..n−1 (ψ_i0 = φ_i·const, build_node_bases):
//   A = [sqrt(w_q) ψ_ik(x_q)] over the quadrature points where φ_i ≠ 0 (the domain rule),
//   a_k ← a_k − (a_0·a_k / a_0·a_0) a_0  for k ≥ 1 (the enrichment block made orthogonal to φ_i),
//   a_k ← a_k / ‖a_k‖, A_e = [a_1 … a_{n−1}] = U Σ Vᵀ (thin SVD, σ_1 ≥ σ_2 ≥ …),
//   keep the directions with σ_j > threshold·σ_1, and give node i the basis
//   L'_0 = L_0,  L'_j = (‖a_0‖/σ_j) Σ_k (V_kj/s_k)(L_k − c_k L_0),   j = 1..kept,
// with s_k, c_k the norm and projection coefficient above. So φ_i L'_j, j ≥ 1, are L2-orthogonal
// to each other and to φ_i over the support, each with the norm of φ_i, and the span loses only
// the directions along which the node's block was singular to the threshold. The first function
// stays φ_i L_0, which the global dependency check relies on (space/linear_dependency.hpp).
//
// The threshold is relative to σ_1 of the unit-column block. Dropping σ_j ≤ t·σ_1 changes the
// node's span by a relative L2 amount of about t; keeping σ_j makes its new function a combination
// with weights ~1/σ_j, evaluated with a relative round-off of about ε_mach/σ_j. Both are ~1e-8 at
// t = √ε_mach ≈ 1e-8, the default; docs/results-helmholtz.md measures 1e-6..1e-12.
#include <memory>
#include <vector>

#include "quadrature/quadrature_point.hpp"
#include "space/approximation_space.hpp"

namespace pum {

struct OrthonormalisationOptions {
  /// Relative singular values σ_j/σ_1 at or below this are dropped; in (0, 1) (InputError
  /// "threshold" otherwise).
  double threshold = 1e-8;
};

struct OrthonormalisationReport {
  double threshold = 0.0;
  Index nodes = 0;              ///< nodes with more than one function (those orthonormalised)
  Index functions_before = 0;   ///< dof_count of the space before
  Index functions_after = 0;    ///< and after
  Index dropped = 0;            ///< functions_before − functions_after
  Index nodes_with_drops = 0;
  double smallest_kept = 1.0;   ///< the smallest kept σ_j/σ_1 over all nodes
  double largest_dropped = 0.0; ///< the largest dropped σ_j/σ_1 (0: none dropped)
  double seconds = 0.0;
};

/// The space with every node of more than one function orthonormalised as above, over the
/// quadrature `cells` (the assembly rule is the natural choice). A node whose enrichment block
/// vanishes at every point keeps only its first function. `report` (optional) receives the counts.
/// Throws InputError("threshold") for a threshold outside (0, 1) and what the PU throws.
std::shared_ptr<ApproximationSpace> orthonormalise_node_bases(const ApproximationSpace& space,
                                                              const std::vector<QuadratureCell>& cells,
                                                              const OrthonormalisationOptions& options = {},
                                                              OrthonormalisationReport* report = nullptr);

}  // namespace pum
