#include "solvers/linear_solver.hpp"

#include <Eigen/Dense>
#include <Eigen/SPQRSupport>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/timer.hpp"
#include "solvers/cholesky_factor.hpp"
#include "solvers/suitesparse_factors.hpp"
#include "solvers/symmetry.hpp"

namespace pum {

struct CholeskyFactor::Impl {
  detail::CholmodFactor<double> factor;
  Index n = 0;
};

namespace {
/// An accepted UMFPACK factor with the matrix it factorised (UMFPACK's solves refine against it).
template <class Scalar>
struct KeptLu {
  explicit KeptLu(const detail::SparseColMatrix<Scalar>& a) : matrix(a) {}
  detail::SparseColMatrix<Scalar> matrix;
  detail::UmfpackFactor<Scalar> factor;
};
}  // namespace

struct LuFactor::Impl {
  std::unique_ptr<KeptLu<double>> real;  // exactly one of the two
  std::unique_ptr<KeptLu<std::complex<double>>> complex;
  Index n = 0;
};

namespace {

std::string describe(const std::string& reason, const std::string& solver, Index unknowns,
                     Index nonzeros, Index rank, double rcond) {
  std::ostringstream s;
  s << "sparse solve failed (" << solver << "): " << reason << " [" << unknowns << " unknowns, "
    << nonzeros << " nonzeros";
  if (rank >= 0) s << ", rank " << rank;
  if (!std::isnan(rcond)) {
    s.precision(3);
    s << ", rcond " << std::scientific << rcond;
  }
  s << "]";
  return s.str();
}

std::string format(double v) {
  std::ostringstream s;
  s.precision(3);
  s << std::scientific << v;
  return s.str();
}

bool is_finite(double v) { return std::isfinite(v); }
bool is_finite(const std::complex<double>& v) {
  return std::isfinite(v.real()) && std::isfinite(v.imag());
}

template <class Scalar>
using Matrix = Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int>;
template <class Scalar>
using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

using detail::CholmodFactor;
using detail::UmfpackFactor;

template <class Scalar>
double max_abs(const Matrix<Scalar>& A) {
  double m = 0.0;
  for (Index j = 0; j < A.outerSize(); ++j)
    for (typename Matrix<Scalar>::InnerIterator it(A, j); it; ++it) m = std::max(m, std::abs(it.value()));
  return m;
}

template <class Scalar>
bool is_symmetric(const Matrix<Scalar>& A, double tolerance) {
  if (A.rows() != A.cols()) return false;
  return max_asymmetry(A) <= tolerance * max_abs(A);
}

template <class Scalar>
double relative_residual(const Matrix<Scalar>& A, const Vector<Scalar>& b, const Vector<Scalar>& x) {
  const double r = (A * x - b).norm();
  const double nb = b.norm();
  return nb > 0.0 ? r / nb : r;
}

// The one acceptance sequence of a direct factorisation (CholmodFactor or UmfpackFactor,
// solvers/suitesparse_factors.hpp): factor, reject a failed or numerically singular
// factorisation by its pivot-based rcond, solve, reject a non-finite x or a residual above
// tolerance. Fills x and the report, or returns why the attempt was rejected; report.rcond is set
// even on rejection, for the error message.
template <class Factor, class Scalar>
std::optional<std::string> run_factorisation(const Matrix<Scalar>& A, const Vector<Scalar>& b,
                                             Vector<Scalar>& x, const SolverOptions& options,
                                             SolveReport& report, Factor& factor) {
  Stopwatch watch;
  factor.compute(A);
  report.factor_seconds = watch.seconds();
  report.rcond = factor.rcond(A);
  if (factor.info() != Eigen::Success) return factor.failure_reason();
  report.factor_nonzeros = factor.factor_nonzeros();
  if (!(report.rcond >= options.singular_rcond)) {
    return "numerically singular (rcond = " + format(report.rcond) + ")";
  }
  watch.restart();
  x = factor.solve(b);
  report.solve_seconds = watch.seconds();
  if (factor.info() != Eigen::Success || !x.allFinite()) return std::string("solve phase failed");
  report.relative_residual = relative_residual(A, b, x);
  if (!(report.relative_residual <= options.residual_tolerance)) {
    return "relative residual " + format(report.relative_residual) + " above tolerance";
  }
  report.solver = Factor::name;
  return std::nullopt;
}

template <class Factor, class Scalar>
std::optional<std::string> run_factorisation(const Matrix<Scalar>& A, const Vector<Scalar>& b,
                                             Vector<Scalar>& x, const SolverOptions& options,
                                             SolveReport& report) {
  Factor factor;
  return run_factorisation(A, b, x, options, report, factor);
}

// Removes from x its component in the numerical null space of A. With A E = Q [R11 R12; 0 0]
// (E the column permutation, R11 rank × rank), the columns of E [−R11⁻¹ R12; I] span null(A);
// every least-squares solution is x_basic + null(A), and the minimum-norm one is orthogonal to it.
template <class Scalar>
void project_out_null_space(const Eigen::SPQR<Matrix<Scalar>>& qr, Vector<Scalar>& x) {
  using Dense = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const Index n = qr.cols();
  const Index r = qr.rank();
  const Index p = n - r;
  const auto R = qr.matrixR();
  const Dense r12 = Dense(R.block(0, r, r, p));
  const Dense z = R.topLeftCorner(r, r).template triangularView<Eigen::Upper>().solve(r12);
  const auto permutation = qr.colsPermutation();
  Dense basis(n, p);
  for (Index i = 0; i < n; ++i) {
    const Index row = permutation.indices()[i];
    if (i < r) {
      basis.row(row) = -z.row(i);
    } else {
      basis.row(row).setZero();
      basis(row, i - r) = Scalar(1);
    }
  }
  const Eigen::HouseholderQR<Dense> orthonormal(basis);
  const Dense q = orthonormal.householderQ() * Dense::Identity(n, p);
  x -= q * (q.adjoint() * x);
}

template <class Scalar>
std::optional<std::string> run_spqr(const Matrix<Scalar>& A, const Vector<Scalar>& b,
                                    Vector<Scalar>& x, const SolverOptions& options,
                                    SolveReport& report) {
  Stopwatch watch;
  Eigen::SPQR<Matrix<Scalar>> qr;
  if (options.spqr_tolerance >= 0.0) qr.setPivotThreshold(options.spqr_tolerance);
  qr.compute(A);
  report.factor_seconds = watch.seconds();
  if (qr.info() != Eigen::Success) return std::string("QR factorisation failed");
  report.rank = qr.rank();
  report.factor_nonzeros = qr.matrixR().nonZeros();
  report.rcond = std::numeric_limits<double>::quiet_NaN();
  watch.restart();
  x = qr.solve(b);
  report.minimum_norm = report.rank == A.cols();
  const Index nullity = A.cols() - report.rank;
  if (nullity > 0 && nullity <= options.minimum_norm_max_nullity) {
    project_out_null_space(qr, x);
    report.minimum_norm = true;
  }
  report.solve_seconds = watch.seconds();
  if (qr.info() != Eigen::Success || !x.allFinite()) return std::string("solve phase failed");
  report.relative_residual = relative_residual(A, b, x);
  report.solver = "spqr";
  return std::nullopt;
}

// A CHOLMOD attempt; a real factor is kept in `keep` when asked for, if CHOLMOD completed it,
// also when the attempt then rejects it (numerically singular by its pivots, or a residual above
// tolerance) and another solver produces x: it is still the Cholesky factor of A, which the
// condition estimate would otherwise compute again (as S's, the same matrix up to the diagonal
// scaling: 8.8 s of the κ stage on q1p4_82, whose solve is perturbed).
template <class Scalar>
std::optional<std::string> run_cholmod(const Matrix<Scalar>& A, const Vector<Scalar>& b, Vector<Scalar>& x,
                                       const SolverOptions& options, SolveReport& report, CholeskyFactor* keep) {
  if constexpr (std::is_same_v<Scalar, double>) {
    if (keep != nullptr) {
      auto impl = std::make_unique<CholeskyFactor::Impl>();
      impl->n = A.cols();
      auto why = run_factorisation(A, b, x, options, report, impl->factor);
      if (!why || impl->factor.info() == Eigen::Success) keep->impl_ = std::move(impl);
      return why;
    }
  }
  return run_factorisation<CholmodFactor<Scalar>>(A, b, x, options, report);
}

// The LU attempt of the LU classes; with `keep`, on a copy of A whose accepted factor is kept.
template <class Scalar>
std::optional<std::string> run_lu(const Matrix<Scalar>& A, const Vector<Scalar>& b, Vector<Scalar>& x,
                                  const SolverOptions& options, SolveReport& report, LuFactor* keep) {
  if (keep == nullptr) return run_factorisation<UmfpackFactor<Scalar>>(A, b, x, options, report);
  auto kept = std::make_unique<KeptLu<Scalar>>(A);
  auto why = run_factorisation(kept->matrix, b, x, options, report, kept->factor);
  if (!why) {
    keep->impl_ = std::make_unique<LuFactor::Impl>();
    keep->impl_->n = A.cols();
    if constexpr (std::is_same_v<Scalar, double>) keep->impl_->real = std::move(kept);
    else keep->impl_->complex = std::move(kept);
  }
  return why;
}

template <class Scalar>
SolveReport solve_impl(const Matrix<Scalar>& A, const Vector<Scalar>& b, Vector<Scalar>& x,
                       MatrixClass cls, const SolverOptions& options, CholeskyFactor* keep = nullptr,
                       LuFactor* keep_lu = nullptr) {
  if (keep != nullptr) keep->impl_.reset();
  if (keep_lu != nullptr) keep_lu->impl_.reset();
  SolveReport report;
  report.unknowns = A.cols();
  report.matrix_nonzeros = A.nonZeros();
  const bool lu_class = cls != MatrixClass::spd && options.kind == SolverKind::automatic;
  const std::string requested = lu_class ? "umfpack+spqr" : to_string(options.kind);
  auto fail = [&](const std::string& solver, const std::string& reason) {
    return SolverError(reason, solver, report.unknowns, report.matrix_nonzeros, report.rank,
                       report.rcond);
  };

  if (b.size() != A.rows()) {
    throw InputError("b", "right-hand side has " + std::to_string(b.size()) +
                              " entries, the matrix has " + std::to_string(A.rows()) + " rows");
  }
  const bool square = A.rows() == A.cols();
  if (!square && (lu_class || (options.kind != SolverKind::spqr && options.kind != SolverKind::automatic))) {
    throw InputError("A", (lu_class ? "a " + to_string(cls) + " system" : requested) +
                              " needs a square matrix, got " + std::to_string(A.rows()) + " × " +
                              std::to_string(A.cols()));
  }
  for (Index j = 0; j < A.outerSize(); ++j)
    for (typename Matrix<Scalar>::InnerIterator it(A, j); it; ++it)
      if (!is_finite(it.value())) {
        throw fail(requested, "matrix entry (" + std::to_string(it.row()) + ", " +
                                  std::to_string(it.col()) + ") is not finite");
      }
  for (Index i = 0; i < b.size(); ++i)
    if (!is_finite(b[i])) throw fail(requested, "right-hand side entry " + std::to_string(i) + " is not finite");

  if (A.cols() == 0) {
    x.resize(0);
    report.solver = "none";
    return report;
  }
  report.symmetric = is_symmetric(A, options.symmetry_tolerance);

  auto finish = [&](SolveReport& r) {
    r.fill_ratio = r.matrix_nonzeros > 0
                       ? static_cast<double>(r.factor_nonzeros) / static_cast<double>(r.matrix_nonzeros)
                       : 0.0;
    return r;
  };
  switch (options.kind) {
    case SolverKind::cholmod:
      if (!report.symmetric) throw fail("cholmod", "matrix is not symmetric (Hermitian)");
      if (auto why = run_cholmod(A, b, x, options, report, keep)) throw fail("cholmod", *why);
      return finish(report);
    case SolverKind::umfpack:
      if (auto why = run_factorisation<UmfpackFactor<Scalar>>(A, b, x, options, report)) throw fail("umfpack", *why);
      return finish(report);
    case SolverKind::spqr:
      if (auto why = run_spqr(A, b, x, options, report)) throw fail("spqr", *why);
      return finish(report);
    case SolverKind::automatic:
      break;
  }

  if (lu_class) {
    // LU classes: UMFPACK, then SPQR for a singular but consistent system. CHOLMOD is never
    // tried: on an indefinite matrix it fails only after factoring up to the first negative
    // pivot, which for Helmholtz can be most of the matrix.
    Stopwatch rejected;
    SolveReport lu = report;
    const auto lu_why = run_lu(A, b, x, options, lu, keep_lu);
    if (!lu_why) return finish(lu);
    const std::string reasons = to_string(cls) + " system: umfpack: " + *lu_why;
    const double fallback_seconds = rejected.seconds();
    SolveReport qr = report;
    auto qr_fail = [&](const std::string& why) {
      return SolverError(reasons + "; spqr: " + why, "umfpack+spqr", report.unknowns,
                         report.matrix_nonzeros, qr.rank, lu.rcond);
    };
    if (auto qr_why = run_spqr(A, b, x, options, qr)) throw qr_fail(*qr_why);
    if (!(qr.relative_residual <= options.residual_tolerance)) {
      throw qr_fail("singular and inconsistent: rank " + std::to_string(qr.rank) + " of " +
                    std::to_string(A.cols()) + ", least-squares relative residual " +
                    format(qr.relative_residual) + " above tolerance");
    }
    qr.fallback_reason = reasons;
    qr.fallback_seconds = fallback_seconds;
    return finish(qr);
  }

  // automatic (spd class): cheapest first; each rejection is recorded.
  Stopwatch rejected;
  double fallback_seconds = 0.0;
  std::string reasons;
  bool skip_lu = false;
  if (report.symmetric) {
    SolveReport attempt = report;
    const auto why = run_cholmod(A, b, x, options, attempt, keep);
    if (!why) return finish(attempt);
    reasons = "cholmod: " + *why;
    // A successful Cholesky with a tiny pivot means symmetric semi-definite: LU cannot do better.
    skip_lu = why->rfind("numerically singular", 0) == 0;
  }
  if (square && !skip_lu) {
    SolveReport attempt = report;
    const auto why = run_factorisation<UmfpackFactor<Scalar>>(A, b, x, options, attempt);
    if (!why) {
      attempt.fallback_reason = reasons;
      attempt.fallback_seconds = rejected.seconds() - attempt.factor_seconds - attempt.solve_seconds;
      return finish(attempt);
    }
    reasons += (reasons.empty() ? "" : "; ") + std::string("umfpack: ") + *why;
  }
  fallback_seconds = rejected.seconds();
  SolveReport attempt = report;
  if (auto why = run_spqr(A, b, x, options, attempt)) {
    throw fail("automatic", reasons + "; spqr: " + *why);
  }
  attempt.fallback_reason = reasons;
  attempt.fallback_seconds = fallback_seconds;
  return finish(attempt);
}

}  // namespace

CholeskyFactor::CholeskyFactor() = default;
CholeskyFactor::~CholeskyFactor() = default;
CholeskyFactor::CholeskyFactor(CholeskyFactor&&) noexcept = default;
CholeskyFactor& CholeskyFactor::operator=(CholeskyFactor&&) noexcept = default;

Index CholeskyFactor::size() const { return impl_ ? impl_->n : 0; }

void CholeskyFactor::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  if (!impl_) throw SolverError("no factor kept", "cholmod", 0, 0, -1);
  x = impl_->factor.solve(b);
  if (impl_->factor.info() != Eigen::Success) throw SolverError("solve phase failed", "cholmod", impl_->n, 0, -1);
}

