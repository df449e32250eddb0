#include "problem/pipeline.hpp"

#include <algorithm>
#include <complex>
#include <tuple>

#include "assembly/assembler.hpp"
#include "assembly/essential_conditions.hpp"
#include "assembly/kept_cells.hpp"
#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "physics/nitsche_parameter.hpp"
#include "quadrature/boundary_quadrature.hpp"
#include "solvers/cholesky_factor.hpp"
#include "solvers/condition_estimate.hpp"

namespace pum {

std::vector<QuadratureCell> Discretisation::domain_rule() const {
  return cells.empty() ? interior_quadrature(smoothing_cells) : cells;
}

namespace {

template <class Scalar>
using Matrix = SystemMatrix<Scalar>;
template <class Scalar>
using Vector = SystemVector<Scalar>;

constexpr bool is_complex(double) { return false; }
constexpr bool is_complex(std::complex<double>) { return true; }

template <class Scalar>
std::vector<Index> segments_of(const SystemData<Scalar>& data, BoundaryKind kind) {
  std::vector<Index> segments;
  for (const BoundaryData<Scalar>& c : data.conditions)
    if (c.kind == kind) segments.insert(segments.end(), c.segments.begin(), c.segments.end());
  std::sort(segments.begin(), segments.end());
  segments.erase(std::unique(segments.begin(), segments.end()), segments.end());
  return segments;
}

/// K and f restricted to the unknowns `keep` (ascending): the system without the removed functions.
template <class Scalar>
void restrict_system(const Matrix<Scalar>& k, const Vector<Scalar>& f, const std::vector<Index>& keep,
                     Matrix<Scalar>& k_kept, Vector<Scalar>& f_kept) {
  std::vector<Index> position(static_cast<std::size_t>(k.rows()), -1);
  for (std::size_t a = 0; a < keep.size(); ++a) position[static_cast<std::size_t>(keep[a])] = static_cast<Index>(a);
  std::vector<Eigen::Triplet<Scalar, Index>> triplets;
  triplets.reserve(static_cast<std::size_t>(k.nonZeros()));
  for (Index col = 0; col < k.outerSize(); ++col)
    for (typename Matrix<Scalar>::InnerIterator it(k, col); it; ++it) {
      const Index r = position[static_cast<std::size_t>(it.row())], c = position[static_cast<std::size_t>(it.col())];
      if (r >= 0 && c >= 0) triplets.emplace_back(r, c, it.value());
    }
  const Index n = static_cast<Index>(keep.size());
  k_kept.resize(n, n);
  k_kept.setFromTriplets(triplets.begin(), triplets.end());
  f_kept.resize(n);
  for (Index a = 0; a < n; ++a) f_kept[a] = f[keep[static_cast<std::size_t>(a)]];
}

template <class Scalar>
std::vector<const Integrand<Scalar>*> pointers(const Terms<Scalar>& terms) {
  std::vector<const Integrand<Scalar>*> p;
  for (const auto& t : terms) p.push_back(t.get());
  return p;
}

struct Assembled {
  MultiplierSpace multipliers;
  /// The Gram matrix of the space over the domain cells, when the dependency check can use it
  /// (gram_screen_applies); else empty.
  SparseMatrix gram;
};

/// Stage 1: the domain, Neumann and weak Dirichlet terms, and the multiplier blocks.
template <class Scalar>
Assembled assemble(const Discretisation& d, const WeakForm<Scalar>& form, const SystemData<Scalar>& data,
                   const PipelineOptions& o, bool stiffness_screen, PipelineResult& out, Matrix<Scalar>& k,
                   Vector<Scalar>& f) {
  const ApproximationSpace& space = *d.space;
  const int C = form.components();
  const EssentialMethod method = o.essential.method;
  Assembled a;
  std::vector<Index> dirichlet_segments = segments_of(data, BoundaryKind::dirichlet);
  // Each boundary point takes the data of the condition that owns its segment.
  std::vector<const BoundaryData<Scalar>*> owner(d.domain.segments().size(), nullptr);
  for (const BoundaryData<Scalar>& c : data.conditions)
    if (c.kind == BoundaryKind::dirichlet)
      for (Index s : c.segments) owner[static_cast<std::size_t>(s)] = &c;
  // A component without a datum is free on its part (elastic rollers): no multipliers there.
  const ConstrainedComponent constrained = [&owner](int comp, Index segment) {
    return static_cast<bool>(owner[static_cast<std::size_t>(segment)]->value[static_cast<std::size_t>(comp)]);
  };
  std::vector<BoundaryQuadraturePoint> lagrange_points;
  if (method == EssentialMethod::lagrange && !dirichlet_segments.empty()) {
    double mean_scale = 0.0;
    for (Index i = 0; i < space.node_count(); ++i) mean_scale += space.node_scale(i);
    mean_scale /= double(space.node_count());
    lagrange_points = boundary_quadrature(d.domain, dirichlet_segments, d.boundary_integration);
    a.multipliers = multiplier_space(space, d.domain, dirichlet_segments,
                                     multiplier_pieces(d.domain, dirichlet_segments, mean_scale), C, lagrange_points,
                                     constrained);
  }
  Stopwatch watch;
  Assembler<Scalar> assembler(space, C, a.multipliers.count);
  const Terms<Scalar> gradient = form.gradient_terms();
  const Terms<Scalar> value = form.value_terms(data.source);
  // The default Nitsche γ needs the gradient terms' matrix alone (physics/nitsche_parameter.hpp):
  // taken between the two passes, or after the one pass when the value terms add no matrix
  // (Poisson, elasticity: loads only), so only Helmholtz and reaction pay a second pass.
  const bool estimate = method == EssentialMethod::nitsche && !(o.essential.nitsche_beta > 0.0) &&
                        !dirichlet_segments.empty();
  const bool value_matrix = std::any_of(value.begin(), value.end(), [](const auto& t) { return t->has_matrix(); });
  // (The snapshot's conversion of the triplets is the assembly's own work, done earlier: it stays
  // in "assembly"; "nitsche_beta" times the estimate.)
  const Matrix<Scalar>* stiffness = nullptr;  // the assembler's, until the boundary terms are flushed into it
  const auto snapshot = [&] { stiffness = &assembler.matrix(); };
  // The dependency check's Gram matrix from the first pass over the cells' evaluations (not for
  // the stiffness screen, which reads the solve's factor instead).
  const bool gram = !stiffness_screen && d.smoothing_cells.empty() &&
                    gram_screen_applies(space, d.cells, o.dependencies.options);
  assembler.collect_gram(gram);
  if (d.smoothing_cells.empty()) {
    std::vector<const Integrand<Scalar>*> all = pointers(gradient);
    if (estimate && value_matrix) {
      assembler.integrate(d.cells, all);
      assembler.collect_gram(false);
      snapshot();
      assembler.integrate(d.cells, pointers(value));
    } else {
      for (const auto& t : value) all.push_back(t.get());
      // The kept blocks hold their part of the Gram matrix too (assembly/kept_cells.hpp).
      if constexpr (std::is_same_v<Scalar, double>) {
        if (d.kept_cells) integrate_with_kept_cells(assembler, *d.kept_cells, d.cells, all);
        else assembler.integrate(d.cells, all);
      } else {
        assembler.integrate(d.cells, all);
      }
      assembler.collect_gram(false);
      if (estimate) snapshot();
    }
  } else {
    assembler.integrate_smoothed(d.smoothing_cells, pointers(gradient));
    if (estimate) snapshot();
    assembler.integrate(interior_quadrature(d.smoothing_cells), pointers(value));
  }
  // Each Dirichlet condition's boundary rule, and the Nitsche parameter from them.
  std::vector<std::vector<BoundaryQuadraturePoint>> dirichlet_rule(data.conditions.size());
  NitscheParameter nitsche{o.essential.nitsche_beta, nullptr};
  double estimate_seconds = 0.0;
  if (method == EssentialMethod::nitsche) {
    std::vector<NitscheBoundaryPart> parts;
    for (std::size_t k = 0; k < data.conditions.size(); ++k) {
      const BoundaryData<Scalar>& c = data.conditions[k];
      if (c.kind != BoundaryKind::dirichlet || c.segments.empty()) continue;
      dirichlet_rule[k] = boundary_quadrature(d.domain, c.segments, d.boundary_integration);
      if (const double inset = space.pu().boundary_flux_inset(); inset > 0.0)
        for (BoundaryQuadraturePoint& q : dirichlet_rule[k]) q.x -= inset * q.normal;
      parts.push_back({&dirichlet_rule[k], form.nitsche_flux(c.value)});
    }
    if (estimate) {
      Stopwatch w;
      out.nitsche_estimate = estimate_nitsche_parameter(space, C, *stiffness, parts, form.essential_scale());
      nitsche.node_gamma = out.nitsche_estimate->node_gamma;
      stiffness = nullptr;
      estimate_seconds = w.seconds();
    }
  }
  // Boundary parts in the order given; each condition's own data.
  for (const BoundaryData<Scalar>& c : data.conditions) {
    if (c.kind == BoundaryKind::neumann && !c.faces.empty())
      assembler.integrate(c.faces, pointers(form.neumann_terms(c.value)));
    if (c.segments.empty()) continue;
    if (c.kind == BoundaryKind::neumann) {
      // With SCNI, on the smoothing cells' own edge points (see boundary_points()).
      assembler.integrate(d.smoothing_cells.empty() ? boundary_quadrature(d.domain, c.segments, d.boundary_integration)
                                                    : boundary_points(d.smoothing_cells, d.domain, c.segments),
                          pointers(form.neumann_terms(c.value)));
    } else if (c.kind == BoundaryKind::impedance) {
      // A mass term on the boundary: the boundary rule in either integration scheme.
      assembler.integrate(boundary_quadrature(d.domain, c.segments, d.boundary_integration),
                          pointers(form.impedance_terms(c.value)));
    } else if (method == EssentialMethod::nitsche) {
      out.nitsche_beta = o.essential.nitsche_beta;
      assembler.integrate(dirichlet_rule[static_cast<std::size_t>(&c - data.conditions.data())],
                          pointers(form.nitsche_terms(space, c.value, nitsche)));
    } else if (method == EssentialMethod::penalty) {
      assembler.integrate(boundary_quadrature(d.domain, c.segments, d.boundary_integration),
                          pointers(form.penalty_terms(space, c.value, o.essential.penalty)));
    }
  }
  if (method == EssentialMethod::lagrange && a.multipliers.count > 0) {
    const auto g = [&owner](int comp, const BoundaryQuadraturePoint& q) {
      return owner[static_cast<std::size_t>(q.segment)]->value[static_cast<std::size_t>(comp)](q.x, q.normal);
    };
    add_lagrange_multipliers<Scalar>(assembler, d.domain, a.multipliers, g, lagrange_points);
  }
  k = assembler.take_matrix();
  f = assembler.rhs();
  a.gram = assembler.take_gram();
  out.quadrature_points = assembler.points();
  double evaluation = assembler.evaluation_seconds();
  if constexpr (std::is_same_v<Scalar, double>)
    if (d.kept_cells) evaluation += d.kept_cells->evaluation_seconds;
  out.timings.add("pu_eval", evaluation);
  out.timings.add("assembly", watch.seconds() - evaluation - estimate_seconds);
  if (estimate) out.timings.add("nitsche_beta", estimate_seconds);
  return a;
}

/// Stage 2 (direct imposition only): u_i = g(x_i) at the nodes on the Dirichlet segments.
template <class Scalar>
void impose_direct(const Discretisation& d, const SystemData<Scalar>& data, int C, PipelineResult& out,
                   Matrix<Scalar>& k, Vector<Scalar>& f) {
  const ApproximationSpace& space = *d.space;
  std::vector<Index> dofs;
  std::vector<Scalar> values;
  // Per (component, node): a component without a datum is free on its part (elastic rollers), so
  // a corner node between a roller fixing x and one fixing y gets both.
  std::vector<char> done(static_cast<std::size_t>(C * space.node_count()), 0);
  // Later conditions override earlier ones on shared nodes (the parser made the segments disjoint,
  // but a corner node lies on two).
  for (auto c = data.conditions.rbegin(); c != data.conditions.rend(); ++c) {
    if (c->kind != BoundaryKind::dirichlet || c->segments.empty()) continue;
    for (Index node : nodes_on_segments(space.pu(), d.domain, c->segments)) {
      for (int comp = 0; comp < C; ++comp) {
        if (!c->value[static_cast<std::size_t>(comp)]) continue;
        const Index dof = comp * space.dof_count() + node;
        if (done[static_cast<std::size_t>(dof)]) continue;
        done[static_cast<std::size_t>(dof)] = 1;
        dofs.push_back(dof);
        values.push_back(c->value[static_cast<std::size_t>(comp)](space.pu().node(node), Vec2::Zero()));
      }
    }
  }
  Vector<Scalar> v(static_cast<Index>(values.size()));
  for (std::size_t a = 0; a < values.size(); ++a) v[static_cast<Index>(a)] = values[a];
  impose_nodal_values(k, f, dofs, v);
  out.constrained_dofs = static_cast<Index>(dofs.size());
}

/// The unknowns kept when `dependent` space DOFs are removed: each component's kept DOFs, then
/// the multipliers.
std::vector<Index> kept_unknowns(const DependencyReport& report, Index dofs, int C, Index unknowns) {
  std::vector<Index> keep;
  const std::vector<Index> kept = report.kept_dofs();
  for (int c = 0; c < C; ++c)
    for (Index d : kept) keep.push_back(c * dofs + d);
  for (Index m = C * dofs; m < unknowns; ++m) keep.push_back(m);
  return keep;
}

/// Stage 4: the solve, by matrix class. SPD systems of enriched spaces that CHOLMOD rejects are
/// solved as the semi-definite systems they are, by Babuška's perturbation (below).
/// A real system solved by CHOLMOD leaves its factor in `factor` (for the condition stage).
template <class Scalar>
void solve_stage(const Matrix<Scalar>& a, const Vector<Scalar>& b, Vector<Scalar>& x, MatrixClass cls,
                 bool enriched, const PipelineOptions& o, PipelineResult& out, CholeskyFactor& factor,
                 LuFactor& lu) {
  if constexpr (std::is_same_v<Scalar, double>) {
    // An enriched space keeps near-dependencies below the detector's tolerance (at high p the
    // smallest genuine residuals and the round-off of exact ones overlap), so a symmetric system
    // that CHOLMOD rejects is solved as the semi-definite system it is, by Babuška's perturbation,
    // rather than by UMFPACK/SPQR, whose pivot thresholds then drop genuine columns.
    if (enriched && cls == MatrixClass::spd && o.solver.kind == SolverKind::automatic) {
      SolverOptions cholmod = o.solver;
      cholmod.kind = SolverKind::cholmod;
      try {
        out.solve = solve(a, b, x, cholmod, factor);
        return;
      } catch (const SolverError& e) {
        try {
          out.perturbed = solve_perturbed(a, b, x, o.dependencies.perturbation);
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
  }
  if constexpr (std::is_same_v<Scalar, double>)
    out.solve = solve_system(a, b, x, cls, o.solver, factor, lu);
  else
    out.solve = solve_system(a, b, x, cls, o.solver, lu);
}

/// The exact check asked for: screen "auto", true or false (DependencyHandling::stiffness_screen
/// off, or DependencyOptions::screen set), or method "exact".
bool exact_check_requested(const DependencyHandling& dep) {
  return !dep.stiffness_screen || dep.options.screen || dep.options.method == DependencyMethod::exact;
}

/// A real SPD system solved by the automatic chain without multipliers: where the stiffness
/// screen can read CHOLMOD's factor and the perturbation can stand in for the removal.
template <class Scalar>
bool automatic_spd(const PipelineOptions& o, MatrixClass cls) {
  return std::is_same_v<Scalar, double> && cls == MatrixClass::spd && o.essential.method != EssentialMethod::lagrange &&
         o.solver.kind == SolverKind::automatic;
}

/// The treatment "auto" (the default) stands for: "perturb" where the space has at least
/// auto_perturb_functions functions and shows dependencies that only the exact check's QR would
/// find (no closed form, and no screen may pass: linear_dependency.hpp, cases (a) and (c)), no
/// exact check is asked for and the system allows it (automatic_spd); "remove" elsewhere. There,
/// the removal costs a dense QR of the evaluation matrix (Sibson × P10 on 5 × 5 nodes: 2.4 s
/// against a 0.03 s solve, docs/benchmarks.md), while Babuška's perturbation solves the
/// semi-definite system without knowing the dependent set, as accurately (p_enrichment.json,
/// docs/results-enrichment.md). Below 1,000 functions (issue 15's target starts at 10³ DOFs) the
/// removal is kept: it costs well under a second there (Sibson × P6, 700 functions: 0.4 s) and
/// gives the condition estimate of the independent functions, which a perturbed solve of the
/// singular K cannot (κ null).
/// `defaults`: enriched, a global check on, no exact check asked for; `closed_form`, `may_pass`:
/// closed_form_applies and screen_may_pass of the space.
constexpr Index auto_perturb_functions = 1000;
DependencyTreatment resolved_treatment(DependencyTreatment asked, bool defaults, bool spd, Index functions,
                                       bool closed_form, bool may_pass) {
  if (asked != DependencyTreatment::automatic) return asked;
  return defaults && spd && functions >= auto_perturb_functions && !closed_form && !may_pass
             ? DependencyTreatment::perturb
             : DependencyTreatment::remove;
}

/// Stage 3 by the stiffness screen, with the first solve: CHOLMOD on K. When it accepts K and every
/// relative pivot L_jj² / K_pp (the squared relative residual of the function eliminated j-th
/// against those before it, in the energy inner product: CholeskyFactor::smallest_relative_pivot)
/// is at least screen_margin · tolerance², x solves K x = f and no check runs (screen
/// "stiffness"). Otherwise the exact check follows (without the Gram matrix, which was not
/// summed); true when it finds nothing and CHOLMOD's solve was accepted (x stands), false when
/// the caller must solve (the dependent functions removed). The criterion reads K, not the
/// L2 Gram matrix, and one elimination order: a heuristic for the L2 check of
/// linear_dependency.hpp, not its certificate (the exact check is DependencyOptions::screen set).
bool stiffness_screen(const Discretisation& d, const std::vector<QuadratureCell>& rule, const SparseMatrix& k,
                      const Eigen::VectorXd& f, Eigen::VectorXd& x, const PipelineOptions& o, PipelineResult& out,
                      CholeskyFactor& factor) {
  const DependencyOptions& options = o.dependencies.options;
  DependencyReport::StiffnessScreen screen;
  screen.floor = options.screen_margin * options.tolerance * options.tolerance;
  SolverOptions cholmod = o.solver;
  cholmod.kind = SolverKind::cholmod;
  bool solved = false;
  try {
    out.solve = solve(k, f, x, cholmod, factor);
    solved = true;
  } catch (const SolverError& e) {
    screen.reason = "CHOLMOD: " + e.reason;
  }
  Stopwatch scan;
  Index column = -1;
  std::tie(screen.smallest_pivot, column) = factor.smallest_relative_pivot(k);
  out.timings.add("dependencies", scan.seconds());
  if (column >= 0) {
    screen.component = static_cast<int>(column / out.dofs);
    screen.dof = column % out.dofs;
  }
  screen.passed = solved && screen.smallest_pivot >= screen.floor;
  if (solved && !screen.passed) screen.reason = "relative pivot below the floor";
  if (screen.passed) {
    out.dependencies = DependencyReport{};
    out.dependencies.functions = out.dofs;
    out.dependencies.tolerance = options.tolerance;
    out.dependencies.screen = ScreenOutcome::stiffness;
    out.dependencies.stiffness = screen;
    return true;
  }
  Stopwatch watch;
  out.dependencies = detect_linear_dependencies(*d.space, rule, options);
  out.dependencies.stiffness = screen;
  out.timings.add("dependencies", watch.seconds());
  if (solved && out.dependencies.dependent.empty()) return true;
  factor = CholeskyFactor();
  out.solve = SolveReport{};
  return false;
}

/// Stage 5: κ of the system actually solved, by its class.
/// `factor`: the solver's CHOLMOD factor of k, or empty; reused for λ_min (cholesky_factor.hpp).
template <class Scalar>
void condition_stage(const Matrix<Scalar>& k, MatrixClass cls, const PipelineOptions& o, PipelineResult& out,
                     const CholeskyFactor& factor, const LuFactor& lu) {
  if (o.condition == ConditionMode::none || out.multipliers > 0) return;
  Stopwatch watch;
  ConditionOptions options;
  // A dense SVD (the systems that are not SPD) costs ~30 s at 2000 unknowns and 0.6 s at 500
  // (complex), the LU 1-norm estimate 0.02 s; the dense symmetric eigensolver 2.6 s at 1,800
  // (issue 15: diagnostics must not cost more than the solve), Lanczos with CHOLMOD about 0.07 s
  // at 7,000: dense only for small systems, where it costs ~0.05 s.
  options.dense_limit = cls == MatrixClass::spd ? 500 : 200;
  // A dense κ holds several n × n copies of S: beyond 10⁴ unknowns (0.8 GB a copy, and hours of
  // O(n³)) "dense" falls back to the sparse estimate, with a warning, rather than exhaust memory.
  constexpr Index dense_memory_limit = 10'000;
  if (o.condition == ConditionMode::dense) {
    options.dense_limit = std::min<Index>(k.rows(), dense_memory_limit);
    if (k.rows() > dense_memory_limit)
      out.warnings.push_back("output.condition \"dense\" at " + std::to_string(k.rows()) +
                             " unknowns would need " + std::to_string(k.rows() * k.rows() * 8 / 1'000'000'000) +
                             " GB per dense copy of the matrix: estimated with the sparse method instead "
                             "(dense up to " + std::to_string(dense_memory_limit) + " unknowns)");
  }
  if (o.condition == ConditionMode::lanczos) options.dense_limit = 0;
  // κ is a diagnostic: two digits are what is reported and compared. Lanczos to the Ritz bound
  // of condition_report_tolerance (5e-3 θ, not the 1e-9 of ConditionOptions) puts κ within 1 %
  // below the true value (condition_estimate.hpp) and stops the plain λ_max run early enough to
  // skip the shift-invert factorisation on the systems measured (issue 15: κ at 10⁴–10⁵ DOFs
  // cost 1.6–3× the solve; 1e-3 still missed it on the 160² crack cut-off case, bound 2.1e-3
  // after the 60 plain steps: docs/benchmarks.md, "The condition estimate's cost").
  options.lanczos_tolerance = condition_report_tolerance;
  try {
    ConditionEstimate c;
    if constexpr (std::is_same_v<Scalar, double>)
      c = estimate_condition(k, cls, options, factor, lu);
    else
      c = estimate_condition(k, cls, options, lu);
    out.condition = c.condition;
    out.condition_method = c.method;
  } catch (const NumericalError& e) {
    out.condition_method = "failed";
    out.warnings.push_back(std::string("condition estimate failed: ") + e.what());
  }
  out.timings.add("condition", watch.seconds());
}

}  // namespace

template <class Scalar>
PipelineResult run_pipeline(const Discretisation& d, const WeakForm<Scalar>& form, const SystemData<Scalar>& data,
                            const PipelineOptions& o) {
  if (!d.space) throw InputError("pu", "no approximation space");
  const ApproximationSpace& space = *d.space;
  const int C = form.components();
  const EssentialMethod method = o.essential.method;
  if (static_cast<int>(data.source.size()) != C)
    throw InputError("source", "expected one source per component (" + std::to_string(C) + ")");
  for (const BoundaryData<Scalar>& c : data.conditions)
    if (static_cast<int>(c.value.size()) != C)
      throw InputError("boundary", "expected one boundary datum per component (" + std::to_string(C) + ")");
  const bool has_dirichlet = !segments_of(data, BoundaryKind::dirichlet).empty();
  if (method == EssentialMethod::direct && has_dirichlet && (!space.pu().is_interpolating() || !space.is_plain_pu()))
    throw InputError("essential.method",
                     "direct imposition needs an interpolating PU without enrichment (Kronecker delta); " +
                         space.pu().name() + " is not: use nitsche, penalty or lagrange");

  PipelineResult out;
  out.weak_form = form.name();
  out.components = C;
  out.parts = is_complex(Scalar{}) ? 2 : C;
  out.threads = thread_count();
  out.matrix_class = form.matrix_class(method);
  out.dofs = space.dof_count();

  Matrix<Scalar> k;
  Vector<Scalar> f;
  const bool enriched = !space.is_plain_pu();
  const std::vector<QuadratureCell> check_rule = enriched ? d.domain_rule() : std::vector<QuadratureCell>{};
  const DependencyHandling& dep = o.dependencies;
  // What the defaults need to know of the space, decided once (each test walks every node, case
  // (c) evaluates a corner patch): whether the closed form applies, and whether a screen may pass.
  const bool defaults = enriched && dep.options.global && !exact_check_requested(dep);
  const bool closed_form = defaults && closed_form_applies(space, check_rule, dep.options);
  const bool may_pass = defaults && !closed_form && screen_may_pass(space, check_rule, dep.options);
  const bool spd = automatic_spd<Scalar>(o, out.matrix_class);
  DependencyTreatment treatment = resolved_treatment(dep.treatment, defaults, spd, out.dofs, closed_form, may_pass);
  // The dependency check is left to the solve's Cholesky factor (the stiffness screen) where a
  // screen may pass and the system is removed from, not perturbed.
  const bool by_stiffness = may_pass && spd && treatment == DependencyTreatment::remove;
  const Assembled assembled = assemble(d, form, data, o, by_stiffness, out, k, f);
  out.multipliers = assembled.multipliers.count;
  out.multipliers_dropped = assembled.multipliers.dropped;
  out.unknowns = C * out.dofs + out.multipliers;
  if (method == EssentialMethod::direct && has_dirichlet) impose_direct(d, data, C, out, k, f);
  out.nonzeros = k.nonZeros();

  // Stage 3: dependencies of an enriched space (the same functions in every component).
  const auto detect = [&] {
    Stopwatch watch;
    out.dependencies = detect_linear_dependencies(space, check_rule, dep.options,
                                                  assembled.gram.rows() > 0 ? &assembled.gram : nullptr);
    out.timings.add("dependencies", watch.seconds());
  };
  // The stiffness screen decides with the solve below. "perturb" needs no dependent set: with the
  // stiffness screen on (the default) it is looked for only where the closed form gives it (for
  // the condition estimate of the independent functions), not by the Gram screen or a QR.
  if (enriched && (dep.options.local || dep.options.global) && !by_stiffness) {
    if (!exact_check_requested(dep) && treatment == DependencyTreatment::perturb && !closed_form) {
      out.dependencies.functions = out.dofs;
      out.dependencies.tolerance = dep.options.tolerance;
      out.dependencies.screen = ScreenOutcome::perturbed;
    } else {
      detect();
    }
  }

  const double checked_before = out.timings.get("dependencies");
  Stopwatch watch;
  Vector<Scalar> x;
  CholeskyFactor factor;  // of the system solved, when CHOLMOD factorised it (cholesky_factor.hpp)
  LuFactor lu;            // of the system solved, when UMFPACK factorised an LU-class one
  bool solved = false;
  if constexpr (std::is_same_v<Scalar, double>)
    if (by_stiffness) solved = stiffness_screen(d, check_rule, k, f, x, o, out, factor);
  if (!solved && treatment == DependencyTreatment::perturb && enriched) {
    if constexpr (!std::is_same_v<Scalar, double>) {
      throw InputError("enrichment.dependencies.treatment",
                       "\"perturb\" needs a real positive semi-definite system; " + form.name() +
                           " is complex: use treatment \"remove\"");
    } else {
      if (out.multipliers > 0 || out.matrix_class != MatrixClass::spd)
        throw InputError("enrichment.dependencies.treatment",
                         "\"perturb\" needs a positive semi-definite system, and Lagrange multipliers make it "
                         "indefinite: use essential.method nitsche or penalty, or treatment \"remove\"");
      try {
        out.perturbed = solve_perturbed(k, f, x, dep.perturbation);
        out.solve = out.perturbed->solve;
      } catch (const SolverError& e) {
        if (dep.treatment != DependencyTreatment::automatic) throw;
        // "auto" chose the perturbation: its failure leaves the removal.
        out.warnings.push_back("treatment \"auto\": the perturbed solve failed (" + e.reason +
                               "): the dependent functions were looked for and removed instead");
        treatment = DependencyTreatment::remove;
        detect();
      }
      if (treatment == DependencyTreatment::perturb && !out.dependencies.dependent.empty()) {
        // The condition estimate of K itself would be ∞; that of the independent functions is the
        // number that tells how hard the near-dependencies make the solve.
        Matrix<Scalar> k_kept;
        Vector<Scalar> f_kept;
        restrict_system(k, f, kept_unknowns(out.dependencies, out.dofs, C, out.unknowns), k_kept, f_kept);
        k = std::move(k_kept);
      }
    }
  }
  if (solved || (treatment == DependencyTreatment::perturb && enriched)) {
    // the stiffness screen's CHOLMOD solve, or the perturbed one, stands
  } else if (!out.dependencies.dependent.empty()) {
    const std::vector<Index> keep = kept_unknowns(out.dependencies, out.dofs, C, out.unknowns);
    Matrix<Scalar> k_kept;
    Vector<Scalar> f_kept, x_kept;
    restrict_system(k, f, keep, k_kept, f_kept);
    out.removed_dofs = out.unknowns - static_cast<Index>(keep.size());
    solve_stage(k_kept, f_kept, x_kept, out.matrix_class, enriched, o, out, factor, lu);
    x = Vector<Scalar>::Zero(out.unknowns);
    for (std::size_t a = 0; a < keep.size(); ++a) x[keep[a]] = x_kept[static_cast<Index>(a)];
    k = std::move(k_kept);  // the condition estimate is of the system actually solved
  } else {
    solve_stage(k, f, x, out.matrix_class, enriched, o, out, factor, lu);
  }
  // A check run with the solve (the stiffness screen, and the exact check after it or after a
  // failed perturbation under "auto") is timed as "dependencies".
  out.timings.add("solve", watch.seconds() - (out.timings.get("dependencies") - checked_before));
  // With the estimated β the form is coercive patch by patch: a factorisation that then fails as
  // numerically singular (rcond at round-off) has nearly dependent functions (nodes closer than
  // the supports resolve), which a larger β would not cure.
  const bool singular = out.nitsche_estimate && out.solve.fallback_reason.find("numerically singular") != std::string::npos;
  if (method == EssentialMethod::nitsche && out.matrix_class == MatrixClass::spd && out.solve.solver != "cholmod" &&
      o.solver.kind == SolverKind::automatic && singular)
    out.warnings.push_back("the system is numerically singular (" + out.solve.fallback_reason +
                           "): nearly dependent shape functions (nodes closer than the supports resolve?), not "
                           "the Nitsche β, which is estimated coercive per boundary patch");
  else if (method == EssentialMethod::nitsche && out.matrix_class == MatrixClass::spd && out.solve.solver != "cholmod" &&
      o.solver.kind == SolverKind::automatic)
    out.warnings.push_back("the Nitsche system is not positive definite (" + out.solve.fallback_reason + "): " +
                           (out.nitsche_estimate ? "the patch estimate of β (" +
                                                       std::to_string(out.nitsche_estimate->beta_min) + " to " +
                                                       std::to_string(out.nitsche_estimate->beta_max) + ")"
                                                 : "essential.beta = " + std::to_string(out.nitsche_beta)) +
                           " is below the coercivity bound of this space; raise essential.beta");
  out.coefficients.resize(out.dofs, out.parts);
  for (int c = 0; c < C; ++c) {
    const auto block = x.segment(c * out.dofs, out.dofs);
    if constexpr (std::is_same_v<Scalar, double>) {
      out.coefficients.col(c) = block;
    } else {
      out.coefficients.col(0) = block.real();
      out.coefficients.col(1) = block.imag();
    }
  }

  condition_stage(k, out.matrix_class, o, out, factor, lu);
  factor = CholeskyFactor();  // free L (and the LU factors) before the post stage
  lu = LuFactor();

  // Stage 6: post.
  watch.restart();
  const std::vector<QuadratureCell> rule = d.error_cells.empty() ? d.domain_rule() : d.error_cells;
  const ErrorNorms norms = error_norms(space, out.coefficients, rule, o.exact, form.energy_weights());
  out.solution_l2 = norms.solution_l2;
  if (!o.exact.empty()) out.errors = norms;
  out.exact = o.exact;
  out.timings.add("post", watch.seconds());
  // RMS coefficient over RMS solution, (‖c‖/√N) / (‖u_h‖_L2/√|Ω|): 1 for the constant on a
  // plain PU whatever the domain's size and the number of nodes, so that its growth measures
  // cancellation among the basis functions, not h or the units.
  double measure = 0.0;
  for (const QuadratureCell& cell : rule)
    for (const QuadraturePoint& q : cell.points) measure += q.weight;
  const double entries = static_cast<double>(std::max<Index>(1, out.coefficients.size()));
  out.coefficient_ratio = out.solution_l2 > 0 && measure > 0
                              ? (out.coefficients.norm() / std::sqrt(entries)) / (out.solution_l2 / std::sqrt(measure))
                              : 0.0;
  return out;
}

template PipelineResult run_pipeline<double>(const Discretisation&, const WeakForm<double>&, const SystemData<double>&,
                                             const PipelineOptions&);
template PipelineResult run_pipeline<std::complex<double>>(const Discretisation&, const WeakForm<std::complex<double>>&,
                                                           const SystemData<std::complex<double>>&,
                                                           const PipelineOptions&);

}  // namespace pum
