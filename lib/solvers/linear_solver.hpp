#pragma once
// Sparse direct solvers through Eigen's SuiteSparse modules.
#include <complex>
#include <limits>
#include <string>

#include <Eigen/SparseCore>

#include "core/errors.hpp"
#include "core/types.hpp"
#include "solvers/matrix_class.hpp"

namespace pum {

enum class SolverKind {
  automatic,  ///< CHOLMOD if symmetric positive definite, else UMFPACK; SPQR if rank-deficient
  cholmod,    ///< symmetric positive definite
  umfpack,    ///< general (real or complex) LU
  spqr,       ///< rank-revealing QR, least-squares / minimum-norm for rank-deficient systems
};

struct SolverOptions {
  SolverKind kind = SolverKind::automatic;
  /// SPQR rank tolerance; negative selects SuiteSparse's default (20·(m+n)·eps·max column norm).
  double spqr_tolerance = -1.0;
  /// A is taken as symmetric (Hermitian) when max|A − Aᴴ| ≤ symmetry_tolerance · max|A|.
  double symmetry_tolerance = 1e-12;
  /// A factorisation whose pivot-based reciprocal condition estimate (CHOLMOD: that of the
  /// diagonally scaled D^-1/2 A D^-1/2, min L_jj² / A_pp over the eliminated columns p; UMFPACK:
  /// min|U_jj| / max|U_jj|) is below this counts as singular.
  double singular_rcond = 1e-14;
  /// CHOLMOD and UMFPACK results with ‖Ax − b‖/‖b‖ above this count as failed.
  double residual_tolerance = 1e-8;
  /// SPQR on a rank-deficient matrix: the basic solution is projected onto the complement of the
  /// numerical null space (giving the minimum-norm least-squares solution) when the nullity is at
  /// most this; the projection costs O(n · nullity²).
  Index minimum_norm_max_nullity = 64;
};

/// What a solve did and what it cost.
struct SolveReport {
  std::string solver;           ///< "cholmod", "umfpack" or "spqr": the one that produced x
  Index unknowns = 0;
  Index matrix_nonzeros = 0;
  Index factor_nonzeros = 0;    ///< nnz(L) (CHOLMOD), nnz(L)+nnz(U) (UMFPACK), nnz(R) (SPQR)
  double fill_ratio = 0.0;      ///< factor_nonzeros / matrix_nonzeros
  Index rank = -1;              ///< numerical rank from SPQR; −1 where not computed
  double factor_seconds = 0.0;
  double solve_seconds = 0.0;
  double relative_residual = 0.0;  ///< ‖Ax − b‖ / ‖b‖ (‖Ax − b‖ when b = 0)
  /// Pivot-based reciprocal condition estimate of the factorisation that produced x (see
  /// SolverOptions::singular_rcond); NaN for SPQR.
  double rcond = std::numeric_limits<double>::quiet_NaN();
  bool symmetric = false;       ///< A passed the symmetry (Hermitian) test
  /// automatic: seconds spent in the attempts that were rejected (not in factor/solve_seconds).
  double fallback_seconds = 0.0;
  bool minimum_norm = false;    ///< SPQR: x is the minimum-norm least-squares solution
  /// automatic: why the solvers tried before `solver` were rejected ("" if the first one worked).
  std::string fallback_reason;
};

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using ComplexSparseMatrix = Eigen::SparseMatrix<std::complex<double>, Eigen::ColMajor, int>;

/// A sparse direct solve failed, or its input holds NaN/Inf. what() reads
/// "sparse solve failed (<solver>): <reason> [<n> unknowns, <nnz> nonzeros, rank r, rcond c]",
/// rank and rcond only where known.
class SolverError : public NumericalError {
 public:
  SolverError(const std::string& reason, std::string solver, Index unknowns, Index nonzeros,
              Index rank, double rcond = std::numeric_limits<double>::quiet_NaN());
  /// "cholmod", "umfpack", "spqr", "automatic" (the spd chain), "umfpack+spqr" (the LU chain of
  /// solve_system), ...
  std::string solver;
  Index unknowns;
  Index nonzeros;      ///< nnz(A)
  Index rank;          ///< numerical rank if known, else −1
  std::string reason;
  /// Pivot-based reciprocal condition of the failed factorisation (SolveReport::rcond); NaN if
  /// no factorisation got that far.
  double rcond;
};

/// Solves A x = b (least squares for SPQR) with the solver chosen by `options.kind`; automatic
/// is solve_system's spd policy, which also serves matrices of unknown class.
/// A: m × n sparse (square unless SPQR), b: length m; x is resized to n.
/// automatic: symmetric A -> CHOLMOD; not positive definite -> UMFPACK; singular, rcond below
/// options.singular_rcond or residual above options.residual_tolerance -> SPQR (rank reported).
/// Throws SolverError when the chosen solver fails or A, b hold NaN/Inf; InputError on
/// mismatched sizes.
SolveReport solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  const SolverOptions& options = {});

/// Complex version: CHOLMOD for Hermitian positive definite A, UMFPACK otherwise, SPQR last.
SolveReport solve(const ComplexSparseMatrix& A, const Eigen::VectorXcd& b, Eigen::VectorXcd& x,
                  const SolverOptions& options = {});

/// Solves the square system A x = b with the solver the matrix class calls for (matrix_class.hpp).
/// A: n × n sparse, b: length n; x is resized to n.
///   options.kind ≠ automatic: that solver, exactly as solve(A, b, x, options);
///   spd: the automatic chain of solve() (CHOLMOD, UMFPACK, SPQR);
///   symmetric_indefinite, complex_symmetric, general: UMFPACK LU, never CHOLMOD. When UMFPACK
///   rejects A (zero pivot, rcond below options.singular_rcond, residual above
///   options.residual_tolerance) SPQR takes over; its rank-revealing solution is accepted only if
///   the system is consistent (relative residual ≤ options.residual_tolerance), because a
///   least-squares answer to a singular PDE system (a Helmholtz resonance, a missing constraint)
///   is not a solution. report.fallback_reason then says why UMFPACK was rejected.
/// Throws SolverError (solver "umfpack+spqr", the class and both reasons in `reason`, UMFPACK's
/// rcond in `rcond`, SPQR's rank in `rank`) when neither gives a solution or A, b hold NaN/Inf;
/// InputError on mismatched sizes or a non-square A.
SolveReport solve_system(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                         MatrixClass cls, const SolverOptions& options = {});

/// Complex version: spd means Hermitian positive definite; complex_symmetric (A = Aᵀ) and the
/// other classes get UMFPACK's complex LU.
SolveReport solve_system(const ComplexSparseMatrix& A, const Eigen::VectorXcd& b,
                         Eigen::VectorXcd& x, MatrixClass cls, const SolverOptions& options = {});

/// "automatic", "cholmod", "umfpack" or "spqr".
std::string to_string(SolverKind kind);

}  // namespace pum
