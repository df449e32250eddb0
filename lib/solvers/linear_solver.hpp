#pragma once
// Sparse direct solvers through Eigen's SuiteSparse modules.
#include <complex>
#include <string>

#include <Eigen/SparseCore>

#include "core/types.hpp"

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
  double relative_residual = 0.0;  ///< ‖Ax − b‖ / ‖b‖
};

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using ComplexSparseMatrix = Eigen::SparseMatrix<std::complex<double>, Eigen::ColMajor, int>;

}  // namespace pum
