#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "solvers/linear_solver.hpp"
#include "solvers/test_matrices.hpp"

using namespace pum;
using namespace pum::test;

namespace {
double relative_error(const Eigen::VectorXd& x, const Eigen::VectorXd& reference) {
  return (x - reference).norm() / reference.norm();
}
}  // namespace

TEST_CASE("CHOLMOD solves the 2D Dirichlet Laplacian and fills the report", "[solvers]") {
  const Index m = 100;  // n = 10^4
  const SparseMatrix A = laplacian_2d(m);
  const Eigen::VectorXd exact = manufactured(A.rows());
  const Eigen::VectorXd b = A * exact;
  for (SolverKind kind : {SolverKind::automatic, SolverKind::cholmod}) {
    Eigen::VectorXd x;
    const SolveReport report = solve(A, b, x, {.kind = kind});
    CHECK(report.solver == "cholmod");
    CHECK(report.fallback_reason.empty());
    CHECK(report.symmetric);
    CHECK(relative_error(x, exact) <= 1e-10);
    CHECK(report.relative_residual <= 1e-13);
    CHECK(report.relative_residual == Approx((A * x - b).norm() / b.norm()).epsilon(1e-12));
    CHECK(report.unknowns == m * m);
    CHECK(report.matrix_nonzeros == A.nonZeros());
    CHECK(report.matrix_nonzeros == 5 * m * m - 4 * m);
    CHECK(report.factor_nonzeros >= report.matrix_nonzeros / 2);
    CHECK(report.fill_ratio == Approx(static_cast<double>(report.factor_nonzeros) / A.nonZeros()));
    CHECK(report.rank == -1);
    CHECK(report.rcond > 0.0);
    CHECK(report.rcond <= 1.0);
    CHECK(report.factor_seconds > 0.0);
    CHECK(report.solve_seconds > 0.0);
  }
}

TEST_CASE("Fill-in of a tridiagonal matrix is exact for all three factorisations", "[solvers]") {
  const Index n = 200;
  const SparseMatrix A = laplacian_1d(n);
  const Eigen::VectorXd b = A * manufactured(n);
  Eigen::VectorXd x;
  // A tridiagonal matrix factors without fill: L has the diagonal and one sub-diagonal.
  CHECK(solve(A, b, x, {.kind = SolverKind::cholmod}).factor_nonzeros == 2 * n - 1);
  // UMFPACK counts the unit diagonal of L too: nnz(L) + nnz(U) = (2n − 1) + (2n − 1).
  CHECK(solve(A, b, x, {.kind = SolverKind::umfpack}).factor_nonzeros == 4 * n - 2);
  const SolveReport qr = solve(A, b, x, {.kind = SolverKind::spqr});
  CHECK(qr.rank == n);
  CHECK(qr.factor_nonzeros >= 2 * n - 1);
  CHECK(qr.factor_nonzeros <= 3 * n - 3);  // R of a tridiagonal matrix has upper bandwidth 2
}

TEST_CASE("A non-symmetric convection-diffusion matrix goes to UMFPACK", "[solvers]") {
  const SparseMatrix A = laplacian_2d(60, false, 5.0);
  const Eigen::VectorXd exact = manufactured(A.rows());
  const Eigen::VectorXd b = A * exact;
  Eigen::VectorXd x;
  const SolveReport report = solve(A, b, x);
  CHECK(report.solver == "umfpack");
  CHECK_FALSE(report.symmetric);
  CHECK(report.fallback_reason.empty());  // not symmetric: CHOLMOD is not even tried
  CHECK(relative_error(x, exact) <= 1e-10);
  CHECK(report.relative_residual <= 1e-13);
  CHECK(report.factor_nonzeros >= A.nonZeros());
  CHECK(report.rcond > 0.0);
  CHECK_THROWS_AS(solve(A, b, x, {.kind = SolverKind::cholmod}), SolverError);
}

