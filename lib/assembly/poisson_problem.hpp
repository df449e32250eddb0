#pragma once
// A complete Poisson solve on typed inputs: assemble −Δu = f with the chosen boundary
// treatment, solve, and measure errors and cost. The io layer builds a PoissonProblem from a
// problem file; tests build it directly.
#include <memory>
#include <optional>
#include <vector>

#include "assembly/boundary_conditions.hpp"
#include "assembly/dependency_handling.hpp"
#include "assembly/smoothed_integration.hpp"
#include "core/timer.hpp"
#include "geometry/domain.hpp"
#include "post/analytic_field.hpp"
#include "post/error_norms.hpp"
#include "quadrature/quadrature_point.hpp"
#include "solvers/condition_mode.hpp"
#include "solvers/linear_solver.hpp"
#include "space/approximation_space.hpp"

namespace pum {


struct PoissonProblem {
  Domain domain = Domain::rectangle(Box{});
  std::shared_ptr<const ApproximationSpace> space;
  AnalyticFieldParams exact;  ///< u; f = −Δu, g = u on Γ_D, h = ∂u/∂n on Γ_N
  std::vector<BoundaryCondition> conditions;
  EssentialOptions essential;
  std::vector<QuadratureCell> cells;        ///< domain rule (unused when smoothing_cells is set)
  /// Non-empty: stabilized conforming nodal integration (assembly/smoothed_integration.hpp) for
  /// the domain terms: the stiffness from the smoothed gradients (Assembler::integrate_smoothed),
  /// the load ∫ f ψ_a with each cell's fan rule (SmoothingCell::interior). The load is not taken
  /// as f(x_L)·A_L at the node, since the fan rule costs little and removes that quadrature error.
  std::vector<SmoothingCell> smoothing_cells;
  std::vector<QuadratureCell> error_cells;  ///< rule for the error norms (empty: `cells`)
  /// Boundary rules: segments cut at the lines of the cells_x × cells_y background grid, then
  /// into boundary_subdivisions pieces, Gauss rules of boundary_degree.
  IntegrationOptions boundary_integration;
  SolverOptions solver;
  ConditionMode condition = ConditionMode::automatic;
  /// Linear dependencies of an enriched space, detected in L2 on `cells` (or the smoothing
  /// cells' interior rules).
  DependencyHandling dependencies;
};

struct PoissonSolution {
  Eigen::VectorXd coefficients;  ///< one per DOF of the space (multipliers dropped)
  Eigen::VectorXd multipliers;   ///< Lagrange multipliers, if any
  SolveReport solve;
  ErrorNorms errors;
  Index dofs = 0;
  Index unknowns = 0;  ///< dofs + multipliers
  Index nonzeros = 0;
  Index quadrature_points = 0;
  Index constrained_dofs = 0;  ///< direct imposition
  /// of D^-1/2 K D^-1/2 (K without the dependent functions, when some were detected); empty
  /// when not estimated, ∞ (null in result.json) when K is numerically singular
  std::optional<double> condition;
  std::string condition_method;
  double nitsche_beta = 0.0;  ///< the β used (Nitsche only)
  /// What the detector found (functions = 0: not run, the plain PU or detection off).
  DependencyReport dependencies;
  /// Functions taken out of the system ("remove"; 0 with "perturb").
  Index removed_dofs = 0;
  /// Refinement iterations of the perturbed solve ("perturb" only, else empty).
  std::optional<PerturbedSolveReport> perturbed;
  /// ‖c‖_2 / ‖u_h‖_L2: large values mean u_h is a small difference of large coefficients, i.e.
  /// (nearly) dependent functions carry the solution.
  double coefficient_ratio = 0.0;
  /// Things a researcher should know about the run that did not stop it, e.g. a Nitsche
  /// system that is not positive definite (β too small) or a failed condition estimate.
  std::vector<std::string> warnings;
  StageTimings timings;  ///< pu_eval, assembly, solve, condition, post (seconds)
};

/// Throws InputError for inconsistent inputs (direct imposition with a non-interpolating PU or
/// an enriched space), the PU's PartitionOfUnityError, and SolverError from the solve.
PoissonSolution solve_poisson(const PoissonProblem& problem);

}  // namespace pum
