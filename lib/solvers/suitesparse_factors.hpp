#pragma once
// Internal to lib/solvers (include from .cpp files only: the SuiteSparse headers are heavy).
// Eigen's CHOLMOD and UMFPACK wrappers keep the factor and UMFPACK's Info array protected; these
// subclasses expose the numbers pum reports (fill-in, pivot-based rcond, why a factorisation
// failed) behind one small interface, so linear_solver.cpp runs both through one acceptance
// sequence, and add UMFPACK's conjugate-transposed solve for the 1-norm condition estimate.
#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <limits>
#include <string>

#include "solvers/linear_solver.hpp"

namespace pum::detail {

template <class Scalar>
using SparseColMatrix = Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int>;
template <class Scalar>
using DenseVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

/// Supernodal LLᴴ of the lower triangle. compute(A) must see A alive until the last solve.
template <class Scalar>
class CholmodFactor : public Eigen::CholmodSupernodalLLT<SparseColMatrix<Scalar>, Eigen::Lower> {
 public:
  static constexpr const char* name = "cholmod";
  CholmodFactor() { this->cholmod().print = 0; }  // failures are reported, not printed
  Index factor_nonzeros() { return static_cast<Index>(this->cholmod().lnz); }
  /// (min L_jj / max L_jj)²; NaN after a failed factorisation (there is no complete L).
  double rcond() {
    if (this->info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
    return cholmod_rcond(this->m_cholmodFactor, &this->cholmod());
  }
  std::string failure_reason() const {
    return "not positive definite (factorisation stopped at column " +
           std::to_string(static_cast<Index>(this->m_cholmodFactor->minor)) + ")";
  }
};

/// Unsymmetric LU, real or complex. compute(A) keeps a reference to A (compressed storage), so
/// A must outlive the factor.
template <class Scalar>
class UmfpackFactor : public Eigen::UmfPackLU<SparseColMatrix<Scalar>> {
 public:
  static constexpr const char* name = "umfpack";
  Index factor_nonzeros() const {
    return static_cast<Index>(this->m_umfpackInfo[UMFPACK_LNZ] + this->m_umfpackInfo[UMFPACK_UNZ]);
  }
  /// min|U_jj| / max|U_jj|; also set (0 for an exactly zero pivot) when UMFPACK reports A singular.
  double rcond() const { return this->m_umfpackInfo[UMFPACK_RCOND]; }
  int status() const { return this->m_fact_errorCode; }
  bool singular() const { return status() == UMFPACK_WARNING_singular_matrix; }
  std::string failure_reason() const {
    return singular() ? "singular matrix (zero pivot)"
                      : "factorisation failed (UMFPACK status " + std::to_string(status()) + ")";
  }
  /// x = A⁻ᴴ b (A⁻ᵀ b for real A) with the factors of A: UMFPACK_At solves Aᴴ x = b from the
  /// same L, U (with iterative refinement against A), so no second factorisation is needed.
  /// b, x: length n. Returns false if UMFPACK reports an error.
  bool solve_adjoint(const DenseVector<Scalar>& b, DenseVector<Scalar>& x) const {
    x.resize(b.size());
    const int status = Eigen::umfpack_solve(
        UMFPACK_At, this->mp_matrix.outerIndexPtr(), this->mp_matrix.innerIndexPtr(),
        this->mp_matrix.valuePtr(), x.data(), b.data(), this->m_numeric, this->m_control.data(),
        this->m_umfpackInfo.data());
    return status == UMFPACK_OK;
  }
};

}  // namespace pum::detail