TEST_CASE("A symmetric saddle-point matrix falls back from CHOLMOD to UMFPACK", "[solvers]") {
  // [K Bᵀ; B 0]: K the Dirichlet Laplacian, B = 12 rows of Lagrange-like averaging constraints.
  const SparseMatrix A = saddle_point_2d(20, 12);
  const Eigen::VectorXd exact = manufactured(A.rows());
  const Eigen::VectorXd b = A * exact;
  Eigen::VectorXd x;
  const SolveReport report = solve(A, b, x);
  CHECK(report.symmetric);
  CHECK(report.solver == "umfpack");
  CHECK(report.fallback_reason.find("cholmod: not positive definite") != std::string::npos);
  CHECK(relative_error(x, exact) <= 1e-10);
  CHECK_THROWS_AS(solve(A, b, x, {.kind = SolverKind::cholmod}), SolverError);
}

TEST_CASE("A rank-deficient consistent system goes to SPQR with the exact rank", "[solvers]") {
  // Three disconnected pure-Neumann Laplacians: nullity 3 (a constant on each block).
  const Index m = 12, block = m * m, blocks = 3, n = blocks * block;
  Triplets t;
  for (Index k = 0; k < blocks; ++k) laplacian_2d(m, true, 0.0, k * block, &t);
  const SparseMatrix A = from_triplets(n, n, t);
  const Eigen::VectorXd b = A * manufactured(n);  // consistent
  Eigen::VectorXd x;
  const SolveReport report = solve(A, b, x);
  CHECK(report.solver == "spqr");
  CHECK(report.rank == n - blocks);
  CHECK_FALSE(report.fallback_reason.empty());
  CHECK(report.relative_residual <= 1e-10);
  CHECK(report.minimum_norm);
  CHECK(report.factor_nonzeros > 0);
  // Minimum norm: orthogonal to each block's constant null vector; equal to the pseudo-inverse.
  for (Index k = 0; k < blocks; ++k) CHECK(std::abs(x.segment(k * block, block).sum()) <= 1e-10 * x.norm());
  const Eigen::VectorXd pinv = Eigen::MatrixXd(A).completeOrthogonalDecomposition().solve(b);
  CHECK(relative_error(x, pinv) <= 1e-10);
  // The explicit UMFPACK request reports the singularity instead of returning garbage.
  CHECK_THROWS_AS(solve(A, b, x, {.kind = SolverKind::umfpack}), SolverError);
}

TEST_CASE("SPQR on a non-symmetric rank-deficient and a rectangular system", "[solvers]") {
  // Columns 0 and 1 equal, column 3 = column 2 + column 4: rank n − 2.
  const Index n = 40;
  Eigen::MatrixXd dense = Eigen::MatrixXd(laplacian_2d(7, false, 2.0)).topLeftCorner(n, n);
  dense.col(1) = dense.col(0);
  dense.col(3) = dense.col(2) + dense.col(4);
  const SparseMatrix A = dense.sparseView();
  const Eigen::VectorXd b = A * manufactured(n);
  Eigen::VectorXd x;
  const SolveReport report = solve(A, b, x, {.kind = SolverKind::spqr});
  CHECK(report.rank == n - 2);
  CHECK(report.relative_residual <= 1e-12);
  CHECK(relative_error(x, dense.completeOrthogonalDecomposition().solve(b)) <= 1e-10);

  // Overdetermined least squares: x minimises ‖Ax − b‖ (normal equations hold).
  const SparseMatrix tall = Eigen::MatrixXd(laplacian_2d(6)).leftCols(20).sparseView();
  const Eigen::VectorXd rhs = manufactured(tall.rows());
  const SolveReport ls = solve(tall, rhs, x);
  CHECK(ls.solver == "spqr");
  CHECK(ls.rank == 20);
  CHECK((Eigen::MatrixXd(tall).transpose() * (tall * x - rhs)).norm() <= 1e-12 * rhs.norm());
}