std::pair<double, Index> CholeskyFactor::smallest_relative_pivot(const SparseMatrix& A) const {
  if (!impl_ || A.rows() != impl_->n) return {std::numeric_limits<double>::quiet_NaN(), -1};
  return impl_->factor.smallest_relative_pivot(A);
}

LuFactor::LuFactor() = default;
LuFactor::~LuFactor() = default;
LuFactor::LuFactor(LuFactor&&) noexcept = default;
LuFactor& LuFactor::operator=(LuFactor&&) noexcept = default;

Index LuFactor::size() const { return impl_ ? impl_->n : 0; }
bool LuFactor::is_complex() const { return impl_ && impl_->complex != nullptr; }

namespace {
template <class Scalar>
void lu_solve(const std::unique_ptr<KeptLu<Scalar>>& kept, Index n, const Vector<Scalar>& b, Vector<Scalar>& x,
              bool adjoint) {
  if (!kept) throw SolverError("no LU factor of this scalar type kept", "umfpack", n, 0, -1);
  bool ok = true;
  if (adjoint) {
    ok = kept->factor.solve_adjoint(b, x);
  } else {
    x = kept->factor.solve(b);
    ok = kept->factor.info() == Eigen::Success;
  }
  if (!ok) throw SolverError("solve phase failed", "umfpack", n, 0, -1);
}
}  // namespace

