// Condition estimates for the matrix classes that are not SPD (matrix_class.hpp): dense SVD for
// small systems, LU + Hager–Higham 1-norm estimation for large ones. Nothing here calls CHOLMOD
// or Lanczos, which assume a positive definite S.
#include <Eigen/Dense>
#include <Eigen/SVD>
#include <cmath>
#include <complex>
#include <limits>

#include "solvers/condition_estimate.hpp"
#include "solvers/cholesky_factor.hpp"
#include "solvers/suitesparse_factors.hpp"

namespace pum {

namespace {

template <class Scalar>
using Matrix = detail::SparseColMatrix<Scalar>;
template <class Scalar>
using Vector = detail::DenseVector<Scalar>;

constexpr double infinity = std::numeric_limits<double>::infinity();

template <class Scalar>
SolverError condition_error(const std::string& reason, const Matrix<Scalar>& A) {
  return SolverError(reason, "condition_estimate", A.cols(), A.nonZeros(), -1);
}

template <class Scalar>
constexpr bool is_complex_scalar = !std::is_same_v<Scalar, double>;

bool is_finite(double v) { return std::isfinite(v); }
bool is_finite(const std::complex<double>& v) {
  return std::isfinite(v.real()) && std::isfinite(v.imag());
}

// The sign used by the 1-norm estimator: ±1 (DLACN2), or v/|v| with 1 for v = 0 (ZLACN2).
double unit_sign(double v) { return v >= 0.0 ? 1.0 : -1.0; }
std::complex<double> unit_sign(const std::complex<double>& v) {
  const double magnitude = std::abs(v);
  return magnitude > std::numeric_limits<double>::min() ? v / magnitude : std::complex<double>(1.0);
}

// Estimate of ‖B‖₁ from products with B and Bᴴ only: Hager (1984) as refined by Higham (1988),
// "FORTRAN codes for estimating the one-norm of a real or complex matrix, with applications to
// condition estimation", ACM TOMS 14(4), 381–396; the control flow follows LAPACK's DLACN2 (real)
// and ZLACN2 (complex). The result is ‖B x‖₁ for some ‖x‖₁ = 1, hence a lower bound on ‖B‖₁.
// `apply(x, y)` sets y = B x, `apply_adjoint(x, y)` sets y = Bᴴ x; `products` counts both.
template <class Scalar, class Apply, class ApplyAdjoint>
double one_norm_estimate(Index n, const Apply& apply, const ApplyAdjoint& apply_adjoint,
                         Index& products) {
  constexpr bool is_complex = Eigen::NumTraits<Scalar>::IsComplex;
  constexpr int max_iterations = 5;  // ITMAX of DLACN2/ZLACN2
  auto signs = [](const Vector<Scalar>& v) {
    return Vector<Scalar>(v.unaryExpr([](const Scalar& s) { return Scalar(unit_sign(s)); }));
  };
  Vector<Scalar> x = Vector<Scalar>::Constant(n, Scalar(1.0 / static_cast<double>(n)));
  Vector<Scalar> y, z;
  apply(x, y);
  ++products;
  if (n == 1) return std::abs(y[0]);
  double estimate = y.cwiseAbs().sum();
  Vector<Scalar> xi = signs(y);
  apply_adjoint(xi, z);
  ++products;
  Index j = 0;
  z.cwiseAbs().maxCoeff(&j);
  for (int iteration = 2;; ++iteration) {
    x.setZero();
    x[j] = Scalar(1.0);
    apply(x, y);
    ++products;
    const double previous = estimate;
    const double current = y.cwiseAbs().sum();
    // LAPACK keeps the new value even when it is smaller; both are ‖B x‖₁ with ‖x‖₁ = 1, lower
    // bounds on ‖B‖₁, so keeping the larger is never worse.
    estimate = std::max(previous, current);
    const Vector<Scalar> xi_next = signs(y);
    // Real case: a repeated sign vector means the estimator has converged (Higham 1988, §3).
    // ZLACN2 omits this test, since complex signs rarely repeat exactly.
    if (!is_complex && (xi_next.array() == xi.array()).all()) break;
    if (current <= previous) break;  // no progress: cycling
    xi = xi_next;
    apply_adjoint(xi, z);
    ++products;
    const Index j_last = j;
    z.cwiseAbs().maxCoeff(&j);
    if (std::abs(z[j_last]) == std::abs(z[j]) || iteration >= max_iterations) break;
  }
  // Higham's extra test vector x_i = (−1)^i (1 + i/(n−1)), ‖x‖₁ = 3n/2: it catches the matrices
  // on which Hager's iteration stalls at a local maximum (Higham 1988, §4).
  for (Index i = 0; i < n; ++i) {
    const double magnitude = 1.0 + static_cast<double>(i) / static_cast<double>(n - 1);
    x[i] = Scalar(i % 2 == 0 ? magnitude : -magnitude);
  }
  apply(x, y);
  ++products;
  return std::max(estimate, 2.0 * y.cwiseAbs().sum() / (3.0 * static_cast<double>(n)));
}

template <class Scalar>
ConditionEstimate estimate_lu_class(const Matrix<Scalar>& A, const ConditionOptions& options,
                                    const LuFactor* factor_of_A = nullptr) {
  if (A.rows() != A.cols()) {
    throw InputError("A", "condition estimate needs a square matrix, got " +
                              std::to_string(A.rows()) + " × " + std::to_string(A.cols()));
  }
  const Index n = A.cols();
  if (n == 0) throw condition_error("empty matrix", A);
  ConditionEstimate estimate;

  // Jacobi scaling with D = |diag(A)|; a zero diagonal falls back to the column's largest entry.
  Eigen::VectorXd column_max = Eigen::VectorXd::Zero(n);
  for (Index j = 0; j < A.outerSize(); ++j)
    for (typename Matrix<Scalar>::InnerIterator it(A, j); it; ++it) {
      if (!is_finite(it.value())) {
        throw condition_error("matrix entry (" + std::to_string(it.row()) + ", " +
                                  std::to_string(it.col()) + ") is not finite",
                              A);
      }
      column_max[j] = std::max(column_max[j], std::abs(it.value()));
    }
  const Eigen::VectorXd diagonal = A.diagonal().cwiseAbs();
  Eigen::VectorXd inverse_root(n);
  for (Index j = 0; j < n; ++j) {
    double d = diagonal[j];
    if (!(d > options.zero_diagonal_threshold * column_max[j])) {
      ++estimate.zero_diagonal_entries;
      d = column_max[j] > 0.0 ? column_max[j] : 1.0;
    }
    inverse_root[j] = 1.0 / std::sqrt(d);
  }
  const Vector<Scalar> scale = inverse_root.cast<Scalar>();
  const Matrix<Scalar> S = scale.asDiagonal() * A * scale.asDiagonal();

  if (n <= options.dense_limit) {
    using Dense = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
    // Divide-and-conquer SVD: for n in the hundreds to thousands it is several times faster
    // than one-sided Jacobi, and singular values are all that is needed.
    const Eigen::BDCSVD<Dense> svd(Dense(S), 0);
    if (svd.info() != Eigen::Success) throw condition_error("dense SVD did not converge", A);
    const Eigen::VectorXd& sigma = svd.singularValues();  // descending
    estimate.method = "dense_svd";
    estimate.sigma_max = sigma[0];
    estimate.sigma_min = sigma[n - 1];
    const double zero = options.zero_threshold * estimate.sigma_max;
    estimate.near_zero_singular_values = (sigma.array() <= zero).count();
    estimate.condition = estimate.near_zero_singular_values > 0
                             ? infinity
                             : estimate.sigma_max / estimate.sigma_min;
    return estimate;
  }

  estimate.method = "lu_1norm";
  estimate.norm_1 = 0.0;
  for (Index j = 0; j < S.outerSize(); ++j) {
    double column = 0.0;
    for (typename Matrix<Scalar>::InnerIterator it(S, j); it; ++it) column += std::abs(it.value());
    estimate.norm_1 = std::max(estimate.norm_1, column);
  }
  // With the solve's factor of A, S⁻¹ = D^1/2 A⁻¹ D^1/2 and S⁻ᴴ = D^1/2 A⁻ᴴ D^1/2 (D real), and
  // no LU of S; else one LU of S, whose transposed solves reuse the factors through UMFPACK_At
  // (one LU, not two): the estimator needs at most 5 of them, far cheaper than factoring Sᴴ.
  const bool reuse =
      factor_of_A != nullptr && factor_of_A->size() == n && factor_of_A->is_complex() == is_complex_scalar<Scalar>;
  detail::UmfpackFactor<Scalar> lu;
  if (!reuse) {
    lu.compute(S);
    if (lu.info() != Eigen::Success) {
      if (!lu.singular()) throw condition_error("LU of the scaled matrix: " + lu.failure_reason(), A);
      estimate.inverse_norm_1 = infinity;
      estimate.condition = infinity;
      return estimate;
    }
  }
  const Vector<Scalar> root = reuse ? Vector<Scalar>(inverse_root.cwiseInverse().cast<Scalar>()) : Vector<Scalar>();
  bool solves_ok = true;
  auto solve = [&](const Vector<Scalar>& v, Vector<Scalar>& w, bool adjoint) {
    if (reuse) {
      try {
        factor_of_A->solve(Vector<Scalar>(root.cwiseProduct(v)), w, adjoint);
        w = root.cwiseProduct(w);
      } catch (const SolverError&) {
        solves_ok = false;
        w.setZero(n);
      }
    } else if (adjoint) {
      solves_ok = lu.solve_adjoint(v, w) && solves_ok;
    } else {
      w = lu.solve(v);
      solves_ok = solves_ok && lu.info() == Eigen::Success;
    }
  };
  auto apply = [&](const Vector<Scalar>& v, Vector<Scalar>& w) { solve(v, w, false); };
  auto apply_adjoint = [&](const Vector<Scalar>& v, Vector<Scalar>& w) { solve(v, w, true); };
  estimate.inverse_norm_1 = one_norm_estimate<Scalar>(n, apply, apply_adjoint, estimate.lu_solves);
  if (!solves_ok)
    throw condition_error(reuse ? "UMFPACK solve with the solve's factor of A failed"
                                : "UMFPACK solve with the scaled matrix failed",
                          A);
  // Non-finite: the LU's tiny pivots overflowed the solves; S is singular to working precision.
  const double condition = estimate.norm_1 * estimate.inverse_norm_1;
  estimate.condition =
      std::isfinite(condition) && condition * options.zero_threshold < 1.0 ? condition : infinity;
  return estimate;
}

}  // namespace

ConditionEstimate estimate_condition(const SparseMatrix& A, MatrixClass cls,
                                     const ConditionOptions& options) {
  if (cls == MatrixClass::spd) return estimate_condition(A, options);
  return estimate_lu_class<double>(A, options);
}

ConditionEstimate estimate_condition(const SparseMatrix& A, MatrixClass cls, const ConditionOptions& options,
                                     const CholeskyFactor& factor_of_A) {
  if (cls == MatrixClass::spd) return estimate_condition(A, options, factor_of_A);
  return estimate_lu_class<double>(A, options);
}

ConditionEstimate estimate_condition(const ComplexSparseMatrix& A, MatrixClass,
                                     const ConditionOptions& options) {
  return estimate_lu_class<std::complex<double>>(A, options);
}

ConditionEstimate estimate_condition(const SparseMatrix& A, MatrixClass cls, const ConditionOptions& options,
                                     const CholeskyFactor& cholesky, const LuFactor& lu) {
  if (cls == MatrixClass::spd) return estimate_condition(A, options, cholesky);
  return estimate_lu_class<double>(A, options, &lu);
}

ConditionEstimate estimate_condition(const ComplexSparseMatrix& A, MatrixClass, const ConditionOptions& options,
                                     const LuFactor& lu) {
  return estimate_lu_class<std::complex<double>>(A, options, &lu);
}

}  // namespace pum
