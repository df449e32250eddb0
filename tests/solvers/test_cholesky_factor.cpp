#include <catch2/catch.hpp>
#include <cmath>

#include "solvers/cholesky_factor.hpp"
#include "solvers/test_matrices.hpp"

using namespace pum;
using namespace pum::test;

namespace {
// T K T with T = diag(10^((i mod 5)/2 − 1)): D = diag(T K T) spans four decades, so the reused
// path's D^1/2 K⁻¹ D^1/2 differs from K⁻¹; the scaled matrix S is that of K. (Wider spans make
// CHOLMOD's pivot rcond of the 1D Laplacian at n = 3000 fall below singular_rcond.)
SparseMatrix badly_scaled(const SparseMatrix& K) {
  Eigen::VectorXd t(K.rows());
  for (Index i = 0; i < t.size(); ++i) t[i] = std::pow(10.0, 0.5 * static_cast<double>(i % 5) - 1.0);
  return SparseMatrix(t.asDiagonal() * K * t.asDiagonal());
}
}  // namespace

TEST_CASE("A CHOLMOD solve keeps its factor; UMFPACK solves without a CHOLMOD factor leave it empty", "[solvers]") {
  const SparseMatrix K = badly_scaled(laplacian_2d(20));
  const Eigen::VectorXd b = manufactured(K.rows());
  Eigen::VectorXd x, y;
  CholeskyFactor factor;
  const SolveReport report = solve_system(K, b, x, MatrixClass::spd, {}, factor);
  CHECK(report.solver == "cholmod");
  REQUIRE_FALSE(factor.empty());
  CHECK(factor.size() == K.rows());
  factor.solve(b, y);
  CHECK((y - x).norm() <= 1e-12 * x.norm());  // the same factor, the same solve
  // SolverKind::cholmod (the pipeline's enriched SPD path) keeps it too.
  CholeskyFactor explicit_kind;
  CHECK(solve(K, b, x, {.kind = SolverKind::cholmod}, explicit_kind).solver == "cholmod");
  CHECK(explicit_kind.size() == K.rows());

  // Symmetric indefinite: UMFPACK, no Cholesky factor (an old one is dropped).
  const SparseMatrix H = helmholtz_1d(200, 20.0);
  const Eigen::VectorXd c = manufactured(H.rows());
  CHECK(solve_system(H, c, x, MatrixClass::symmetric_indefinite, {}, factor).solver == "umfpack");
  CHECK(factor.empty());
  CHECK(factor.size() == 0);
  CHECK_THROWS_AS(factor.solve(c, y), SolverError);
  // The spd chain falling back from CHOLMOD to UMFPACK keeps nothing either.
  CHECK(solve(H, c, x, {}, factor).solver == "umfpack");
  CHECK(factor.empty());
}

