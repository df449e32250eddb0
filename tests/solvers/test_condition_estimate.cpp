#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "solvers/condition_estimate.hpp"
#include "solvers/test_matrices.hpp"

using namespace pum;
using namespace pum::test;

namespace {
// D^-1/2 K D^-1/2 of tridiag(−1, 2, −1) is tridiag(−1, 2, −1)/2 with eigenvalues
// 1 − cos(kπ/(n+1)) = 2 sin²(kπ/(2(n+1))), k = 1..n (written without cancellation).
double lambda_k(Index k, Index n) {
  const double s = std::sin(M_PI * static_cast<double>(k) / (2.0 * static_cast<double>(n + 1)));
  return 2.0 * s * s;
}
}  // namespace

TEST_CASE("Condition of the scaled 1D Laplacian: dense and Lanczos against the closed form", "[solvers]") {
  // (dense, n): the dense path up to a size that stays quick, Lanczos beyond dense_limit too.
  for (auto [dense, n] : {std::pair{true, Index(300)}, std::pair{true, Index(1200)},
                          std::pair{false, Index(300)}, std::pair{false, Index(3000)}}) {
    const SparseMatrix K = laplacian_1d(n);
    const double exact_min = lambda_k(1, n), exact_max = lambda_k(n, n);
    {
      ConditionOptions options;
      options.dense_limit = dense ? n : 0;
      const ConditionEstimate e = estimate_condition(K, options);
      INFO("n = " << n << ", method " << e.method);
      CHECK(e.method == (dense ? "dense" : "lanczos"));
      CHECK(std::abs(e.lambda_min - exact_min) <= 1e-6 * exact_min);
      CHECK(std::abs(e.lambda_max - exact_max) <= 1e-6 * exact_max);
      CHECK(std::abs(e.condition - exact_max / exact_min) <= 1e-6 * exact_max / exact_min);
      if (dense) {
        CHECK(e.near_zero_eigenvalues == 0);
      } else {
        CHECK(e.lanczos_steps > 0);
        CHECK(e.lanczos_steps < 2 * options.max_lanczos_steps + options.lanczos_steps_before_shift);
        CHECK(e.lambda_max_error_bound <= 1e-6 * exact_max);
      }
    }
  }
}

TEST_CASE("Condition estimate is invariant under diagonal scaling of K", "[solvers]") {
  // K' = T K T with T = diag(t_i): the scaled matrix, hence κ, is unchanged.
  const SparseMatrix K = laplacian_2d(30);
  Eigen::VectorXd t(K.rows());
  for (Index i = 0; i < t.size(); ++i) t[i] = std::pow(10.0, static_cast<double>(i % 9) - 4.0);
  const SparseMatrix scaled = t.asDiagonal() * K * t.asDiagonal();
  for (Index limit : {Index(5000), Index(0)}) {
    const ConditionEstimate a = estimate_condition(K, {.dense_limit = limit});
    const ConditionEstimate b = estimate_condition(scaled, {.dense_limit = limit});
    CHECK(b.condition == Approx(a.condition).epsilon(1e-8));
  }
}

TEST_CASE("Semi-definite matrices report λ_min = 0, κ = inf and the null-space size", "[solvers]") {
  // Two disconnected Neumann Laplacians: exactly two zero eigenvalues.
  Triplets t;
  laplacian_2d(8, true, 0.0, 0, &t);
  laplacian_2d(8, true, 0.0, 64, &t);
  const SparseMatrix K = from_triplets(128, 128, t);
  const ConditionEstimate dense = estimate_condition(K);
  CHECK(dense.method == "dense");
  CHECK(dense.near_zero_eigenvalues == 2);
  CHECK(dense.lambda_min == 0.0);
  CHECK(std::isinf(dense.condition));
  CHECK(dense.lambda_max > 1.0);
  CHECK(dense.lambda_max <= 2.0 + 1e-12);  // Gershgorin bound of the scaled graph Laplacian
}

TEST_CASE("Condition estimate rejects what it cannot scale", "[solvers]") {
  SparseMatrix K = laplacian_1d(20);
  K.coeffRef(4, 4) = 0.0;
  CHECK_THROWS_AS(estimate_condition(K), SolverError);
  K.coeffRef(4, 4) = -1.0;
  CHECK_THROWS_AS(estimate_condition(K), SolverError);
  SparseMatrix unsymmetric = laplacian_1d(20);
  unsymmetric.coeffRef(0, 1) = -2.0;
  CHECK_THROWS_AS(estimate_condition(unsymmetric), SolverError);
  SparseMatrix indefinite = laplacian_1d(20);
  indefinite.coeffRef(3, 4) = indefinite.coeffRef(4, 3) = -5.0;
  CHECK_THROWS_AS(estimate_condition(indefinite), SolverError);
  SparseMatrix nan = laplacian_1d(20);
  nan.coeffRef(2, 2) = std::nan("");
  CHECK_THROWS_AS(estimate_condition(nan), SolverError);
  CHECK_THROWS_AS(estimate_condition(SparseMatrix(3, 4)), InputError);
}

