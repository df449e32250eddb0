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
#include <utility>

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
  /// The pivot-based reciprocal condition of the diagonally scaled S = D^-1/2 A D^-1/2 (D =
  /// diag(A)): S's factor is D^-1/2 L, its largest pivot the first, S_pp = 1, so (min / max of its
  /// diagonal)² is the smallest relative pivot below. CHOLMOD's own (min L_jj / max L_jj)² of A
  /// also measures A's scaling: an enriched crack space (FE P1, 160² cells) with relative pivots
  /// ≥ 1.3e-7 read 4e-15 and was rejected as singular. Cholesky's accuracy is that of S (van der
  /// Sluis), κ is reported for S (solvers/condition_estimate.hpp). NaN after a failed factorisation.
  double rcond(const SparseColMatrix<Scalar>& a) const { return smallest_relative_pivot(a).first; }
  /// The smallest relative pivot L_jj² / A_pp of a completed factorisation P A Pᵀ = L Lᴴ (p the
  /// column of A that CHOLMOD eliminated j-th) and that column: L_jj² is the squared residual of
  /// column p against the columns eliminated before it, in A's inner product, so the ratio is the
  /// squared relative residual of that function in the system's own norm (the energy norm of a
  /// Galerkin matrix). {NaN, −1} without a completed factor. O(n) over the supernodes' diagonals.
  std::pair<double, Index> smallest_relative_pivot(const SparseColMatrix<Scalar>& a) const {
    const cholmod_factor* l = this->m_cholmodFactor;
    if (this->info() != Eigen::Success || l == nullptr || !l->is_super || l->minor < l->n)
      return {std::numeric_limits<double>::quiet_NaN(), -1};
    const auto* super = static_cast<const int*>(l->super);
    const auto* pi = static_cast<const int*>(l->pi);
    const auto* px = static_cast<const int*>(l->px);
    const auto* x = static_cast<const Scalar*>(l->x);
    const auto* perm = static_cast<const int*>(l->Perm);
    const auto diagonal = a.diagonal();
    std::pair<double, Index> smallest{std::numeric_limits<double>::infinity(), -1};
    for (std::size_t s = 0; s < l->nsuper; ++s) {
      const int rows = pi[s + 1] - pi[s];
      for (int j = super[s]; j < super[s + 1]; ++j) {
        const int local = j - super[s];
        const double pivot = std::norm(x[px[s] + static_cast<std::ptrdiff_t>(local) * rows + local]);
        const Index column = perm != nullptr ? perm[j] : j;
        const double relative = pivot / std::abs(diagonal[column]);
        if (!(relative >= smallest.first)) smallest = {relative, column};
      }
    }
    return smallest;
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
  /// (The argument, unused, gives it CholmodFactor::rcond's form.)
  double rcond(const SparseColMatrix<Scalar>&) const { return this->m_umfpackInfo[UMFPACK_RCOND]; }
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
