#pragma once
// Semi-definite systems K x = b (linearly dependent PUM/GFEM shape functions kept in the space):
// Babuška's perturbation with iterative refinement (Strouboulis, Babuška & Copps 2000, §4.2).
#include "solvers/linear_solver.hpp"

namespace pum {

struct PerturbedSolveOptions {
  /// Perturbation relative to the diagonal: K_ε = K + ε·diag(K), i.e. ε·I added to the
  /// diagonally scaled matrix D^-1/2 K D^-1/2 (whose diagonal is 1).
  double epsilon = 1e-12;
  /// If CHOLMOD rejects K_ε (round-off makes a semi-definite K slightly indefinite), ε is raised
  /// ×100 and the factorisation retried, up to this value.
  double max_epsilon = 1e-6;
  /// Stop when the energy of the correction is this small relative to the energy of the
  /// iterate: e_kᵀ K e_k ≤ tolerance · x_kᵀ K x_k (the criterion of Strouboulis et al.).
  /// The iteration also stops when the ratio stagnates (round-off) with the residual below
  /// residual_tolerance.
  double tolerance = 1e-20;
  int max_iterations = 100;
  /// After convergence, ‖b − K x‖/‖b‖ above this means b is not consistent with the null space.
  double residual_tolerance = 1e-8;
  /// K is accepted as symmetric when max|K − Kᵀ| ≤ symmetry_tolerance · max|K|.
  double symmetry_tolerance = 1e-12;
};

struct PerturbedSolveReport {
  SolveReport solve;        ///< the CHOLMOD factorisation of K_ε and the final residual
  int iterations = 0;       ///< refinement steps after x_0 = K_ε⁻¹ b
  double energy_ratio = 0.0;  ///< e_kᵀ K e_k / x_kᵀ K x_k at the last step
  double epsilon = 0.0;     ///< the perturbation used (≥ options.epsilon after retries)
};

/// Solves the symmetric positive semi-definite system K x = b, b in the range of K:
///   x_0 = K_ε⁻¹ b,  x_{k+1} = x_k + K_ε⁻¹ (b − K x_k),  K_ε = K + ε diag(K).
/// The error contracts by ε/(λ + ε) per step in every eigendirection of the scaled matrix with
/// eigenvalue λ > 0, and null-space components are excited only by round-off (the forward error
/// of the K_ε solves, κ(K_ε)·eps ~ eps/ε relative, times a size-dependent constant), so x is the
/// minimum-norm solution of the scaled system plus a null-space part that K does not see.
/// K: n × n sparse, symmetric, positive diagonal; b: length n; x resized to n.
/// Throws SolverError if K is not symmetric, has a diagonal entry ≤ 0 or NaN/Inf, K_ε is not
/// positive definite (K indefinite), the iteration does not converge, or b is inconsistent.
PerturbedSolveReport solve_perturbed(const SparseMatrix& K, const Eigen::VectorXd& b,
                                     Eigen::VectorXd& x, const PerturbedSolveOptions& options = {});

}  // namespace pum
