#include <catch2/catch.hpp>
#include <cmath>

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
