#include "solvers/condition_estimate.hpp"

#include "solvers/cholesky_factor.hpp"
#include "solvers/symmetry.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <random>

namespace pum {

namespace {

SolverError condition_error(const std::string& reason, const SparseMatrix& K) {
  return SolverError(reason, "condition_estimate", K.cols(), K.nonZeros(), -1);
}

struct RitzValue {
  double theta = 0.0;
  double error_bound = 0.0;
  Index steps = 0;
};

// LAPACK's tridiagonal solve by Gaussian elimination with partial pivoting (Fortran interface;
// the system LAPACK SuiteSparse links already, as space/linear_dependency.cpp's dgeqrf).
extern "C" void dgtsv_(const int* n, const int* nrhs, double* dl, double* d, double* du, double* b, const int* ldb,
                       int* info);

// |s_m|, the last component of the unit eigenvector of the m × m symmetric tridiagonal T
// (diagonal alpha, off-diagonal beta[0..m−2]) for its eigenvalue theta: two steps of inverse
// iteration with T − θI (dgtsv, O(m) each). θ is an eigenvalue to round-off, so the first solve
// already points along the eigenvector; an exactly singular T − θI (dgtsv's info > 0) is solved
// with θ moved by round-off of T's size, as in inverse iteration generally (the elimination this
// replaced put that round-off in place of a zero pivot instead).
double last_eigenvector_component(const std::vector<double>& alpha, const std::vector<double>& beta,
                                  double theta) {
  const std::size_t m = alpha.size();
  if (m == 1) return 1.0;
  double scale = 0.0;
  for (std::size_t i = 0; i < m; ++i) scale = std::max(scale, std::abs(alpha[i]) + (i + 1 < m ? std::abs(beta[i]) : 0.0));
  const double tiny = std::numeric_limits<double>::epsilon() * std::max(scale, std::numeric_limits<double>::min());
  const int order = static_cast<int>(m), one = 1;
  std::vector<double> d(m), du(m - 1), dl(m - 1), y(m, 1.0);
  for (int iteration = 0; iteration < 2; ++iteration) {
    const std::vector<double> rhs = y;
    int info = 1;
    for (int attempt = 0; attempt < 4 && info != 0; ++attempt) {
      const double shift = theta + attempt * std::max(tiny, 4.0 * std::numeric_limits<double>::epsilon() * std::abs(theta));
      for (std::size_t i = 0; i < m; ++i) d[i] = alpha[i] - shift;
      std::copy_n(beta.begin(), m - 1, du.begin());
      std::copy_n(beta.begin(), m - 1, dl.begin());
      y = rhs;
      dgtsv_(&order, &one, dl.data(), d.data(), du.data(), y.data(), &order, &info);
    }
    if (info != 0) return 1.0;  // never met: |s_m| ≤ 1, so the bound β_k stays conservative
    double norm = 0.0;
    for (double v : y) norm = std::max(norm, std::abs(v));
    for (double& v : y) v /= norm;  // the max-norm keeps the next solve from overflowing
  }
  double norm = 0.0;
  for (double v : y) norm += v * v;
  return std::abs(y[m - 1]) / std::sqrt(norm);
}

// Largest eigenvalue of a symmetric positive semi-definite operator by the Lanczos process
// without reorthogonalisation: the extreme Ritz value converges first and loss of orthogonality
// only produces copies of converged values (Paige 1980), so three vectors suffice. The stopping
// test runs after every step: the eigenvalues of T_k alone (O(k²)) and the last component of
// the top eigenvector by inverse iteration (O(k)), not T_k's full eigendecomposition (O(k³)),
// which the test used to compute every 10 steps only: a run stops at the first step whose bound
// is met (the plain run on fe_cutoff160 at 34 steps instead of 60 and a shift-invert run).
// The bound is on the distance from θ to the nearest eigenvalue, which need not be the largest
// while the Krylov space has not found it: on the FE P1 topological-tip elasticity system at 20²
// nodes (854 unknowns, elastic_mode_i_study.json) the run on S⁻¹ met 5e-3 θ from step 7 to 10
// (bounds 2.6e-3–4.0e-3 θ, θ stagnant to 5e-5) 2.4 % below λ_max(S⁻¹); at step 11 the bound
// jumped to 8.6e-2 as the top eigenvalue entered, and from step 13 on it was met for good. So a
// run stops only once the bound has held for `persistence` consecutive steps, and not before
// step `trusted_from_step` (the old rule's first test).
constexpr Index trusted_from_step = 10;
constexpr Index persistence = 5;

RitzValue lanczos_largest(const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>& apply,
                          Index n, Index max_steps, double tolerance) {
  std::mt19937_64 generator(20001);  // fixed seed: reproducible estimates
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (Index i = 0; i < n; ++i) v[i] = uniform(generator);
  v.normalize();
  Eigen::VectorXd v_previous = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd w(n);
  std::vector<double> alpha, beta;  // T_k: diagonal alpha, off-diagonal beta
  double beta_previous = 0.0;
  RitzValue result;
  const Index steps = std::min(max_steps, n);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> tridiagonal;
  Index held = 0;  // consecutive steps whose bound met the tolerance
  for (Index k = 0; k < steps; ++k) {
    apply(v, w);
    const double a = v.dot(w);
    w -= a * v + beta_previous * v_previous;
    const double b = w.norm();
    alpha.push_back(a);
    beta.push_back(b);
    const double scale = std::abs(a) + b + beta_previous;
    const bool breakdown = b <= 1e-14 * scale;
    const Index m = static_cast<Index>(alpha.size());
    if (m == 1) {
      result.theta = a;
    } else {
      Eigen::VectorXd diagonal = Eigen::Map<Eigen::VectorXd>(alpha.data(), m);
      Eigen::VectorXd off_diagonal = Eigen::Map<Eigen::VectorXd>(beta.data(), m - 1);
      tridiagonal.computeFromTridiagonal(diagonal, off_diagonal, Eigen::EigenvaluesOnly);
      result.theta = tridiagonal.eigenvalues()[m - 1];
    }
    // |λ − θ| ≤ β_k |s_k|: the residual of the Ritz pair (last component of T's eigenvector).
    result.error_bound = breakdown ? 0.0 : b * last_eigenvector_component(alpha, beta, result.theta);
    result.steps = m;
    held = result.error_bound <= tolerance * std::abs(result.theta) ? held + 1 : 0;
    if (breakdown || (m >= trusted_from_step && held >= persistence)) break;
    v_previous.swap(v);
    v = w / b;
    beta_previous = b;
  }
  return result;
}

ConditionEstimate estimate_spd(const SparseMatrix& K, const ConditionOptions& options,
                               const CholeskyFactor* factor_of_K);

}  // namespace

SmallestEigenvalue smallest_eigenvalue(const SparseMatrix& S, Index max_steps, double tolerance) {
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> factor;
  factor.cholmod().print = 0;
  factor.compute(S);
  if (factor.info() != Eigen::Success) return {};
  return smallest_eigenvalue([&](const Eigen::VectorXd& v, Eigen::VectorXd& w) { w = factor.solve(v); }, S.cols(),
                             max_steps, tolerance);
}

SmallestEigenvalue smallest_eigenvalue(const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>& solve,
                                       Index n, Index max_steps, double tolerance) {
  SmallestEigenvalue out;
  const RitzValue inverse = lanczos_largest(solve, n, max_steps, tolerance);
  out.positive_definite = true;
  out.steps = inverse.steps;
  out.lambda_min = 1.0 / inverse.theta;
  out.error_bound = inverse.theta > inverse.error_bound
                        ? inverse.error_bound / (inverse.theta * (inverse.theta - inverse.error_bound))
                        : std::numeric_limits<double>::infinity();
  return out;
}

bool smallest_eigenvalue_exceeds(const SparseMatrix& S, double floor, bool dense) {
  SparseMatrix identity(S.rows(), S.cols());
  identity.setIdentity();
  const SparseMatrix shifted = S - floor * identity;
  if (dense) return Eigen::LLT<Eigen::MatrixXd>(Eigen::MatrixXd(shifted)).info() == Eigen::Success;
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> factor;
  factor.cholmod().print = 0;  // a failure is an answer here, not an error
  factor.compute(shifted);
  return factor.info() == Eigen::Success;
}

ConditionEstimate estimate_condition(const SparseMatrix& K, const ConditionOptions& options) {
  return estimate_spd(K, options, nullptr);
}

ConditionEstimate estimate_condition(const SparseMatrix& K, const ConditionOptions& options,
                                     const CholeskyFactor& factor_of_K) {
  return estimate_spd(K, options, &factor_of_K);
}

namespace {

ConditionEstimate estimate_spd(const SparseMatrix& K, const ConditionOptions& options,
                               const CholeskyFactor* factor_of_K) {
  if (K.rows() != K.cols()) {
    throw InputError("K", "condition estimate needs a square matrix, got " +
                              std::to_string(K.rows()) + " × " + std::to_string(K.cols()));
  }
  const Index n = K.cols();
  ConditionEstimate estimate;
  if (n == 0) throw condition_error("empty matrix", K);

  double max_entry = 0.0;
  for (Index j = 0; j < K.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(K, j); it; ++it) {
      if (!std::isfinite(it.value())) throw condition_error("matrix holds NaN or Inf", K);
      max_entry = std::max(max_entry, std::abs(it.value()));
    }
  const double asymmetry = max_asymmetry(K);
  if (asymmetry > options.symmetry_tolerance * max_entry) {
    throw condition_error("matrix is not symmetric (max|K − Kᵀ| = " + std::to_string(asymmetry) +
                              ")", K);
  }
  const Eigen::VectorXd diagonal = K.diagonal();
  for (Index i = 0; i < n; ++i)
    if (!(diagonal[i] > 0.0)) {
      throw condition_error("diagonal entry K(" + std::to_string(i) + ", " + std::to_string(i) +
                                ") = " + std::to_string(diagonal[i]) +
                                " is not positive: D^-1/2 K D^-1/2 is undefined",
                            K);
    }
  const Eigen::VectorXd inverse_root = diagonal.cwiseSqrt().cwiseInverse();
  // S itself only where a factorisation or the dense path needs it: the Lanczos runs apply it as
  // D^-1/2 K D^-1/2 v, which saves a copy of K (1.3·10⁷ non-zeros on q1p4_82).
  std::optional<SparseMatrix> scaled_matrix;
  auto scaled = [&]() -> const SparseMatrix& {
    if (!scaled_matrix) scaled_matrix = SparseMatrix(inverse_root.asDiagonal() * K * inverse_root.asDiagonal());
    return *scaled_matrix;
  };

  if (n <= options.dense_limit) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(Eigen::MatrixXd(scaled()),
                                                         Eigen::EigenvaluesOnly);
    if (eigen.info() != Eigen::Success) throw condition_error("dense eigensolver did not converge", K);
    const Eigen::VectorXd& lambda = eigen.eigenvalues();  // ascending
    estimate.method = "dense";
    estimate.lambda_max = lambda[n - 1];
    const double zero = options.zero_threshold * estimate.lambda_max;
    if (lambda[0] < -zero) {
      throw condition_error("scaled matrix is indefinite (λ_min = " + std::to_string(lambda[0]) +
                                ", λ_max = " + std::to_string(lambda[n - 1]) + ")",
                            K);
    }
    estimate.near_zero_eigenvalues = (lambda.array().abs() <= zero).count();
    if (estimate.near_zero_eigenvalues > 0) {
      estimate.lambda_min = 0.0;
      estimate.condition = std::numeric_limits<double>::infinity();
    } else {
      estimate.lambda_min = lambda[0];
      estimate.condition = estimate.lambda_max / estimate.lambda_min;
    }
    return estimate;
  }

