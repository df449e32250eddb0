#include <catch2/catch.hpp>
#include <cmath>

#include "solvers/cholesky_factor.hpp"
#include "solvers/test_matrices.hpp"

using namespace pum;
using namespace pum::test;

namespace {
// T K T with T = diag(10^((i mod 5)/2 − 1)): D = diag(T K T) spans four decades, so the reused
// path's D^1/2 K⁻¹ D^1/2 differs from K⁻¹; the scaled matrix S is that of K.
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

TEST_CASE("CHOLMOD's relative pivots L_jj² / A_pp: the residuals of the scaled matrix, its rcond", "[solvers]") {
  // Two unit functions at angle arccos ρ, scaled by a and b: whichever CHOLMOD eliminates second
  // keeps 1 − ρ² of its diagonal, whatever a and b. CHOLMOD's own (min L_jj / max L_jj)² would
  // be (b/a)²·(1 − ρ²) = 7.5e-19 here, below singular_rcond: the regular matrix was rejected.
  const double a = 1.0, b = 1e-9, rho = 0.5;
  const SparseMatrix pair = from_triplets(2, 2, {{0, 0, a * a}, {0, 1, rho * a * b}, {1, 0, rho * a * b}, {1, 1, b * b}});
  const Eigen::VectorXd exact = Eigen::Vector2d(1.0, -2.0);
  const Eigen::VectorXd rhs = pair * exact;
  Eigen::VectorXd x;
  CholeskyFactor factor;
  const SolveReport report = solve(pair, rhs, x, {.kind = SolverKind::cholmod}, factor);
  CHECK(report.rcond == Approx(1.0 - rho * rho).epsilon(1e-12));
  // Accurate in the scaled unknowns D^1/2 x (van der Sluis); x₂ itself only to ~ε·a/b.
  const Eigen::Vector2d root(a, b);
  CHECK((root.cwiseProduct(x - exact)).norm() <= 1e-12 * root.cwiseProduct(exact).norm());
  const auto [pivot, column] = factor.smallest_relative_pivot(pair);
  CHECK(pivot == Approx(1.0 - rho * rho).epsilon(1e-12));
  CHECK((column == 0 || column == 1));
  CHECK(std::isnan(factor.smallest_relative_pivot(laplacian_1d(3)).first));  // another order

  // Nearly parallel (ρ = 1 − δ): 1 − ρ² = 2δ − δ², the squared residual in A's inner product.
  const double delta = 1e-7, near = 1.0 - delta;
  const SparseMatrix close = from_triplets(2, 2, {{0, 0, 4.0}, {0, 1, 2.0 * near * 3.0}, {1, 0, 2.0 * near * 3.0}, {1, 1, 9.0}});
  CholeskyFactor close_factor;
  solve(close, Eigen::Vector2d(1.0, 1.0), x, {.kind = SolverKind::cholmod}, close_factor);
  CHECK(close_factor.smallest_relative_pivot(close).first == Approx(2.0 * delta - delta * delta).epsilon(1e-8));

  // Invariant under any diagonal scaling (the ordering depends on the pattern only), so a
  // regular matrix scaled over 24 decades is solved by CHOLMOD with the rcond of the unscaled one.
  const SparseMatrix K = laplacian_2d(20);
  Eigen::VectorXd t(K.rows());
  for (Index i = 0; i < t.size(); ++i) t[i] = std::pow(10.0, 12.0 * std::sin(0.7 * static_cast<double>(i)));
  const SparseMatrix scaled = t.asDiagonal() * K * t.asDiagonal();
  CholeskyFactor plain, wide;
  const Eigen::VectorXd plain_rhs = manufactured(K.rows());
  const Eigen::VectorXd wide_rhs = t.asDiagonal() * plain_rhs;
  Eigen::VectorXd y;
  const SolveReport r_plain = solve_system(K, plain_rhs, x, MatrixClass::spd, {}, plain);
  const SolveReport r_wide = solve_system(scaled, wide_rhs, y, MatrixClass::spd, {}, wide);
  CHECK(r_wide.solver == "cholmod");
  CHECK(r_wide.rcond == Approx(r_plain.rcond).epsilon(1e-12));
  CHECK(wide.smallest_relative_pivot(scaled).second == plain.smallest_relative_pivot(K).second);
  const Eigen::VectorXd unscaled = t.asDiagonal() * y;  // scaled·y = T K T y = T b, so K (T y) = b
  CHECK((unscaled - x).norm() <= 1e-10 * x.norm());
}

TEST_CASE("The LU-class solve keeps its UMFPACK factor; κ's 1-norm estimate with it is the fresh-LU one", "[solvers]") {
  // Above the dense limit the estimator applies S⁻¹ and S⁻ᴴ; with the solve's factor of A they are
  // D^1/2 A⁻¹ D^1/2 and D^1/2 A⁻ᴴ D^1/2: the same operator, so the same estimate to round-off.
  const ConditionOptions sparse{.dense_limit = 0};
  {
    const SparseMatrix H = helmholtz_1d(400, 20.0);
    const Eigen::VectorXd b = manufactured(H.rows());
    Eigen::VectorXd x, y;
    CholeskyFactor cholesky;
    LuFactor lu;
    CHECK(solve_system(H, b, x, MatrixClass::symmetric_indefinite, {}, cholesky, lu).solver == "umfpack");
    REQUIRE(lu.size() == H.rows());
    CHECK_FALSE(lu.is_complex());
    CHECK(cholesky.empty());
    lu.solve(b, y);
    CHECK((y - x).norm() <= 1e-12 * x.norm());
    const ConditionEstimate fresh = estimate_condition(H, MatrixClass::symmetric_indefinite, sparse);
    const ConditionEstimate reused = estimate_condition(H, MatrixClass::symmetric_indefinite, sparse, cholesky, lu);
    CHECK(reused.method == "lu_1norm");
    CHECK(reused.condition == Approx(fresh.condition).epsilon(1e-8));
    Eigen::VectorXcd z;
    CHECK_THROWS_AS(lu.solve(Eigen::VectorXcd(b.cast<std::complex<double>>()), z), SolverError);
  }
  {
    const ComplexSparseMatrix A = helmholtz_2d_impedance(30, 8.0);
    const Eigen::VectorXcd b = manufactured_complex(A.rows());
    Eigen::VectorXcd x, y;
    LuFactor lu;
    CHECK(solve_system(A, b, x, MatrixClass::complex_symmetric, {}, lu).solver == "umfpack");
    REQUIRE(lu.is_complex());
    lu.solve(b, y, true);  // Aᴴ y = b
    CHECK((ComplexSparseMatrix(A.adjoint()) * y - b).norm() <= 1e-10 * b.norm());
    const ConditionEstimate fresh = estimate_condition(A, MatrixClass::complex_symmetric, sparse);
    const ConditionEstimate reused = estimate_condition(A, MatrixClass::complex_symmetric, sparse, lu);
    CHECK(reused.condition == Approx(fresh.condition).epsilon(1e-8));
    // An SPD solve keeps no LU factor.
    Eigen::VectorXd r;
    CholeskyFactor cholesky;
    LuFactor none;
    solve_system(laplacian_2d(10), manufactured(100), r, MatrixClass::spd, {}, cholesky, none);
    CHECK(none.empty());
    CHECK_FALSE(cholesky.empty());
  }
}