TEST_CASE("Complex Helmholtz matrix with a Robin term is solved by UMFPACK", "[solvers]") {
  // K − k²M + i k R: complex symmetric, not Hermitian, indefinite real part.
  const Index m = 50, n = m * m;
  const double h = 1.0 / (m + 1), wave = 12.0;
  const SparseMatrix K = laplacian_2d(m);
  ComplexSparseMatrix A = K.cast<std::complex<double>>();
  for (Index j = 0; j < m; ++j)
    for (Index i = 0; i < m; ++i) {
      const Index k = i + m * j;
      std::complex<double> shift(-wave * wave * h * h, 0.0);
      const bool boundary = i == 0 || j == 0 || i == m - 1 || j == m - 1;
      if (boundary) shift += std::complex<double>(0.0, wave * h);
      A.coeffRef(k, k) += shift;
    }
  Eigen::VectorXcd exact(n);
  for (Index k = 0; k < n; ++k) exact[k] = std::polar(1.0 + 0.01 * static_cast<double>(k % 13), 0.1 * static_cast<double>(k));
  const Eigen::VectorXcd b = A * exact;
  Eigen::VectorXcd x;
  const SolveReport report = solve(A, b, x);
  CHECK(report.solver == "umfpack");
  CHECK_FALSE(report.symmetric);  // complex symmetric is not Hermitian
  CHECK(report.relative_residual <= 1e-10);
  CHECK((x - exact).norm() / exact.norm() <= 1e-10);
  CHECK(report.factor_nonzeros > A.nonZeros());

  // Hermitian positive definite: K + iS, S real antisymmetric with ‖S‖ ≤ 0.006 < λ_min(K) -> CHOLMOD.
  ComplexSparseMatrix H = K.cast<std::complex<double>>();
  for (Index k = 0; k + 1 < n; ++k) {
    H.coeffRef(k, k + 1) += std::complex<double>(0.0, 0.003);
    H.coeffRef(k + 1, k) -= std::complex<double>(0.0, 0.003);
  }
  const Eigen::VectorXcd bh = H * exact;
  const SolveReport hermitian = solve(H, bh, x);
  CHECK(hermitian.solver == "cholmod");
  CHECK((x - exact).norm() / exact.norm() <= 1e-10);
  // Complex SPQR on the same matrix.
  const SolveReport qr = solve(H, bh, x, {.kind = SolverKind::spqr});
  CHECK(qr.rank == n);
  CHECK((x - exact).norm() / exact.norm() <= 1e-10);
}

TEST_CASE("NaN or Inf input and bad sizes are reported, never solved", "[solvers]") {
  SparseMatrix A = laplacian_1d(10);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(10), x;
  for (SolverKind kind : {SolverKind::automatic, SolverKind::cholmod, SolverKind::umfpack, SolverKind::spqr}) {
    SparseMatrix bad = A;
    bad.coeffRef(3, 4) = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(solve(bad, b, x, {.kind = kind}), SolverError);
    Eigen::VectorXd bad_b = b;
    bad_b[7] = std::numeric_limits<double>::infinity();
    CHECK_THROWS_AS(solve(A, bad_b, x, {.kind = kind}), SolverError);
  }
  try {
    SparseMatrix bad = A;
    bad.coeffRef(2, 2) = std::numeric_limits<double>::quiet_NaN();
    solve(bad, b, x);
    FAIL("no exception");
  } catch (const SolverError& e) {
    CHECK(e.unknowns == 10);
    CHECK(e.nonzeros == A.nonZeros());
    CHECK(e.reason.find("(2, 2)") != std::string::npos);
  }
  CHECK_THROWS_AS(solve(A, Eigen::VectorXd::Ones(9), x), InputError);
  const SparseMatrix tall = Eigen::MatrixXd::Identity(5, 3).sparseView();
  CHECK_THROWS_AS(solve(tall, Eigen::VectorXd::Ones(5), x, {.kind = SolverKind::umfpack}), InputError);
}

TEST_CASE("An explicit CHOLMOD request on an indefinite matrix names the failure", "[solvers]") {
  SparseMatrix A = laplacian_1d(30);
  A.coeffRef(10, 10) = -4.0;
  const Eigen::VectorXd b = A * manufactured(30);
  Eigen::VectorXd x;
  try {
    solve(A, b, x, {.kind = SolverKind::cholmod});
    FAIL("no exception");
  } catch (const SolverError& e) {
    CHECK(e.solver == "cholmod");
    CHECK(e.reason.find("not positive definite") != std::string::npos);
    CHECK(e.unknowns == 30);
  }
  const SolveReport report = solve(A, b, x);
  CHECK(report.solver == "umfpack");
  CHECK(relative_error(x, manufactured(30)) <= 1e-12);
}