  // λ_max: the top of a stiffness spectrum is clustered (gaps ~ 1/n² for Laplacians), where
  // plain Lanczos converges only like 1/k². A short plain run brackets λ_max from below (Ritz
  // values never exceed it); then Lanczos on (σI − S)⁻¹ with σ just above λ_max separates the
  // top eigenvalue. CHOLMOD succeeding on σI − S proves σ > λ_max (Sylvester's inertia).
  RitzValue largest = lanczos_largest(
      [&, u = Eigen::VectorXd(n)](const Eigen::VectorXd& v, Eigen::VectorXd& w) mutable {
        u = inverse_root.cwiseProduct(v);
        w.noalias() = K * u;
        w.array() *= inverse_root.array();
      },
      n,
      std::min(options.max_lanczos_steps, options.lanczos_steps_before_shift),
      options.lanczos_tolerance);
  estimate.lanczos_steps = largest.steps;
  estimate.lambda_max = largest.theta;
  estimate.lambda_max_error_bound = largest.error_bound;
  if (largest.error_bound > options.lanczos_tolerance * largest.theta) {
    double gershgorin = 0.0;  // upper bound on λ_max
    for (Index j = 0; j < K.outerSize(); ++j) {
      double column = 0.0;
      for (SparseMatrix::InnerIterator it(K, j); it; ++it)
        column += std::abs(it.value()) * inverse_root[it.row()] * inverse_root[j];
      gershgorin = std::max(gershgorin, column);
    }
    const SparseMatrix identity = [&] {
      SparseMatrix I(n, n);
      I.setIdentity();
      return I;
    }();
    double offset = std::max(largest.error_bound, 1e-12 * largest.theta);
    const double cap = gershgorin * (1.0 + 1e-12);
    for (int attempt = 0; attempt < 60; ++attempt, offset *= 4.0) {
      const double sigma = std::min(largest.theta + offset, cap);
      const SparseMatrix shifted = sigma * identity - scaled();
      Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> shifted_factor;
      shifted_factor.cholmod().print = 0;  // an expected failure, not worth a message
      shifted_factor.compute(shifted);
      if (shifted_factor.info() != Eigen::Success) {
        if (sigma >= cap) break;  // keep the plain Lanczos value and its bound
        continue;                 // σ below λ_max: shift further up
      }
      const RitzValue inverse = lanczos_largest(
          [&](const Eigen::VectorXd& v, Eigen::VectorXd& w) { w = shifted_factor.solve(v); }, n,
          options.max_lanczos_steps, options.lanczos_tolerance);
      estimate.lanczos_steps += inverse.steps;
      // μ = 1/(σ − λ): λ = σ − 1/μ, |δλ| ≈ |δμ|/μ².
      const double lambda = sigma - 1.0 / inverse.theta;
      const double bound = inverse.error_bound / (inverse.theta * inverse.theta);
      if (bound < estimate.lambda_max_error_bound) {
        estimate.lambda_max = std::max(lambda, largest.theta);
        estimate.lambda_max_error_bound = bound;
      }
      break;
    }
  }

