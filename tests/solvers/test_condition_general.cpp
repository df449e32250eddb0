#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include <Eigen/Dense>

#include "solvers/condition_estimate.hpp"
#include "solvers/test_matrices.hpp"

using namespace pum;
using namespace pum::test;

namespace {

using Complex = std::complex<double>;

// Dense D^-1/2 A D^-1/2 by the documented rule (ConditionOptions::zero_diagonal_threshold):
// d_j = |a_jj|, or max_i |a_ij| where the diagonal counts as zero.
template <class Scalar>
Eigen::Matrix<Scalar, -1, -1> jacobi_scaled(const Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int>& A) {
  Eigen::Matrix<Scalar, -1, -1> S(A);
  const Eigen::Index n = S.rows();
  Eigen::VectorXd d(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double column_max = S.col(j).cwiseAbs().maxCoeff();
    d[j] = std::abs(S(j, j)) > 1e-12 * column_max ? std::abs(S(j, j)) : column_max;
  }
  const Eigen::VectorXd r = d.cwiseSqrt().cwiseInverse();
  return r.asDiagonal() * S * r.asDiagonal();
}

template <class Dense>
double one_norm(const Dense& M) {
  return M.cwiseAbs().colwise().sum().maxCoeff();
}

template <class Scalar>
double exact_kappa_1(const Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int>& A) {
  const auto S = jacobi_scaled(A);
  return one_norm(S) * one_norm(S.partialPivLu().inverse());
}

// A block-diagonal matrix of 2 × 2 blocks phase·[1 a; a 1] scaled to T A T, T = diag(10^(i%5 − 2)):
// each block is normal with singular values |1 ± a|, and the Jacobi scaling undoes T and the
// phase exactly, so κ₂(S) = max|1 ± a| / min|1 ± a|.
template <class Scalar>
Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int> blocks(const std::vector<Scalar>& a, Scalar phase) {
  const Index n = 2 * static_cast<Index>(a.size());
  Eigen::Matrix<Scalar, -1, -1> M = Eigen::Matrix<Scalar, -1, -1>::Zero(n, n);
  for (Index k = 0; k < static_cast<Index>(a.size()); ++k) {
    M(2 * k, 2 * k) = M(2 * k + 1, 2 * k + 1) = phase;
    M(2 * k, 2 * k + 1) = M(2 * k + 1, 2 * k) = phase * a[k];
  }
  Eigen::VectorXd t(n);
  for (Index i = 0; i < n; ++i) t[i] = std::pow(10.0, static_cast<double>(i % 5) - 2.0);
  const Eigen::Matrix<Scalar, -1, -1> scaled = t.asDiagonal() * M * t.asDiagonal();
  return scaled.sparseView();
}

}  // namespace

