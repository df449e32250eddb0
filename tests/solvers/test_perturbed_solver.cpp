#include <catch2/catch.hpp>
#include <cmath>

#include "solvers/perturbed_solver.hpp"
#include "solvers/test_matrices.hpp"

using namespace pum;
using namespace pum::test;

TEST_CASE("Babuška perturbation + refinement solves a pure Neumann Laplacian", "[solvers]") {
  const Index m = 40, n = m * m;
  const SparseMatrix K = laplacian_2d(m, true);  // null space: constants
  Eigen::VectorXd b = manufactured(n);
  b.array() -= b.mean();  // compatible right-hand side: Σ b = 0
  Eigen::VectorXd x;
  const PerturbedSolveReport report = solve_perturbed(K, b, x);
  CHECK(report.solve.relative_residual <= 1e-10);
  CHECK((b - K * x).norm() <= 1e-10 * b.norm());
  CHECK(report.iterations >= 1);
  CHECK(report.iterations <= 5);  // contraction ε/(λ_1 + ε) ≈ 1e-10/1e-3 per step
  CHECK(report.energy_ratio <= 1e-20);
  CHECK(report.solve.solver == "cholmod");
  CHECK(report.solve.factor_nonzeros >= K.nonZeros() / 2);
  // Up to its constant (null-space) part, x is the minimum-norm solution from SPQR; the constant
  // part itself is round-off amplified by κ(K_ε) ~ 1/ε and is invisible to K.
  Eigen::VectorXd minimum_norm;
  REQUIRE(solve(K, b, minimum_norm, {.kind = SolverKind::spqr}).rank == n - 1);
  const Eigen::VectorXd projected = x.array() - x.mean();
  CHECK((projected - minimum_norm).norm() <= 1e-8 * minimum_norm.norm());

  // A larger ε contracts more slowly (ε/(λ_1 + ε) per step): more iterations, same answer.
  PerturbedSolveOptions coarse;
  coarse.epsilon = 1e-4;
  Eigen::VectorXd x_coarse;
  const PerturbedSolveReport slow = solve_perturbed(K, b, x_coarse, coarse);
  CHECK(slow.iterations > report.iterations);
  CHECK(((x_coarse.array() - x_coarse.mean()).matrix() - minimum_norm).norm() <= 1e-8 * minimum_norm.norm());

  PerturbedSolveOptions capped = coarse;
  capped.max_iterations = 1;
  CHECK_THROWS_AS(solve_perturbed(K, b, x_coarse, capped), SolverError);
}

TEST_CASE("Babuška refinement reports an inconsistent right-hand side and indefinite K", "[solvers]") {
  const SparseMatrix K = laplacian_2d(10, true);
  Eigen::VectorXd x;
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(K.rows());  // Σ b ≠ 0: not in range(K)
  CHECK_THROWS_AS(solve_perturbed(K, b, x), SolverError);
  SparseMatrix indefinite = laplacian_1d(10);
  indefinite.coeffRef(2, 3) = indefinite.coeffRef(3, 2) = -5.0;
  CHECK_THROWS_AS(solve_perturbed(indefinite, Eigen::VectorXd::Ones(10), x), SolverError);
  const PerturbedSolveReport zero = solve_perturbed(K, Eigen::VectorXd::Zero(K.rows()), x);
  CHECK(zero.iterations == 0);
  CHECK(x.norm() == 0.0);
}