  // λ_min: Lanczos on S⁻¹. With the solver's factor of K, S⁻¹ v = D^1/2 K⁻¹ D^1/2 v (the same
  // operator, so the same Ritz values up to round-off) and S is not factorised again; the factor
  // exists only if CHOLMOD accepted K, i.e. S is positive definite.
  const bool reuse = factor_of_K != nullptr && factor_of_K->size() == n;
  const Eigen::VectorXd root = reuse ? diagonal.cwiseSqrt() : Eigen::VectorXd();
  const SmallestEigenvalue smallest =
      reuse ? smallest_eigenvalue(
                  [&](const Eigen::VectorXd& v, Eigen::VectorXd& w) {
                    factor_of_K->solve(root.cwiseProduct(v), w);
                    w.array() *= root.array();
                  },
                  n, options.max_lanczos_steps, options.lanczos_tolerance)
            : smallest_eigenvalue(scaled(), options.max_lanczos_steps, options.lanczos_tolerance);
  if (!smallest.positive_definite) {
    estimate.method = "lanczos (not positive definite)";
    estimate.lambda_min = 0.0;
    estimate.condition = std::numeric_limits<double>::infinity();
    return estimate;
  }
  estimate.method = "lanczos";
  estimate.lanczos_steps += smallest.steps;
  estimate.lambda_min = smallest.lambda_min;
  estimate.lambda_min_error_bound = smallest.error_bound;
  estimate.condition = estimate.lambda_max / estimate.lambda_min;
  return estimate;
}

}  // namespace

}  // namespace pum