TEST_CASE("Dense SVD condition of matrices with known singular values", "[solvers]") {
  SECTION("diagonal: the scaling leaves signs (phases), κ₂ = 1") {
    const Index n = 40;
    Eigen::VectorXd real(n);
    Eigen::VectorXcd complex(n);
    for (Index i = 0; i < n; ++i) {
      real[i] = (i % 2 == 0 ? 1.0 : -1.0) * std::pow(10.0, static_cast<double>(i % 9) - 4.0);
      complex[i] = std::polar(std::abs(real[i]), 0.7 * static_cast<double>(i));
    }
    const SparseMatrix D = Eigen::MatrixXd(real.asDiagonal()).sparseView();
    const ComplexSparseMatrix Dc = Eigen::MatrixXcd(complex.asDiagonal()).sparseView();
    const ConditionEstimate e = estimate_condition(D, MatrixClass::general);
    const ConditionEstimate c = estimate_condition(Dc, MatrixClass::complex_symmetric);
    for (const ConditionEstimate& x : {e, c}) {
      CHECK(x.method == "dense_svd");
      CHECK(std::abs(x.condition - 1.0) <= 1e-10);
      CHECK(std::abs(x.sigma_max - 1.0) <= 1e-10);
      CHECK(x.near_zero_singular_values == 0);
      CHECK(x.zero_diagonal_entries == 0);
    }
  }
  SECTION("2 × 2 blocks with singular values |1 ± a|, badly scaled") {
    // |1 ± a| for a = 3, 0.5, −2, 0.25: {4, 2}, {1.5, 0.5}, {1, 3}, {1.25, 0.75} -> κ₂ = 8.
    const SparseMatrix A = blocks<double>({3.0, 0.5, -2.0, 0.25}, 1.0);
    const ConditionEstimate e = estimate_condition(A, MatrixClass::symmetric_indefinite);
    CHECK(std::abs(e.condition - 8.0) <= 1e-10 * 8.0);
    CHECK(std::abs(e.sigma_max - 4.0) <= 1e-10 * 4.0);
    CHECK(std::abs(e.sigma_min - 0.5) <= 1e-10 * 0.5);
    // a = 0.5 + 0.5i: √2.5, √0.5; a = 2i: √5, √5; a = −3: 2, 4 -> κ₂ = 4/√0.5 = 4√2.
    const ComplexSparseMatrix C =
        blocks<Complex>({Complex(0.5, 0.5), Complex(0.0, 2.0), Complex(-3.0, 0.0)}, std::polar(1.0, 0.3));
    const ConditionEstimate c = estimate_condition(C, MatrixClass::complex_symmetric);
    CHECK(std::abs(c.condition - 4.0 * std::sqrt(2.0)) <= 1e-10 * 4.0 * std::sqrt(2.0));
    CHECK(std::abs(c.sigma_min - std::sqrt(0.5)) <= 1e-10);
  }
  SECTION("1D Helmholtz: κ₂ from the closed-form eigenvalues") {
    // S = A / |2 − s|, s = k²h², eigenvalues (4 sin²(jπh/2) − s)/(2 − s); S symmetric, σ = |λ|.
    const Index n = 300;
    const double wave = 20.5, h = 1.0 / static_cast<double>(n + 1), s = wave * wave * h * h;
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (Index j = 1; j <= n; ++j) {
      const double sine = std::sin(M_PI * static_cast<double>(j) * h / 2.0);
      const double mu = std::abs(4.0 * sine * sine - s) / (2.0 - s);
      lo = std::min(lo, mu);
      hi = std::max(hi, mu);
    }
    const ConditionEstimate e = estimate_condition(helmholtz_1d(n, wave), MatrixClass::symmetric_indefinite);
    CHECK(e.method == "dense_svd");
    CHECK(std::abs(e.sigma_max - hi) <= 1e-10 * hi);
    CHECK(std::abs(e.sigma_min - lo) <= 1e-10 * lo);
    CHECK(std::abs(e.condition - hi / lo) <= 1e-10 * hi / lo);
    CHECK(std::isnan(e.lambda_min));  // eigenvalue fields belong to the SPD estimate
  }
  SECTION("SPD matrix: the SVD agrees with the eigenvalue estimate; spd dispatches to it") {
    const SparseMatrix K = laplacian_1d(300);
    const ConditionEstimate spd = estimate_condition(K, MatrixClass::spd);
    const ConditionEstimate svd = estimate_condition(K, MatrixClass::general);
    CHECK(spd.method == "dense");
    CHECK(svd.method == "dense_svd");
    CHECK(std::abs(svd.condition - spd.condition) <= 1e-10 * spd.condition);
    ConditionOptions lanczos;
    lanczos.dense_limit = 0;
    CHECK(estimate_condition(K, MatrixClass::spd, lanczos).method == "lanczos");
    // A complex Hermitian positive definite matrix declared spd takes the SVD path.
    const ConditionEstimate hermitian =
        estimate_condition(ComplexSparseMatrix(K.cast<Complex>()), MatrixClass::spd);
    CHECK(hermitian.method == "dense_svd");
    CHECK(std::abs(hermitian.condition - spd.condition) <= 1e-10 * spd.condition);
  }
}

