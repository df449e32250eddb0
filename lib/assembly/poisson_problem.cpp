#include "assembly/poisson_problem.hpp"

#include "assembly/essential_conditions.hpp"
#include "assembly/poisson.hpp"
#include "core/errors.hpp"
#include "quadrature/boundary_quadrature.hpp"
#include "solvers/condition_estimate.hpp"

namespace pum {

namespace {

std::vector<Index> segments_of(const PoissonProblem& p, BoundaryKind kind) {
  std::vector<Index> segments;
  for (const BoundaryCondition& c : p.conditions)
    if (c.kind == kind) segments.insert(segments.end(), c.segments.begin(), c.segments.end());
  std::sort(segments.begin(), segments.end());
  segments.erase(std::unique(segments.begin(), segments.end()), segments.end());
  return segments;
}

/// K and f restricted to the unknowns `keep` (ascending): the system without the removed functions.
void restrict_system(const SparseMatrix& k, const Eigen::VectorXd& f, const std::vector<Index>& keep,
                     SparseMatrix& k_kept, Eigen::VectorXd& f_kept) {
  std::vector<Index> position(static_cast<std::size_t>(k.rows()), -1);
  for (std::size_t a = 0; a < keep.size(); ++a) position[static_cast<std::size_t>(keep[a])] = static_cast<Index>(a);
  std::vector<Eigen::Triplet<double, Index>> triplets;
  triplets.reserve(static_cast<std::size_t>(k.nonZeros()));
  for (Index col = 0; col < k.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(k, col); it; ++it) {
      const Index r = position[static_cast<std::size_t>(it.row())], c = position[static_cast<std::size_t>(it.col())];
      if (r >= 0 && c >= 0) triplets.emplace_back(r, c, it.value());
    }
  const Index n = static_cast<Index>(keep.size());
  k_kept.resize(n, n);
  k_kept.setFromTriplets(triplets.begin(), triplets.end());
  f_kept.resize(n);
  for (Index a = 0; a < n; ++a) f_kept[a] = f[keep[static_cast<std::size_t>(a)]];
}

}  // namespace

PoissonSolution solve_poisson(const PoissonProblem& p) {
  if (!p.space) throw InputError("pu", "no approximation space");
  const ApproximationSpace& space = *p.space;
  const AnalyticFieldParams exact = p.exact;
  const ScalarFunction source = [exact](const Vec2& x) { return -evaluate(exact, x).laplacian(); };
  const ScalarFunction dirichlet = [exact](const Vec2& x) { return evaluate(exact, x).value; };
  const std::vector<Index> dirichlet_segments = segments_of(p, BoundaryKind::dirichlet);
  const std::vector<Index> neumann_segments = segments_of(p, BoundaryKind::neumann);
  const EssentialMethod method = p.essential.method;
  if (method == EssentialMethod::direct && (!space.pu().is_interpolating() || !space.is_plain_pu()))
    throw InputError("essential.method",
                     "direct imposition needs an interpolating PU without enrichment (Kronecker delta); " +
                         space.pu().name() + " is not: use nitsche, penalty or lagrange");

  PoissonSolution out;
  out.dofs = space.dof_count();
  std::vector<Index> pieces;
  if (method == EssentialMethod::lagrange) {
    double mean_scale = 0.0;
    for (Index i = 0; i < space.node_count(); ++i) mean_scale += space.node_scale(i);
    mean_scale /= double(space.node_count());
    pieces = multiplier_pieces(p.domain, dirichlet_segments, mean_scale);
  }
  const Index multipliers = multiplier_count(pieces);
  out.unknowns = out.dofs + multipliers;

  Stopwatch watch;
  Assembler assembler(space, out.unknowns);
  const DiffusionIntegrand diffusion;
  const LoadIntegrand load(source);
  const Integrand* domain_terms[] = {&diffusion, &load};
  if (p.smoothing_cells.empty()) {
    assembler.integrate(p.cells, domain_terms);
  } else {
    const Integrand* stiffness[] = {&diffusion};
    assembler.integrate_smoothed(p.smoothing_cells, stiffness);
    const Integrand* source_terms[] = {&load};
    assembler.integrate(interior_quadrature(p.smoothing_cells), source_terms);
  }

  if (!neumann_segments.empty()) {
    const NeumannIntegrand neumann([exact](const Vec2& x, const Vec2& n) { return evaluate(exact, x).gradient.dot(n); });
    const Integrand* terms[] = {&neumann};
    // With SCNI, on the smoothing cells' own edge points (see boundary_points()).
    assembler.integrate(p.smoothing_cells.empty()
                            ? boundary_quadrature(p.domain, neumann_segments, p.boundary_integration)
                            : boundary_points(p.smoothing_cells, p.domain, neumann_segments),
                        terms);
  }

  if (!dirichlet_segments.empty()) {
    if (method == EssentialMethod::nitsche) {
      out.nitsche_beta = p.essential.nitsche_beta > 0 ? p.essential.nitsche_beta
                                                      : default_nitsche_beta(space.pu().consistency_order());
      const NitscheIntegrand nitsche(space, dirichlet, out.nitsche_beta);
      const Integrand* terms[] = {&nitsche};
      assembler.integrate(boundary_quadrature(p.domain, dirichlet_segments, p.boundary_integration), terms);
    } else if (method == EssentialMethod::penalty) {
      const PenaltyIntegrand penalty(space, dirichlet, p.essential.penalty);
      const Integrand* terms[] = {&penalty};
      assembler.integrate(boundary_quadrature(p.domain, dirichlet_segments, p.boundary_integration), terms);
    } else if (method == EssentialMethod::lagrange) {
      add_lagrange_multipliers(assembler, space, p.domain, dirichlet_segments, pieces, dirichlet,
                               boundary_quadrature(p.domain, dirichlet_segments, p.boundary_integration));
    }
  }
  SparseMatrix k = assembler.matrix();
  Eigen::VectorXd f = assembler.rhs();
  out.quadrature_points = assembler.points();
  out.timings.add("pu_eval", assembler.evaluation_seconds());
  out.timings.add("assembly", watch.seconds() - assembler.evaluation_seconds());

  if (method == EssentialMethod::direct && !dirichlet_segments.empty()) {
    const std::vector<Index> nodes = nodes_on_segments(space.pu(), p.domain, dirichlet_segments);
    Eigen::VectorXd values(static_cast<Index>(nodes.size()));
    for (std::size_t a = 0; a < nodes.size(); ++a) values[static_cast<Index>(a)] = dirichlet(space.pu().node(nodes[a]));
    impose_nodal_values(k, f, nodes, values);
    out.constrained_dofs = static_cast<Index>(nodes.size());
  }
  out.nonzeros = k.nonZeros();

  const DependencyHandling& dep = p.dependencies;
  if (!space.is_plain_pu() && (dep.options.local || dep.options.global)) {
    watch.restart();
    const std::vector<QuadratureCell> smoothed_rule =
        p.cells.empty() ? interior_quadrature(p.smoothing_cells) : std::vector<QuadratureCell>{};
    out.dependencies = detect_linear_dependencies(space, p.cells.empty() ? smoothed_rule : p.cells, dep.options);
    out.timings.add("dependencies", watch.seconds());
  }

  watch.restart();
  Eigen::VectorXd x;
  const bool enriched = !space.is_plain_pu();
  // An enriched space keeps near-dependencies below the detector's tolerance (at high p the
  // smallest genuine residuals and the round-off of exact ones overlap), so a symmetric system
  // that CHOLMOD rejects is solved as the semi-definite system it is, by Babuška's perturbation,
  // rather than by UMFPACK/SPQR, whose pivot thresholds then drop genuine columns.
  const auto solve_system = [&](const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& y) {
    if (enriched && multipliers == 0 && p.solver.kind == SolverKind::automatic) {
      SolverOptions cholmod = p.solver;
      cholmod.kind = SolverKind::cholmod;
      try {
        out.solve = solve(a, b, y, cholmod);
        return;
      } catch (const SolverError& e) {
        try {
          out.perturbed = solve_perturbed(a, b, y, dep.perturbation);
          out.solve = out.perturbed->solve;
          out.warnings.push_back("the enriched system is numerically singular (CHOLMOD: " + e.reason + "; " +
                                 std::to_string(out.dependencies.dependent.size()) +
                                 " dependent functions were removed before): solved with Babuška's perturbation, " +
                                 std::to_string(out.perturbed->iterations) + " iterations");
          return;
        } catch (const SolverError&) {
          // indefinite (Nitsche β too small): the general fallback chain below reports it
        }
      }
    }
    out.solve = solve(a, b, y, p.solver);
  };
  if (dep.treatment == DependencyTreatment::perturb && enriched) {
    if (multipliers > 0)
      throw InputError("enrichment.dependencies.treatment",
                       "\"perturb\" needs a positive semi-definite system, and Lagrange multipliers make it "
                       "indefinite: use essential.method nitsche or penalty, or treatment \"remove\"");
    out.perturbed = solve_perturbed(k, f, x, dep.perturbation);
    out.solve = out.perturbed->solve;
    if (!out.dependencies.dependent.empty()) {
      // The condition estimate of K itself would be ∞; that of the independent functions is the
      // number that tells how hard the near-dependencies make the solve.
      SparseMatrix k_kept;
      Eigen::VectorXd f_kept;
      restrict_system(k, f, out.dependencies.kept_dofs(), k_kept, f_kept);
      k = std::move(k_kept);
    }
  } else if (!out.dependencies.dependent.empty()) {
    std::vector<Index> keep = out.dependencies.kept_dofs();
    for (Index m = out.dofs; m < out.unknowns; ++m) keep.push_back(m);
    SparseMatrix k_kept;
    Eigen::VectorXd f_kept, x_kept;
    restrict_system(k, f, keep, k_kept, f_kept);
    out.removed_dofs = out.unknowns - static_cast<Index>(keep.size());
    solve_system(k_kept, f_kept, x_kept);
    x = Eigen::VectorXd::Zero(out.unknowns);
    for (std::size_t a = 0; a < keep.size(); ++a) x[keep[a]] = x_kept[static_cast<Index>(a)];
    k = std::move(k_kept);  // the condition estimate is of the system actually solved
  } else {
    solve_system(k, f, x);
  }
  out.timings.add("solve", watch.seconds());
  if (method == EssentialMethod::nitsche && out.solve.solver != "cholmod" && p.solver.kind == SolverKind::automatic)
    out.warnings.push_back("the Nitsche system is not positive definite (" + out.solve.fallback_reason +
                           "): essential.beta = " + std::to_string(out.nitsche_beta) +
                           " is below the coercivity bound of this space; raise it");
  out.coefficients = x.head(out.dofs);
  out.multipliers = x.tail(multipliers);

  if (p.condition != ConditionMode::none && multipliers == 0) {
    watch.restart();
    ConditionOptions options;
    if (p.condition == ConditionMode::dense) options.dense_limit = k.rows();
    if (p.condition == ConditionMode::lanczos) options.dense_limit = 0;
    try {
      const ConditionEstimate c = estimate_condition(k, options);
      out.condition = c.condition;
      out.condition_method = c.method;
    } catch (const NumericalError& e) {
      out.condition_method = "failed";
      out.warnings.push_back(std::string("condition estimate failed: ") + e.what());
    }
    out.timings.add("condition", watch.seconds());
  }

  watch.restart();
  const std::vector<QuadratureCell> fallback_error_cells =
      p.error_cells.empty() && p.cells.empty() ? interior_quadrature(p.smoothing_cells) : std::vector<QuadratureCell>{};
  out.errors = error_norms(space, out.coefficients,
                           !p.error_cells.empty() ? p.error_cells : (p.cells.empty() ? fallback_error_cells : p.cells),
                           exact);
  out.timings.add("post", watch.seconds());
  out.coefficient_ratio = out.errors.solution_l2 > 0 ? out.coefficients.norm() / out.errors.solution_l2 : 0.0;
  return out;
}

}  // namespace pum
