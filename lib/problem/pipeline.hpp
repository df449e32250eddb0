#pragma once
// The physics-neutral pipeline: assemble → essential conditions → dependency treatment → solve
// (solver by matrix class) → condition estimate → post. A PDE enters only as a WeakForm
// (physics/weak_form.hpp) and its data; real and complex systems, one or two components, all take
// this one path. problem/build_problem.hpp makes the Discretisation; io reports the result.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "assembly/boundary_conditions.hpp"
#include "assembly/dependency_handling.hpp"
#include "assembly/smoothed_integration.hpp"
#include "core/timer.hpp"
#include "geometry/domain.hpp"
#include "physics/nitsche_parameter.hpp"
#include "physics/weak_form.hpp"
#include "post/analytic_field.hpp"
#include "post/error_norms.hpp"
#include "quadrature/quadrature_point.hpp"
#include "solvers/condition_mode.hpp"
#include "solvers/linear_solver.hpp"
#include "space/approximation_space.hpp"

namespace pum {

struct KeptCells;

/// Everything built before the assembly: the domain, the space and the integration rules.
struct Discretisation {
  Domain domain = Domain::rectangle(Box{});
  std::shared_ptr<const ApproximationSpace> space;
  std::vector<QuadratureCell> cells;  ///< domain rule (unused when smoothing_cells is set)
  /// Non-empty: stabilized conforming nodal integration (assembly/smoothed_integration.hpp) for
  /// the gradient terms (Assembler::integrate_smoothed), the value terms (source, reaction) with
  /// each cell's fan rule (SmoothingCell::interior), which costs little and removes the one-point
  /// quadrature error of f(x_L)·A_L.
  std::vector<SmoothingCell> smoothing_cells;
  std::vector<QuadratureCell> error_cells;  ///< rule for the error norms (empty: `cells`)
  /// Boundary rules: segments cut at the lines of the cells_x × cells_y background grid, then
  /// into boundary_subdivisions pieces, Gauss rules of boundary_degree.
  IntegrationOptions boundary_integration;
  /// Crack growth with reuse (assembly/kept_cells.hpp): the plain cells' contribution kept from
  /// the previous configuration, owned by ReusableParts; nullptr: every cell is integrated.
  KeptCells* kept_cells = nullptr;

  /// The domain rule the dependency detection and the error norms fall back to: `cells`, or the
  /// smoothing cells' interior rules.
  std::vector<QuadratureCell> domain_rule() const;
};

/// One boundary condition with its data, one function per component: Dirichlet g(x) (the normal
/// argument is unused), Neumann h(x, n) or impedance g(x, n) (∂u/∂n − i·k·u = g).
template <class Scalar>
struct BoundaryData {
  BoundaryKind kind = BoundaryKind::dirichlet;
  std::vector<Index> segments;
  ComponentData<Scalar> value;
  /// Neumann data on crack faces ("crack:K"): points on both faces, each a hair off the crack on
  /// its side with that side's outward normal (problem/build_problem.cpp), integrated besides
  /// `segments`.
  std::vector<BoundaryQuadraturePoint> faces{};
};

/// The data of one solve: the source f per component and the boundary conditions.
template <class Scalar>
struct SystemData {
  ComponentData<Scalar> source;
  std::vector<BoundaryData<Scalar>> conditions;
};

struct PipelineOptions {
  EssentialOptions essential;
  SolverOptions solver;
  ConditionMode condition = ConditionMode::automatic;
  /// Linear dependencies of an enriched space, detected in L2 on the domain rule.
  DependencyHandling dependencies;
  /// The exact solution per scalar part (components; real and imaginary part of a complex
  /// field); empty: no error norms.
  std::vector<AnalyticFieldParams> exact;
};

struct PipelineResult {
  std::string weak_form;
  MatrixClass matrix_class = MatrixClass::spd;
  int components = 1;
  /// Scalar parts per space DOF: components (real systems) or 2 (a complex field: re, im).
  int parts = 1;
  /// dofs × parts: column p the coefficients of scalar part p (multipliers dropped).
  Eigen::MatrixXd coefficients;
  SolveReport solve;
  std::optional<ErrorNorms> errors;  ///< empty without an exact solution
  /// The exact field per scalar part the errors were measured against (PipelineOptions::exact).
  std::vector<AnalyticFieldParams> exact;
  double solution_l2 = 0.0;          ///< ‖u_h‖_L2 over all parts
  Index dofs = 0;       ///< of the space
  Index unknowns = 0;   ///< components·dofs + multipliers
  Index multipliers = 0;
  Index multipliers_dropped = 0;  ///< redundant corner multipliers removed (assembly/essential_conditions.hpp)
  Index nonzeros = 0;
  Index quadrature_points = 0;
  Index constrained_dofs = 0;  ///< direct imposition
  /// of D^-1/2 K D^-1/2 (K without the dependent functions, when some were detected); empty
  /// when not estimated, ∞ (null in result.json) when K is numerically singular
  std::optional<double> condition;
  std::string condition_method;
  double nitsche_beta = 0.0;  ///< the fixed β used (Nitsche with essential.beta; 0: estimated)
  /// The patch-wise estimate of the Nitsche parameter (default β, physics/nitsche_parameter.hpp).
  std::optional<NitscheEstimate> nitsche_estimate;
  /// What the detector found (functions = 0: not run, the plain PU or detection off).
  DependencyReport dependencies;
  /// Unknowns taken out of the system ("remove": dependent functions × components; 0 with "perturb").
  Index removed_dofs = 0;
  /// Refinement iterations of the perturbed solve ("perturb" only, else empty).
  std::optional<PerturbedSolveReport> perturbed;
  /// (‖c‖_2/√N) / (‖u_h‖_L2/√|Ω|), N the number of coefficients: 1 for a constant on a plain PU,
  /// independent of h and of the units. Large values mean u_h is a small difference of large
  /// coefficients, i.e. (nearly) dependent functions carry the solution.
  double coefficient_ratio = 0.0;
  /// Things a researcher should know about the run that did not stop it, e.g. a Nitsche
  /// system that is not positive definite (β too small) or a failed condition estimate.
  std::vector<std::string> warnings;
  StageTimings timings;  ///< pu_eval, assembly, nitsche_beta, dependencies, solve, condition, post (seconds)
  int threads = 1;       ///< threads of the parallel loops
};

/// Runs the pipeline. Throws InputError for inconsistent inputs (direct imposition with a
/// non-interpolating PU or an enriched space, "perturb" with a system that is not SPD), the PU's
/// PartitionOfUnityError, and SolverError from the solve.
template <class Scalar>
PipelineResult run_pipeline(const Discretisation& discretisation, const WeakForm<Scalar>& form,
                            const SystemData<Scalar>& data, const PipelineOptions& options);

extern template PipelineResult run_pipeline<double>(const Discretisation&, const WeakForm<double>&,
                                                    const SystemData<double>&, const PipelineOptions&);
extern template PipelineResult run_pipeline<std::complex<double>>(const Discretisation&,
                                                                  const WeakForm<std::complex<double>>&,
                                                                  const SystemData<std::complex<double>>&,
                                                                  const PipelineOptions&);

}  // namespace pum