void LuFactor::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, bool adjoint) const {
  if (!impl_) throw SolverError("no factor kept", "umfpack", 0, 0, -1);
  lu_solve(impl_->real, impl_->n, b, x, adjoint);
}

void LuFactor::solve(const Eigen::VectorXcd& b, Eigen::VectorXcd& x, bool adjoint) const {
  if (!impl_) throw SolverError("no factor kept", "umfpack", 0, 0, -1);
  lu_solve(impl_->complex, impl_->n, b, x, adjoint);
}

SolveReport solve_system(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, MatrixClass cls,
                         const SolverOptions& options, CholeskyFactor& cholesky, LuFactor& lu) {
  return solve_impl<double>(A, b, x, cls, options, &cholesky, &lu);
}

SolveReport solve_system(const ComplexSparseMatrix& A, const Eigen::VectorXcd& b, Eigen::VectorXcd& x,
                         MatrixClass cls, const SolverOptions& options, LuFactor& lu) {
  return solve_impl<std::complex<double>>(A, b, x, cls, options, nullptr, &lu);
}

SolveReport solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  const SolverOptions& options, CholeskyFactor& factor) {
  return solve_impl<double>(A, b, x, MatrixClass::spd, options, &factor);
}

SolveReport solve_system(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                         MatrixClass cls, const SolverOptions& options, CholeskyFactor& factor) {
  return solve_impl<double>(A, b, x, cls, options, &factor);
}