TEST_CASE("LU 1-norm estimate lies within [κ₁/10, κ₁] of the exact κ₁", "[solvers]") {
  ConditionOptions lu;
  lu.dense_limit = 0;  // force the LU path on matrices small enough for a dense inverse
  auto check = [&](const auto& A, MatrixClass cls, Index zero_diagonal) {
    const double exact = exact_kappa_1(A);
    const ConditionEstimate e = estimate_condition(A, cls, lu);
    INFO(to_string(cls) << ", n = " << A.rows() << ": estimate " << e.condition << ", exact " << exact);
    CHECK(e.method == "lu_1norm");
    CHECK(e.condition >= exact / 10.0);
    CHECK(e.condition <= exact * (1.0 + 1e-10));  // a lower bound up to round-off
    CHECK(std::abs(e.norm_1 - one_norm(jacobi_scaled(A))) <= 1e-12 * e.norm_1);
    CHECK(e.lu_solves >= 3);
    CHECK(e.lu_solves <= 11);
    CHECK(e.zero_diagonal_entries == zero_diagonal);
    CHECK(std::isnan(e.sigma_min));
  };
  check(helmholtz_1d(300, 20.5), MatrixClass::symmetric_indefinite, 0);
  check(saddle_point_2d(16, 12), MatrixClass::symmetric_indefinite, 12);
  check(laplacian_2d(17, false, 5.0), MatrixClass::general, 0);
  check(helmholtz_2d_impedance(17, 12.0), MatrixClass::complex_symmetric, 0);
  // Complex and non-symmetric: convection plus an absorbing (imaginary) diagonal.
  ComplexSparseMatrix C = laplacian_2d(16, false, 3.0).cast<Complex>();
  for (Index i = 0; i < C.rows(); ++i) C.coeffRef(i, i) += Complex(-3.5, 0.3 * static_cast<double>(i % 3));
  check(C, MatrixClass::general, 0);
}

TEST_CASE("Singular matrices of the LU classes give κ = +inf, never NaN", "[solvers]") {
  // Two disconnected Neumann Laplacians (nullity 2), real and times (1 + i).
  Triplets t;
  laplacian_2d(8, true, 0.0, 0, &t);
  laplacian_2d(8, true, 0.0, 64, &t);
  const SparseMatrix N = from_triplets(128, 128, t);
  const ComplexSparseMatrix Nc = N.cast<Complex>() * Complex(1.0, 1.0);
  // A diagonal with a zero: an empty column (UMFPACK's zero pivot), scaled by d = 1.
  const SparseMatrix Z = Eigen::MatrixXd(Eigen::Vector4d(1.0, -2.0, 0.0, 3.0).asDiagonal()).sparseView();
  // Non-symmetric with two equal rows.
  Eigen::MatrixXd dense = Eigen::MatrixXd(laplacian_2d(6, false, 2.0));
  dense.row(7) = dense.row(3);
  const SparseMatrix R = dense.sparseView();
  for (Index limit : {Index(2000), Index(0)}) {
    ConditionOptions options;
    options.dense_limit = limit;
    const ConditionEstimate estimates[] = {
        estimate_condition(N, MatrixClass::symmetric_indefinite, options),
        estimate_condition(Nc, MatrixClass::complex_symmetric, options),
        estimate_condition(Z, MatrixClass::general, options),
        estimate_condition(R, MatrixClass::general, options)};
    for (const ConditionEstimate& e : estimates) {
      INFO("dense_limit " << limit << ", method " << e.method << ", κ " << e.condition);
      CHECK(e.method == (limit > 0 ? "dense_svd" : "lu_1norm"));
      CHECK(std::isinf(e.condition));
      CHECK(e.condition > 0.0);
    }
    if (limit > 0) {
      CHECK(estimates[0].near_zero_singular_values == 2);
      CHECK(estimates[1].near_zero_singular_values == 2);
      CHECK(estimates[2].near_zero_singular_values == 1);
      CHECK(estimates[2].zero_diagonal_entries == 1);
    } else {
      CHECK(std::isinf(estimates[2].inverse_norm_1));  // zero pivot: no estimator run
    }
  }
}

TEST_CASE("The general condition estimate rejects NaN, empty and non-square input", "[solvers]") {
  SparseMatrix A = helmholtz_1d(20, 10.0);
  A.coeffRef(3, 3) = std::nan("");
  try {
    estimate_condition(A, MatrixClass::symmetric_indefinite);
    FAIL("no exception");
  } catch (const SolverError& e) {
    CHECK(e.solver == "condition_estimate");
    CHECK(e.reason.find("(3, 3)") != std::string::npos);
    CHECK(e.unknowns == 20);
  }
  CHECK_THROWS_AS(estimate_condition(SparseMatrix(0, 0), MatrixClass::general), SolverError);
  CHECK_THROWS_AS(estimate_condition(SparseMatrix(3, 4), MatrixClass::general), InputError);
  CHECK_THROWS_AS(estimate_condition(ComplexSparseMatrix(3, 4), MatrixClass::complex_symmetric), InputError);
}
