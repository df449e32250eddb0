#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "solvers/linear_solver.hpp"
#include "solvers/test_matrices.hpp"

using namespace pum;
using namespace pum::test;

TEST_CASE("MatrixClass names", "[solvers]") {
  CHECK(to_string(MatrixClass::spd) == "spd");
  CHECK(to_string(MatrixClass::symmetric_indefinite) == "symmetric_indefinite");
  CHECK(to_string(MatrixClass::complex_symmetric) == "complex_symmetric");
  CHECK(to_string(MatrixClass::general) == "general");
}

TEST_CASE("Each matrix class gets its documented solver", "[solvers]") {
  SECTION("spd: CHOLMOD") {
    const SparseMatrix A = laplacian_2d(40);
    const Eigen::VectorXd b = A * manufactured(A.rows());
    Eigen::VectorXd x;
    const SolveReport report = solve_system(A, b, x, MatrixClass::spd);
    CHECK(report.solver == "cholmod");
    CHECK(report.relative_residual <= 1e-12);
    // The same SPD matrix declared general never reaches CHOLMOD.
    const SolveReport lu = solve_system(A, b, x, MatrixClass::general);
    CHECK(lu.solver == "umfpack");
    CHECK(lu.fallback_reason.empty());
    CHECK(lu.relative_residual <= 1e-12);
  }
  SECTION("symmetric_indefinite: UMFPACK on the 1D Helmholtz matrix, CHOLMOD not tried") {
    // k = 40.5: k² lies between the 12th and 13th Dirichlet eigenvalues (jπ)², so 12 negative
    // eigenvalues and no resonance.
    const Index n = 2000;
    const SparseMatrix A = helmholtz_1d(n, 40.5);
    const Eigen::VectorXd exact = manufactured(n);
    const Eigen::VectorXd b = A * exact;
    Eigen::VectorXd x;
    const SolveReport report = solve_system(A, b, x, MatrixClass::symmetric_indefinite);
    CHECK(report.solver == "umfpack");
    CHECK(report.symmetric);
    CHECK(report.fallback_reason.empty());
    CHECK(report.fallback_seconds == 0.0);
    CHECK(report.relative_residual <= 1e-12);
    CHECK((A * x - b).norm() <= 1e-12 * b.norm());
    CHECK(report.factor_nonzeros == 4 * n - 2);  // tridiagonal: no fill, as for the Laplacian
    CHECK(report.rcond > 0.0);
    // Declared spd instead, the automatic chain wastes a CHOLMOD attempt before the same LU.
    const SolveReport chain = solve_system(A, b, x, MatrixClass::spd);
    CHECK(chain.solver == "umfpack");
    CHECK(chain.fallback_reason.find("cholmod: not positive definite") != std::string::npos);
    // A saddle point (zero diagonal block) goes the same way.
    const SparseMatrix saddle = saddle_point_2d(20, 12);
    const Eigen::VectorXd bs = saddle * manufactured(saddle.rows());
    const SolveReport constrained = solve_system(saddle, bs, x, MatrixClass::symmetric_indefinite);
    CHECK(constrained.solver == "umfpack");
    CHECK(constrained.fallback_reason.empty());
    CHECK(constrained.relative_residual <= 1e-12);
  }
  SECTION("complex_symmetric: complex UMFPACK on Helmholtz with an impedance boundary") {
    const ComplexSparseMatrix A = helmholtz_2d_impedance(40, 12.0);
    const Eigen::VectorXcd exact = manufactured_complex(A.rows());
    const Eigen::VectorXcd b = A * exact;
    Eigen::VectorXcd x;
    const SolveReport report = solve_system(A, b, x, MatrixClass::complex_symmetric);
    CHECK(report.solver == "umfpack");
    CHECK_FALSE(report.symmetric);  // A = Aᵀ but not Aᴴ
    CHECK(report.fallback_reason.empty());
    CHECK(report.relative_residual <= 1e-12);
    CHECK((x - exact).norm() <= 1e-10 * exact.norm());
  }
  SECTION("general: UMFPACK on a non-symmetric convection-diffusion matrix") {
    const SparseMatrix A = laplacian_2d(50, false, 5.0);
    const Eigen::VectorXd exact = manufactured(A.rows());
    const Eigen::VectorXd b = A * exact;
    Eigen::VectorXd x;
    const SolveReport report = solve_system(A, b, x, MatrixClass::general);
    CHECK(report.solver == "umfpack");
    CHECK_FALSE(report.symmetric);
    CHECK(report.relative_residual <= 1e-12);
    CHECK((x - exact).norm() <= 1e-10 * exact.norm());
  }
  SECTION("an explicit SolverKind overrides the class") {
    const SparseMatrix A = helmholtz_1d(200, 20.5);
    const Eigen::VectorXd b = A * manufactured(200);
    Eigen::VectorXd x;
    const SolveReport qr = solve_system(A, b, x, MatrixClass::symmetric_indefinite,
                                        {.kind = SolverKind::spqr});
    CHECK(qr.solver == "spqr");
    CHECK(qr.rank == 200);
    CHECK(qr.relative_residual <= 1e-12);
    try {
      solve_system(A, b, x, MatrixClass::symmetric_indefinite, {.kind = SolverKind::cholmod});
      FAIL("no exception");
    } catch (const SolverError& e) {
      CHECK(e.solver == "cholmod");
      CHECK(e.reason.find("not positive definite") != std::string::npos);
    }
  }
}