SolverError::SolverError(const std::string& reason_, std::string solver_, Index unknowns_,
                         Index nonzeros_, Index rank_, double rcond_)
    : NumericalError(describe(reason_, solver_, unknowns_, nonzeros_, rank_, rcond_)),
      solver(std::move(solver_)),
      unknowns(unknowns_),
      nonzeros(nonzeros_),
      rank(rank_),
      reason(reason_),
      rcond(rcond_) {}

SolveReport solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  const SolverOptions& options) {
  return solve_impl<double>(A, b, x, MatrixClass::spd, options);
}

SolveReport solve(const ComplexSparseMatrix& A, const Eigen::VectorXcd& b, Eigen::VectorXcd& x,
                  const SolverOptions& options) {
  return solve_impl<std::complex<double>>(A, b, x, MatrixClass::spd, options);
}

SolveReport solve_system(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                         MatrixClass cls, const SolverOptions& options) {
  return solve_impl<double>(A, b, x, cls, options);
}

SolveReport solve_system(const ComplexSparseMatrix& A, const Eigen::VectorXcd& b,
                         Eigen::VectorXcd& x, MatrixClass cls, const SolverOptions& options) {
  return solve_impl<std::complex<double>>(A, b, x, cls, options);
}

std::string to_string(SolverKind kind) {
  switch (kind) {
    case SolverKind::automatic: return "automatic";
    case SolverKind::cholmod: return "cholmod";
    case SolverKind::umfpack: return "umfpack";
    case SolverKind::spqr: return "spqr";
  }
  return "unknown";
}

}  // namespace pum
