#pragma once
// The CHOLMOD factor of the SPD system a solve computed (accepted, or rejected as numerically
// singular before a fallback solved it), kept for later solves with the same matrix: the
// condition estimate's λ_min by Lanczos on S⁻¹ = D^1/2 K⁻¹ D^1/2 (S = D^-1/2 K D^-1/2,
// D = diag(K)) needs no second factorisation of S (issue 15, item 4). Opaque: the SuiteSparse
// headers stay in lib/solvers/*.cpp. A separate header from linear_solver.hpp, which most of
// lib/ includes.
#include <memory>
#include <utility>

#include "solvers/condition_estimate.hpp"
#include "solvers/linear_solver.hpp"

namespace pum {

class CholeskyFactor {
 public:
  CholeskyFactor();
  ~CholeskyFactor();
  CholeskyFactor(CholeskyFactor&&) noexcept;
  CholeskyFactor& operator=(CholeskyFactor&&) noexcept;
  /// No factor: CHOLMOD did not complete a factorisation of A (not tried, as for the LU classes,
  /// or not positive definite) or was not asked to keep it. A factor that CHOLMOD completed but
  /// the solve rejected (numerically singular by its pivots, a residual above tolerance; UMFPACK,
  /// SPQR or the caller's perturbed solve then produced x) is kept: it is still A's.
  bool empty() const { return impl_ == nullptr; }
  /// Order n of the factorised matrix; 0 when empty.
  Index size() const;
  /// x = A⁻¹ b with the kept factor of A; b: length size(). Throws SolverError when empty or the
  /// CHOLMOD solve fails.
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;

  /// The smallest relative pivot L_jj² / A_pp of P A Pᵀ = L Lᵀ (p the column CHOLMOD eliminated
  /// j-th) and p: the squared relative residual, in A's inner product, of column p against the
  /// columns eliminated before it. A must be the factorised matrix (its order is checked).
  /// {NaN, −1} when empty or of another order.
  std::pair<double, Index> smallest_relative_pivot(const SparseMatrix& A) const;

  struct Impl;  // the CHOLMOD factor (linear_solver.cpp)
  std::unique_ptr<Impl> impl_;
};

/// The UMFPACK factor of an LU-class system (symmetric indefinite, complex symmetric, general;
/// real or complex) that a solve accepted, with its own copy of A (UMFPACK's solves refine
/// against A): the condition estimate's 1-norm estimator needs S⁻¹ and S⁻ᴴ of S = D^-1/2 A D^-1/2,
/// D^1/2 A⁻¹ D^1/2 and D^1/2 A⁻ᴴ D^1/2, so it need not factorise S again (issue 15, item 4: on the
/// k = 60 Helmholtz system κ's own LU cost 1.3× the solve). Opaque like CholeskyFactor.
class LuFactor {
 public:
  LuFactor();
  ~LuFactor();
  LuFactor(LuFactor&&) noexcept;
  LuFactor& operator=(LuFactor&&) noexcept;
  /// No factor: no LU-class solve accepted one (not tried, rejected, or SPQR solved).
  bool empty() const { return impl_ == nullptr; }
  /// Order of the factorised matrix; 0 when empty.
  Index size() const;
  /// Whether the factor is of a complex matrix.
  bool is_complex() const;
  /// x = A⁻¹ b (adjoint: x = A⁻ᴴ b) with the kept factor; b: length size(). Throws SolverError
  /// when empty, of the other scalar type, or the UMFPACK solve fails.
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, bool adjoint = false) const;
  void solve(const Eigen::VectorXcd& b, Eigen::VectorXcd& x, bool adjoint = false) const;

  struct Impl;  // the UMFPACK factor and its matrix (linear_solver.cpp)
  std::unique_ptr<Impl> impl_;
};

/// solve_system(A, b, x, cls, options) that also keeps, for the LU classes, the UMFPACK factor
/// the solve accepted in `lu` (else `lu` is empty); `cholesky` as below.
SolveReport solve_system(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                         MatrixClass cls, const SolverOptions& options, CholeskyFactor& cholesky, LuFactor& lu);
SolveReport solve_system(const ComplexSparseMatrix& A, const Eigen::VectorXcd& b, Eigen::VectorXcd& x,
                         MatrixClass cls, const SolverOptions& options, LuFactor& lu);

/// estimate_condition(A, cls, options) with the solve's factors: for cls == spd λ_min from
/// `cholesky` (as below), for the LU classes above the dense limit the 1-norm estimate from `lu`
/// (D^1/2 A⁻¹ D^1/2 applied with A's factor; an empty factor or one of another order: a fresh LU
/// of S, as without it).
ConditionEstimate estimate_condition(const SparseMatrix& A, MatrixClass cls, const ConditionOptions& options,
                                     const CholeskyFactor& cholesky, const LuFactor& lu);
ConditionEstimate estimate_condition(const ComplexSparseMatrix& A, MatrixClass cls, const ConditionOptions& options,
                                     const LuFactor& lu);

/// solve(A, b, x, options) of linear_solver.hpp, unchanged, that also leaves in `factor` the
/// CHOLMOD factor of A when CHOLMOD completed one (see empty(); else `factor` is empty). Throws
/// as solve() does; the factor of a rejected attempt is kept then too.
SolveReport solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  const SolverOptions& options, CholeskyFactor& factor);
/// solve_system(A, b, x, cls, options) likewise.
SolveReport solve_system(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                         MatrixClass cls, const SolverOptions& options, CholeskyFactor& factor);

/// estimate_condition(K, options) (SPD) with λ_min from the given factor of K instead of a
/// CHOLMOD factorisation of S: w = S⁻¹ v = D^1/2 K⁻¹ D^1/2 v. `factor_of_K` must be the factor of
/// this K (the caller's promise; only its order is checked). An empty factor, one of another
/// order, or the dense path: exactly estimate_condition(K, options).
ConditionEstimate estimate_condition(const SparseMatrix& K, const ConditionOptions& options,
                                     const CholeskyFactor& factor_of_K);
/// estimate_condition(A, cls, options) with the factor used for cls == spd as above.
ConditionEstimate estimate_condition(const SparseMatrix& A, MatrixClass cls, const ConditionOptions& options,
                                     const CholeskyFactor& factor_of_A);

}  // namespace pum