TEST_CASE("Condition with the solver's factor of K: closed form, dense and fresh-factor κ", "[solvers]") {
  // 1D Laplacian: κ(S) = λ_n/λ_1 with λ_k = 2 sin²(kπ/(2(n+1))), whatever the scaling T.
  {
    const Index n = 3000;
    const SparseMatrix K = badly_scaled(laplacian_1d(n));
    CholeskyFactor factor;
    Eigen::VectorXd x;
    solve(K, manufactured(n), x, {}, factor);
    REQUIRE(factor.size() == n);
    auto lambda = [n](Index k) {
      const double s = std::sin(M_PI * static_cast<double>(k) / (2.0 * static_cast<double>(n + 1)));
      return 2.0 * s * s;
    };
    const ConditionEstimate reused = estimate_condition(K, {.dense_limit = 0}, factor);
    const ConditionEstimate fresh = estimate_condition(K, {.dense_limit = 0});
    CHECK(reused.method == "lanczos");
    const double exact = lambda(n) / lambda(1);
    CHECK(std::abs(reused.lambda_min - lambda(1)) <= 1e-6 * lambda(1));
    CHECK(std::abs(reused.condition - exact) <= 1e-6 * exact);
    CHECK(std::abs(reused.condition - fresh.condition) <= 1e-6 * fresh.condition);
    CHECK(std::abs(reused.lambda_min - fresh.lambda_min) <= 1e-6 * fresh.lambda_min);
    CHECK(reused.lambda_max == fresh.lambda_max);  // λ_max does not use the factor
  }
  // 2D Laplacian with a variable coefficient-like scaling, n = 900: the dense eigenvalues of S.
  {
    const SparseMatrix K = badly_scaled(laplacian_2d(30));
    CholeskyFactor factor;
    Eigen::VectorXd x;
    solve_system(K, manufactured(K.rows()), x, MatrixClass::spd, {}, factor);
    REQUIRE(factor.size() == K.rows());
    const ConditionEstimate dense = estimate_condition(K, {.dense_limit = 5000});
    const ConditionEstimate reused = estimate_condition(K, MatrixClass::spd, {.dense_limit = 0}, factor);
    const ConditionEstimate fresh = estimate_condition(K, MatrixClass::spd, {.dense_limit = 0});
    CHECK(dense.method == "dense");
    CHECK(reused.method == "lanczos");
    CHECK(std::abs(reused.condition - dense.condition) <= 1e-6 * dense.condition);
    CHECK(std::abs(reused.condition - fresh.condition) <= 1e-6 * fresh.condition);
    // The dense path ignores the factor.
    CHECK(estimate_condition(K, {.dense_limit = 5000}, factor).condition == dense.condition);
  }
  // A factor of another order is not used: the fresh path's numbers exactly.
  {
    const SparseMatrix K = laplacian_1d(400);
    CholeskyFactor other;
    Eigen::VectorXd x;
    solve(laplacian_1d(50), manufactured(50), x, {}, other);
    const ConditionEstimate with_other = estimate_condition(K, {.dense_limit = 0}, other);
    CHECK(with_other.condition == estimate_condition(K, {.dense_limit = 0}).condition);
  }
}

TEST_CASE("A CHOLMOD factor rejected as numerically singular is kept for the condition estimate", "[solvers]") {
  // singular_rcond raised above the pivot rcond of a regular K: CHOLMOD's attempt is rejected
  // as numerically singular and SPQR solves (the automatic chain skips LU then); an explicit
  // CHOLMOD request throws. Either way the completed factor of K stays, and κ with it is the
  // fresh-factor and the dense κ.
  const SparseMatrix K = badly_scaled(laplacian_2d(30));
  const Eigen::VectorXd b = manufactured(K.rows());
  Eigen::VectorXd x;
  const SolverOptions strict{.singular_rcond = 0.5};
  CholeskyFactor factor;
  const SolveReport report = solve_system(K, b, x, MatrixClass::spd, strict, factor);
  CHECK(report.solver == "spqr");
  CHECK(report.fallback_reason.find("numerically singular") != std::string::npos);
  REQUIRE(factor.size() == K.rows());
  Eigen::VectorXd y;
  factor.solve(b, y);
  CHECK((K * y - b).norm() <= 1e-10 * b.norm());  // it is K's factor
  const ConditionEstimate dense = estimate_condition(K, {.dense_limit = 5000});
  const ConditionEstimate reused = estimate_condition(K, {.dense_limit = 0}, factor);
  const ConditionEstimate fresh = estimate_condition(K, {.dense_limit = 0});
  CHECK(std::abs(reused.condition - fresh.condition) <= 1e-6 * fresh.condition);
  CHECK(std::abs(reused.condition - dense.condition) <= 1e-6 * dense.condition);

  CholeskyFactor explicit_kind;
  SolverOptions cholmod_only = strict;
  cholmod_only.kind = SolverKind::cholmod;
  CHECK_THROWS_AS(solve(K, b, x, cholmod_only, explicit_kind), SolverError);
  CHECK(explicit_kind.size() == K.rows());
  // Not positive definite: CHOLMOD stops part-way and nothing is kept.
  CHECK_THROWS_AS(solve(helmholtz_1d(200, 20.0), manufactured(200), x, {.kind = SolverKind::cholmod}, explicit_kind),
                  SolverError);
  CHECK(explicit_kind.empty());
}
