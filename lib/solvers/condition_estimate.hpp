#pragma once
// Condition number of a diagonally scaled symmetric matrix, S = D^-1/2 K D^-1/2 with D = diag(K):
// the number the enrichment literature reports for PUM/GFEM stiffness matrices (Strouboulis,
// Babuška & Copps 2000), insensitive to the scaling of individual basis functions.
#include <limits>
#include <string>

#include "solvers/linear_solver.hpp"

namespace pum {

struct ConditionOptions {
  /// n ≤ dense_limit: all eigenvalues of S from a dense symmetric eigensolver (O(n³));
  /// above: Lanczos on S for λ_max and Lanczos on S⁻¹ (CHOLMOD-factorised) for λ_min.
  Index dense_limit = 2000;
  /// Lanczos steps per run (without reorthogonalisation: O(n) memory).
  Index max_lanczos_steps = 300;
  /// Plain Lanczos steps on S for λ_max before switching to shift-invert (σI − S)⁻¹ with
  /// σ > λ_max found by CHOLMOD; the clustered top of the spectrum needs the shift.
  Index lanczos_steps_before_shift = 60;
  /// Lanczos stops when the Ritz residual bound β_k |s_k| ≤ lanczos_tolerance · θ.
  double lanczos_tolerance = 1e-9;
  /// Dense: eigenvalues |λ| ≤ zero_threshold · λ_max count as zero (S is then semi-definite).
  double zero_threshold = 1e-12;
  /// K is accepted as symmetric when max|K − Kᵀ| ≤ symmetry_tolerance · max|K|.
  double symmetry_tolerance = 1e-12;
};

struct ConditionEstimate {
  double condition = std::numeric_limits<double>::quiet_NaN();  ///< λ_max/λ_min; +inf if singular
  double lambda_min = std::numeric_limits<double>::quiet_NaN();  ///< of S; 0 when semi-definite
  double lambda_max = std::numeric_limits<double>::quiet_NaN();  ///< of S
  std::string method;  ///< "dense", "lanczos", or "lanczos (not positive definite)"
  /// dense: eigenvalues within zero_threshold·λ_max of zero; −1 when not computed (Lanczos).
  Index near_zero_eigenvalues = -1;
  Index lanczos_steps = 0;  ///< total over both Lanczos runs
  /// Lanczos: Ritz residual bounds |λ − θ| ≤ bound for the two extreme eigenvalues; 0 for dense.
  double lambda_max_error_bound = 0.0;
  double lambda_min_error_bound = 0.0;
};

/// Extreme eigenvalues and condition number of S = D^-1/2 K D^-1/2.
/// K: n × n sparse symmetric with positive diagonal (a stiffness or Gram matrix).
/// Semi-definite K: λ_min ≈ 0 is reported as 0 and condition = +inf (dense: with the number of
/// near-zero eigenvalues; Lanczos: when CHOLMOD finds S not positive definite).
/// Throws SolverError for a non-symmetric K, a diagonal entry ≤ 0, NaN/Inf entries or an
/// indefinite S (dense); InputError for a non-square K.
ConditionEstimate estimate_condition(const SparseMatrix& K, const ConditionOptions& options = {});

}  // namespace pum
