#pragma once
// Construction as a library: nodes, partition of unity, node selection, enrichment, space and
// integration rules from a typed ProblemSpec (problem/problem_spec.hpp), without JSON; and the
// dispatch of a spec to its weak form on pde.kind through the one pipeline (problem/pipeline.hpp).
// io parses files into a ProblemSpec and reports what solve_problem returns; C++ code fills in a
// ProblemSpec (its defaults are those of a problem file that states nothing) and calls the same.
#include <optional>
#include <string>
#include <vector>

#include "assembly/kept_cells.hpp"
#include "geometry/crack.hpp"
#include "post/stress_intensity.hpp"
#include "problem/pipeline.hpp"
#include "problem/problem_spec.hpp"
#include "quadrature/crack_quadrature.hpp"

namespace pum {

/// Everything built from a spec, before the solve.
/// What the support criterion (pu.support_criterion) did: the shadow lines cut (visibility), the
/// points of the rules where the PU could not be formed before any enlargement, the rounds of
/// enlargement and every enlarged node with its factor ρ_new/ρ (> 1, ≤ max_enlargement).
struct SupportCriterionReport {
  std::string criterion;  ///< DistanceCriterion::name()
  Index shadow_lines = 0;
  Index failing_points = 0;
  Index rounds = 0;
  double max_factor = 1.0;
  std::vector<std::pair<Index, double>> enlarged;  ///< (node, factor), ascending node
};

struct BuiltProblem {
  Discretisation discretisation;
  Index nodes = 0;
  Index enriched_nodes = 0;   ///< nodes carrying more than their PU function
  int enrichment_degree = 0;  ///< the largest polynomial/harmonic degree of a node (0: none)
  double setup_seconds = 0.0;
  std::vector<std::string> warnings;  ///< e.g. an enrichment whose region holds no node
  std::vector<Crack> cracks;          ///< spec.cracks placed in the domain, with their tips
  /// What cutting the domain rule by the cracks did (all 0 without cracks); pieces below the
  /// cut-fraction threshold are also named in `warnings`.
  CrackQuadratureReport crack_quadrature;
  std::optional<SupportCriterionReport> support_criterion;  ///< set with pu.support_criterion
  /// Set with enrichment.dependencies.orthonormalise on an enriched space: what the per-node SVD
  /// dropped (discretisation.space is then the orthonormalised space).
  std::optional<OrthonormalisationReport> orthonormalisation;
};

/// What a rebuild can keep when only the cracks have changed (the growth loop,
/// fracture/crack_growth.hpp): the PU — nodes, mesh, supports and their neighbour search — and the
/// integration rules before the crack cut. build_problem fills it in on the first call and uses it
/// on the next ones; the caller guarantees that nothing but spec.cracks changed in between. Not
/// used with pu.support_criterion (that PU is built from the cracks).
struct ReusableParts {
  std::shared_ptr<const PartitionOfUnity> pu;
  Index nodes = 0;
  IntegrationOptions integration;              ///< resolved, boundary breakpoints without the cracks'
  std::vector<QuadratureCell> cells, error_cells;  ///< uncut
  /// The rules are the PU's elements (independent of integration.singular_points); background
  /// cells graded towards the singular points (the tips) are made again when those move.
  bool element_rules = false;
  double setup_seconds = 0.0;                  ///< what building them cost the first time
  /// The plain cells' domain contribution over the steps (assembly/kept_cells.hpp), reset when
  /// the uncut cells are made again.
  KeptCells kept{};
};

/// Nodes, PU, space and integration rules for a spec. Integration cells left 0 (csv nodes) are
/// sized with default_integration() once the nodes are read. Throws InputError for inconsistent
/// input (e.g. fe_hats on a polygon domain) and PartitionOfUnityError where the PU cannot be built.
/// `reuse` (optional): see ReusableParts.
BuiltProblem build_problem(const ProblemSpec& spec, ReusableParts* reuse = nullptr);

/// Which stress intensity factors a solution has: K_III of an antiplane (scalar) field, or K_I, K_II
/// and J of a plane elasticity (two-component displacement) field.
enum class IntensityMode { antiplane, plane };

/// The stress intensity at one crack tip, and the exact field's value there when it has one about
/// this tip (same point to 1e-12 of the domain size): a crack_antiplane(_interior) field for
/// antiplane, a williams field with the tip's direction (to 1e-9) for plane.
struct CrackTipIntensity {
  Index crack = 0;
  CrackEnd end = CrackEnd::end;
  IntensityMode mode = IntensityMode::antiplane;
  TipIntensity intensity;                      ///< antiplane: K_III
  std::optional<double> reference;             ///< antiplane: the exact K_III
  PlaneTipIntensity plane;                     ///< plane: K_I, K_II, J
  std::optional<PlaneFactors> plane_reference; ///< plane: the exact K_I, K_II
};

struct ProblemSolution {
  BuiltProblem built;
  PipelineResult result;
  /// One entry per crack tip (crack order, start before end) when StressIntensitySpec applies.
  std::vector<CrackTipIntensity> stress_intensity{};
};

/// K_III at every tip of built.cracks from the solution (StressIntensitySpec); empty when the
/// spec has no cracks, the field is not one real component, or output.stress_intensity is off.
/// Times itself into result.timings ("stress_intensity"). Throws InputError("output.stress_intensity.radii")
/// for rings that leave Ω or reach another crack or the start of the tip's last segment.
std::vector<CrackTipIntensity> crack_tip_intensities(const ProblemSpec& spec, const BuiltProblem& built,
                                                     PipelineResult& result);

/// K_I, K_II and J at every tip of built.cracks from a two-component displacement solution
/// (result.coefficients dofs × 2) of the plane material `material` (StressIntensitySpec's radii
/// and inner_fraction; its shear_modulus is not used). Empty when the spec has no cracks or
/// output.stress_intensity is off. The caller is the PDE that has a material (pde.kind
/// "elasticity"). Times itself and throws as crack_tip_intensities; InputError("E"/"nu") for a bad
/// material, InputError("coefficients") unless the solution has 2 components.
std::vector<CrackTipIntensity> plane_crack_tip_intensities(const ProblemSpec& spec, const BuiltProblem& built,
                                                           PipelineResult& result,
                                                           const ElasticMaterial& material);

/// Builds and solves: the weak form of spec.pde.kind with the spec's data (exact, constants or
/// expressions), through run_pipeline. Throws what build_problem and run_pipeline throw.
/// `reuse` as for build_problem.
ProblemSolution solve_problem(const ProblemSpec& spec, ReusableParts* reuse = nullptr);

}  // namespace pum