TEST_CASE("κ at the report tolerance lies within 1 % below the dense κ, in fewer Lanczos steps", "[solvers]") {
  // condition_report_tolerance τ: both Ritz values are lower bounds within τ θ of their
  // eigenvalues, so κ/(1 + τ)² ≤ κ_reported ≤ κ. Matrices: the badly scaled 2D Laplacian, a 2D
  // Laplacian with a coefficient jumping by 10⁴ across two quadrants, the 1D Laplacian (a
  // clustered top: the plain run's 1/k² convergence) and a weakly coupled diagonal 1 … 2
  // (1,500 eigenvalues 6.7e-4 apart: no separated top or bottom).
  const double tau = condition_report_tolerance;
  Eigen::VectorXd t(900);
  for (Index i = 0; i < t.size(); ++i) t[i] = std::pow(10.0, static_cast<double>(i % 7) - 3.0);
  const SparseMatrix badly_scaled = t.asDiagonal() * laplacian_2d(30) * t.asDiagonal();
  Triplets jump;
  const Index m = 30;
  auto coefficient = [](Index i, Index j) { return (i < 15) == (j < 15) ? 1.0 : 1e4; };
  for (Index j = 0; j < m; ++j)
    for (Index i = 0; i < m; ++i) {
      const Index a = i + m * j;
      double diagonal = 0.0;
      const Index neighbours[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& nb : neighbours) {
        const double c = 0.5 * (coefficient(i, j) + coefficient(std::clamp<Index>(nb[0], 0, m - 1), std::clamp<Index>(nb[1], 0, m - 1)));
        diagonal += c;
        if (nb[0] >= 0 && nb[0] < m && nb[1] >= 0 && nb[1] < m) jump.emplace_back(a, nb[0] + m * nb[1], -c);
      }
      jump.emplace_back(a, a, diagonal);
    }
  Triplets top;
  for (Index i = 0; i < 1500; ++i) top.emplace_back(i, i, 1.0 + static_cast<double>(i) / 1500.0);
  for (Index i = 0; i + 1 < 1500; ++i) {  // couple neighbours weakly: D scaling then matters
    top.emplace_back(i, i + 1, 1e-3);
    top.emplace_back(i + 1, i, 1e-3);
  }
  const std::vector<std::pair<const char*, SparseMatrix>> cases = {
      {"badly scaled 2D Laplacian", badly_scaled},
      {"coefficient jump 1e4", from_triplets(900, 900, jump)},
      {"1D Laplacian", laplacian_1d(1500)},
      {"weakly coupled diagonal", from_triplets(1500, 1500, top)}};
  for (const auto& [name, K] : cases) {
    INFO(name);
    const ConditionEstimate dense = estimate_condition(K, {.dense_limit = 5000});
    const ConditionEstimate report = estimate_condition(K, {.dense_limit = 0, .lanczos_tolerance = tau});
    const ConditionEstimate tight = estimate_condition(K, {.dense_limit = 0});
    REQUIRE(dense.method == "dense");
    REQUIRE(report.method == "lanczos");
    CHECK(report.condition <= dense.condition * (1.0 + 1e-10));
    CHECK(report.condition >= dense.condition / ((1.0 + tau) * (1.0 + tau)));
    CHECK(report.lambda_max <= dense.lambda_max * (1.0 + 1e-12));  // Ritz values from below
    CHECK(report.lambda_max >= dense.lambda_max * (1.0 - tau));
    CHECK(report.lambda_min >= dense.lambda_min * (1.0 - 1e-10));
    CHECK(report.lambda_min <= dense.lambda_min * (1.0 + tau) / (1.0 - tau));
    CHECK(report.lambda_max_error_bound <= tau * report.lambda_max);
    // λ_min within its Ritz residual bound (plus round-off): the bound is on the distance to the
    // nearest eigenvalue, the smallest one where the run has resolved the bottom of the spectrum,
    // as on S⁻¹'s separated top here. Not λ_max: on the clustered tops of the Laplacians the
    // nearest eigenvalue is a lower one (badly scaled 2D: 7.9e-3 below λ_max against a bound of
    // 5.0e-3, 4e-3 relative), and not on the weakly coupled diagonal, whose ends are not
    // separated (κ stays within the 1 % above all the same).
    if (std::string(name) != "weakly coupled diagonal")
      CHECK(std::abs(report.lambda_min - dense.lambda_min) <= report.lambda_min_error_bound + 1e-10 * dense.lambda_min);
    // The tight default reproduces the dense κ; the report tolerance gets there in fewer steps.
    CHECK(std::abs(tight.condition - dense.condition) <= 1e-6 * dense.condition);
    CHECK(report.lanczos_steps < tight.lanczos_steps);
  }
}

TEST_CASE("smallest_eigenvalue_exceeds certifies λ_min > floor by the Cholesky of S − floor·I", "[solvers]") {
  // Scaled 1D Laplacian: λ_min(S) = lambda_k(1, n), with S = K/2 exactly.
  for (Index n : {Index(50), Index(2000)}) {
    const SparseMatrix S = 0.5 * laplacian_1d(n);
    const double lambda_min = lambda_k(1, n);
    for (bool dense : {true, false}) {
      if (dense && n > 500) continue;  // a dense LLT of order 2000 only costs time
      INFO("n = " << n << ", dense " << dense);
      CHECK(smallest_eigenvalue_exceeds(S, (1.0 - 1e-6) * lambda_min, dense));
      CHECK_FALSE(smallest_eigenvalue_exceeds(S, (1.0 + 1e-6) * lambda_min, dense));
      CHECK(smallest_eigenvalue_exceeds(S, 0.0, dense));
    }
  }
  // Semi-definite: λ_min = 0 is not above any positive floor.
  const SparseMatrix neumann = laplacian_2d(10, true);
  CHECK_FALSE(smallest_eigenvalue_exceeds(neumann, 1e-10));
  CHECK_FALSE(smallest_eigenvalue_exceeds(neumann, 1e-10, true));
}
