#pragma once
// Condition number of a diagonally scaled symmetric matrix, S = D^-1/2 K D^-1/2 with D = diag(K):
// the number the enrichment literature reports for PUM/GFEM stiffness matrices (Strouboulis,
// Babuška & Copps 2000), insensitive to the scaling of individual basis functions.
// Matrices that are not SPD (matrix_class.hpp) get S = D^-1/2 A D^-1/2 with D = |diag(A)| and
// κ₂(S) by dense SVD, or κ₁(S) from an LU of S and the Hager–Higham 1-norm estimator; they never
// reach CHOLMOD or Lanczos.
#include <functional>
#include <limits>
#include <string>

#include "solvers/linear_solver.hpp"

namespace pum {

/// The Lanczos tolerance for a reported κ (the pipeline's condition stage): each run stops at a
/// Ritz residual bound ≤ 5e-3 θ. Both Ritz values are lower bounds, θ ≤ λ_max(S) and
/// θ' ≤ λ_max(S⁻¹) = 1/λ_min(S), each within its bound of the eigenvalue, so the κ reported,
/// θ θ', satisfies κ/(1 + 5e-3)² ≤ θ θ' ≤ κ: within 1 % below κ, two significant digits, once
/// the runs have found the extreme eigenvalues (a bound is on the distance to the nearest one;
/// the stopping rule in condition_estimate.cpp asks it to hold for 5 steps, from step 10).
/// tests/solvers/test_condition_estimate.cpp checks the interval against dense eigenvalues.
inline constexpr double condition_report_tolerance = 5e-3;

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
  /// Not SPD: a diagonal entry with |a_jj| ≤ zero_diagonal_threshold · max_i |a_ij| counts as
  /// zero (an exact zero, or one left by cancellation in assembly, ~eps times the column). Such a
  /// column and its row are scaled by d_j = max_i |a_ij| (an empty column by d_j = 1), so a
  /// Lagrange-multiplier block or a Helmholtz node at k²M ≈ K neither divides by zero nor
  /// inflates S by 1/round-off. The count is ConditionEstimate::zero_diagonal_entries.
  double zero_diagonal_threshold = 1e-12;
};

struct ConditionEstimate {
  /// SPD: λ_max/λ_min (= κ₂). Not SPD: κ₂ = σ_max/σ_min ("dense_svd") or the estimate of
  /// κ₁ = ‖S‖₁ ‖S⁻¹‖₁ ("lu_1norm"). +inf if singular, never NaN once returned.
  double condition = std::numeric_limits<double>::quiet_NaN();
  double lambda_min = std::numeric_limits<double>::quiet_NaN();  ///< of S; 0 when semi-definite
  double lambda_max = std::numeric_limits<double>::quiet_NaN();  ///< of S
  /// "dense", "lanczos", or "lanczos (not positive definite)" (SPD); "dense_svd" or "lu_1norm".
  std::string method;
  /// dense: eigenvalues within zero_threshold·λ_max of zero; −1 when not computed (Lanczos).
  Index near_zero_eigenvalues = -1;
  Index lanczos_steps = 0;  ///< total over both Lanczos runs
  /// Lanczos: Ritz residual bounds |λ − θ| ≤ bound for the two extreme eigenvalues; 0 for dense.
  double lambda_max_error_bound = 0.0;
  double lambda_min_error_bound = 0.0;
  /// dense_svd: extreme singular values of S; NaN otherwise.
  double sigma_min = std::numeric_limits<double>::quiet_NaN();
  double sigma_max = std::numeric_limits<double>::quiet_NaN();
  /// dense_svd: singular values ≤ zero_threshold·σ_max; −1 when not computed.
  Index near_zero_singular_values = -1;
  /// lu_1norm: ‖S‖₁ (exact) and the Hager–Higham estimate of ‖S⁻¹‖₁, a lower bound that is
  /// usually exact and rarely low by more than a factor 3 (Higham 1988, §5); NaN otherwise, and
  /// +inf for the inverse when UMFPACK finds a zero pivot.
  double norm_1 = std::numeric_limits<double>::quiet_NaN();
  double inverse_norm_1 = std::numeric_limits<double>::quiet_NaN();
  Index lu_solves = 0;  ///< lu_1norm: solves with S and Sᴴ (at most 11)
  /// Not SPD: diagonal entries that counted as zero (see ConditionOptions::zero_diagonal_threshold).
  Index zero_diagonal_entries = 0;
};

