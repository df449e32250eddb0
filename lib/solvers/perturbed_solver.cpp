#include "solvers/perturbed_solver.hpp"

#include <Eigen/CholmodSupport>
#include <cmath>

#include "core/timer.hpp"
#include "solvers/symmetry.hpp"

namespace pum {

PerturbedSolveReport solve_perturbed(const SparseMatrix& K, const Eigen::VectorXd& b,
                                     Eigen::VectorXd& x, const PerturbedSolveOptions& options) {
  PerturbedSolveReport report;
  report.epsilon = options.epsilon;
  SolveReport& solve = report.solve;
  solve.solver = "cholmod";
  solve.unknowns = K.cols();
  solve.matrix_nonzeros = K.nonZeros();
  auto fail = [&](const std::string& reason) {
    return SolverError(reason, "babuska_perturbation", solve.unknowns, solve.matrix_nonzeros, -1);
  };
  if (K.rows() != K.cols()) throw InputError("K", "perturbed solve needs a square matrix");
  if (b.size() != K.rows()) throw InputError("b", "right-hand side size does not match K");
  if (!(options.epsilon > 0.0)) throw InputError("epsilon", "must be positive");
  const Index n = K.cols();

  double max_entry = 0.0;
  for (Index j = 0; j < K.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(K, j); it; ++it) {
      if (!std::isfinite(it.value())) throw fail("matrix holds NaN or Inf");
      max_entry = std::max(max_entry, std::abs(it.value()));
    }
  if (!b.allFinite()) throw fail("right-hand side holds NaN or Inf");
  if (max_asymmetry(K) > options.symmetry_tolerance * max_entry) throw fail("matrix is not symmetric");
  solve.symmetric = true;
  const Eigen::VectorXd diagonal = K.diagonal();
  for (Index i = 0; i < n; ++i)
    if (!(diagonal[i] > 0.0)) throw fail("diagonal entry " + std::to_string(i) + " is not positive");

  x = Eigen::VectorXd::Zero(n);
  if (n == 0 || b.norm() == 0.0) return report;

  // The smaller ε, the faster the refinement converges in the eigendirections with small λ > 0
  // (which carry genuine solution components in near-dependent spaces: P1 × P8 loses two digits
  // at ε = 1e-8 against 1e-12); but K_ε must stay numerically positive definite, so a rejected
  // factorisation is retried with ε × 100 up to max_epsilon before K is declared indefinite.
  Stopwatch watch;
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> factor;
  factor.cholmod().print = 0;
  for (double epsilon = options.epsilon;; epsilon *= 100.0) {
    SparseMatrix perturbed = K;
    perturbed.diagonal() += epsilon * diagonal;
    factor.compute(perturbed);
    report.epsilon = epsilon;
    if (factor.info() == Eigen::Success) break;
    if (epsilon * 100.0 > options.max_epsilon * (1.0 + 1e-12))
      throw fail("K + ε diag(K) is not positive definite for ε up to " + std::to_string(epsilon) + ": K is indefinite");
  }
  solve.factor_seconds = watch.seconds();
  solve.factor_nonzeros = static_cast<Index>(factor.cholmod().lnz);
  solve.fill_ratio = solve.matrix_nonzeros > 0 ? static_cast<double>(solve.factor_nonzeros) /
                                                     static_cast<double>(solve.matrix_nonzeros)
                                               : 0.0;
  watch.restart();
  x = factor.solve(b);
  Eigen::VectorXd residual = b - K * x;
  for (;;) {
    if (report.iterations >= options.max_iterations) {
      throw fail("iterative refinement did not converge in " + std::to_string(options.max_iterations) +
                 " steps (energy ratio " + std::to_string(report.energy_ratio) + ")");
    }
    const Eigen::VectorXd correction = factor.solve(residual);
    x += correction;
    ++report.iterations;
    residual = b - K * x;
    if (!x.allFinite()) throw fail("iterate became non-finite");
    const double energy = x.dot(K * x);
    const double correction_energy = correction.dot(K * correction);
    const double previous_ratio = report.energy_ratio;
    report.energy_ratio = energy > 0.0 ? std::abs(correction_energy) / energy : 0.0;
    if (report.energy_ratio <= options.tolerance) break;
    // Round-off floor (ill-conditioned K): the corrections stop shrinking while the residual is
    // already at its attainable level.
    const bool stagnating = report.iterations > 1 && report.energy_ratio >= 0.9 * previous_ratio;
    if (stagnating && residual.norm() <= options.residual_tolerance * b.norm()) break;
  }
  solve.solve_seconds = watch.seconds();
  solve.relative_residual = residual.norm() / b.norm();
  if (!(solve.relative_residual <= options.residual_tolerance)) {
    throw fail("relative residual " + std::to_string(solve.relative_residual) +
               " after refinement: the right-hand side is not in the range of K");
  }
  return report;
}

}  // namespace pum