TEST_CASE("Singular systems of the LU classes: SPQR if consistent, a SolverError with context if not",
          "[solvers]") {
  // Two disconnected pure-Neumann Laplacians declared general: nullity 2.
  const Index m = 10, block = m * m, n = 2 * block;
  Triplets t;
  laplacian_2d(m, true, 0.0, 0, &t);
  laplacian_2d(m, true, 0.0, block, &t);
  const SparseMatrix A = from_triplets(n, n, t);
  Eigen::VectorXd x;

  const Eigen::VectorXd consistent = A * manufactured(n);
  const SolveReport report = solve_system(A, consistent, x, MatrixClass::general);
  CHECK(report.solver == "spqr");
  CHECK(report.rank == n - 2);
  CHECK(report.minimum_norm);
  CHECK(report.relative_residual <= 1e-10);
  CHECK(report.fallback_reason.rfind("general system: umfpack: ", 0) == 0);

  const Eigen::VectorXd inconsistent = Eigen::VectorXd::Ones(n);  // Σ b ≠ 0 on each block
  try {
    solve_system(A, inconsistent, x, MatrixClass::symmetric_indefinite);
    FAIL("no exception");
  } catch (const SolverError& e) {
    INFO(e.what());
    CHECK(e.solver == "umfpack+spqr");
    CHECK(e.reason.rfind("symmetric_indefinite system: umfpack: ", 0) == 0);
    CHECK(e.reason.find("spqr: singular and inconsistent: rank " + std::to_string(n - 2)) !=
          std::string::npos);
    CHECK(e.unknowns == n);
    CHECK(e.nonzeros == A.nonZeros());
    CHECK(e.rank == n - 2);
    CHECK_FALSE(std::isnan(e.rcond));
    CHECK(e.rcond < 1e-14);
    CHECK(std::string(e.what()).find("rcond") != std::string::npos);
  }

  // Complex symmetric and singular: (1 + i)·(graph Laplacian), again inconsistent.
  const ComplexSparseMatrix C = A.cast<std::complex<double>>() * std::complex<double>(1.0, 1.0);
  Eigen::VectorXcd z;
  try {
    solve_system(C, inconsistent.cast<std::complex<double>>(), z, MatrixClass::complex_symmetric);
    FAIL("no exception");
  } catch (const SolverError& e) {
    INFO(e.what());
    CHECK(e.solver == "umfpack+spqr");
    CHECK(e.reason.rfind("complex_symmetric system: umfpack: ", 0) == 0);
    CHECK(e.unknowns == n);
    CHECK(e.nonzeros == C.nonZeros());
    CHECK_FALSE(std::isnan(e.rcond));
  }
  const SolveReport complex_report = solve_system(
      C, Eigen::VectorXcd(C * manufactured_complex(n)), z, MatrixClass::complex_symmetric);
  CHECK(complex_report.solver == "spqr");
  CHECK(complex_report.rank == n - 2);
  CHECK(complex_report.relative_residual <= 1e-10);
}

TEST_CASE("solve_system rejects NaN, bad sizes and non-square LU-class systems", "[solvers]") {
  SparseMatrix A = helmholtz_1d(20, 10.0);
  Eigen::VectorXd x;
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(20);
  A.coeffRef(5, 5) = std::numeric_limits<double>::quiet_NaN();
  try {
    solve_system(A, b, x, MatrixClass::symmetric_indefinite);
    FAIL("no exception");
  } catch (const SolverError& e) {
    CHECK(e.solver == "umfpack+spqr");
    CHECK(e.reason.find("(5, 5)") != std::string::npos);
  }
  CHECK_THROWS_AS(solve_system(helmholtz_1d(20, 10.0), Eigen::VectorXd::Ones(19), x,
                               MatrixClass::general),
                  InputError);
  const SparseMatrix tall = Eigen::MatrixXd::Identity(5, 3).sparseView();
  CHECK_THROWS_AS(solve_system(tall, Eigen::VectorXd::Ones(5), x, MatrixClass::general), InputError);
  // Explicit SPQR keeps its least-squares meaning for rectangular A.
  CHECK(solve_system(tall, Eigen::VectorXd::Ones(5), x, MatrixClass::general,
                     {.kind = SolverKind::spqr})
            .rank == 3);
}