/// The smallest eigenvalue of a sparse symmetric S by Lanczos on S⁻¹ (one CHOLMOD factorisation,
/// one solve per step): 1/θ for the largest Ritz value θ of S⁻¹, which converges in a few steps
/// because the small eigenvalues of S are well separated after inversion. 1/θ ≥ λ_min (Ritz
/// values never exceed λ_max(S⁻¹)); the Ritz residual bound gives |1/λ_min − θ| ≤ error bound.
struct SmallestEigenvalue {
  bool positive_definite = false;  ///< CHOLMOD factorised S; false: nothing else is set
  double lambda_min = 0.0;         ///< 1/θ
  double error_bound = std::numeric_limits<double>::infinity();  ///< on λ_min, from the Ritz residual
  Index steps = 0;
};
SmallestEigenvalue smallest_eigenvalue(const SparseMatrix& S, Index max_steps, double tolerance);
/// The same with S⁻¹ given as `solve` (w = S⁻¹ v) on vectors of size n, e.g. from a dense Cholesky.
SmallestEigenvalue smallest_eigenvalue(const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>& solve,
                                       Index n, Index max_steps, double tolerance);

/// Whether λ_min(S) > floor, certified by a Cholesky factorisation of S − floor·I: it exists iff
/// S − floor·I is positive definite (Sylvester's law of inertia), so no Lanczos run and no
/// estimate of λ_min is needed to compare it with a threshold. The verdict carries the
/// factorisation's round-off, a backward error of a few eps·‖S‖: choose floor well above it.
/// S: n × n sparse symmetric (lower triangle used). `dense`: Eigen's dense LLT instead of
/// CHOLMOD (a few thousand columns, nearly full).
bool smallest_eigenvalue_exceeds(const SparseMatrix& S, double floor, bool dense = false);

/// Extreme eigenvalues and condition number of S = D^-1/2 K D^-1/2.
/// K: n × n sparse symmetric with positive diagonal (a stiffness or Gram matrix).
/// Semi-definite K: λ_min ≈ 0 is reported as 0 and condition = +inf (dense: with the number of
/// near-zero eigenvalues; Lanczos: when CHOLMOD finds S not positive definite).
/// Throws SolverError for a non-symmetric K, a diagonal entry ≤ 0, NaN/Inf entries or an
/// indefinite S (dense); InputError for a non-square K.
ConditionEstimate estimate_condition(const SparseMatrix& K, const ConditionOptions& options = {});

/// Condition number of the Jacobi-scaled matrix chosen by the class of A (matrix_class.hpp).
/// spd: estimate_condition(A, options) above, unchanged. Other classes: S = D^-1/2 A D^-1/2,
/// D = |diag(A)| (zero diagonal entries: see ConditionOptions::zero_diagonal_threshold), and
///   n ≤ options.dense_limit: κ₂(S) = σ_max/σ_min from a dense SVD (O(n³), ~n² doubles);
///       +inf when σ_min ≤ options.zero_threshold · σ_max; method "dense_svd";
///   n > options.dense_limit: κ₁(S) ≈ ‖S‖₁ · est‖S⁻¹‖₁, one UMFPACK LU of S and at most 11
///       solves; +inf for a zero pivot or an estimate ≥ 1/options.zero_threshold (the level at
///       which the dense path calls S singular; κ₁/n ≤ κ₂ ≤ n κ₁); method "lu_1norm".
/// The two methods measure different norms: compare values of one method only.
/// A: n × n sparse. Throws SolverError for NaN/Inf entries, an empty A or a failed LU
/// (other than singular); InputError for a non-square A.
ConditionEstimate estimate_condition(const SparseMatrix& A, MatrixClass cls,
                                     const ConditionOptions& options = {});

/// Complex version. spd (Hermitian positive definite) has no complex Lanczos path and gets the
/// estimate of the other classes: on the dense path σ_max/σ_min = λ_max/λ_min for such S.
ConditionEstimate estimate_condition(const ComplexSparseMatrix& A, MatrixClass cls,
                                     const ConditionOptions& options = {});

}  // namespace pum
