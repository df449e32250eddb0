#pragma once
// The crack-growth loop (issue 14): solve → K_I, K_II per tip (post/stress_intensity.hpp, the
// interaction integral) → direction and K_eq (fracture/growth_criteria.hpp) → extend each tip's
// polyline by its increment → rebuild → next step. Quasi-static growth extends every tip whose
// K_eq exceeds the threshold (0 by default) by Δa;
// fatigue (Paris' law) extends the fastest tip by Δa and the others by Δa·(da/dN)/(da/dN)_max,
// and counts the cycles between configurations by the trapezoidal rule in a:
//   ΔN = Δa_lead · ½ (1/(da/dN)_lead,before + 1/(da/dN)_lead,after),
// second-order accurate in Δa (forward Euler would leave an O(Δa) error in N(a)).
//
// The path. The explicit step (StepRule::explicit_step) takes each segment in the criterion's
// direction at the tip where it starts, D_n = φ_n + θ_n (φ_n the tip's direction): forward Euler
// along the path, first order in Δa. StepRule::predictor_corrector is Heun's method (the explicit
// trapezoidal rule) on the same direction field: predict the segment along D_n, solve the trial
// configuration, take the direction at the trial tip D* = φ* + θ*, and lay the segment along the
// mean ½(D_n + D*), i.e. the kink θ_n + ½·(D* − D_n); with corrector_iterations > 1 the corrected
// segment is the next trial (a fixed point of the implicit trapezoidal rule). Second order for a
// smooth path (tests/fracture/test_crack_growth.cpp: the field ψ = κx, path y = −ln cos(κx)/κ).
// The step from the initial crack (step 0) is the plain kink θ_c: there the trial tip's θ* is the
// kinked crack's next kink (the √s·T term of K*(s) after a kink, docs/results-growth.md), not the
// turn of a smooth path, and averaging it in would move the first kink off θ_c; one explicit step
// leaves a local error O(Δa·θ*) = O(Δa²) on a smooth path, the order of Heun's global error
// (on the test's smooth path it sets the constant: 10× Heun's own error).
//
// The loop is physics-neutral above the problem module: any PU and enrichment the elasticity
// problem accepts; the mesh and the refinement near the path are the problem's (a band fine
// along the expected path, docs/results-growth.md). A step that cannot be taken is a typed stop,
// not an error: the new segment leaves the domain or meets another crack (or its own).
#include <functional>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "fracture/growth_criteria.hpp"
#include "problem/build_problem.hpp"

namespace pum {

/// How a segment's direction is chosen (file comment): the criterion at the old tip, or Heun's
/// predictor–corrector with one or more trial solves per step.
enum class StepRule { explicit_step, predictor_corrector };

/// The growth section of a problem (typed; io parses the "growth" JSON).
struct GrowthSpec {
  DirectionCriterion criterion = DirectionCriterion::max_hoop_stress;
  double da = 0.0;                  ///< increment of the (fastest) tip, length units, > 0
  std::optional<ParisLaw> paris;    ///< fatigue: cycles by Paris' law with ΔK = K_eq (R = 0)
  Index max_steps = 10;             ///< growth increments (the last configuration is solved too)
  /// Stop when a crack's length (polyline arc length) reaches this; the last increment is cut
  /// to land on it. ∞: no limit.
  double max_length = std::numeric_limits<double>::infinity();
  double k_threshold = 0.0;         ///< stop when every tip's K_eq is below (0: never)
  std::vector<Vec2> reference_path; ///< drawn in path.png only (empty: none)
  /// A kink |θ| below this (radians) moves the tip along the rotated direction without a new
  /// vertex: the tip segment stays long, and the interaction-integral rings, which must see the
  /// straight tip segment only (problem/build_problem.hpp), stay as large as before. Default
  /// 0.05°: a mode-I crack on an unstructured mesh kinks by ~0.01° from the mesh's asymmetry.
  double straight_angle = 0.05 * 3.14159265358979323846 / 180.0;
  /// Keep the PU (nodes, mesh, neighbour search) and the uncut rules from step to step
  /// (ReusableParts, problem/build_problem.hpp); false rebuilds everything (to measure the gain).
  bool reuse = true;
  /// local_symmetry: solves per step after the hoop-stress guess, each turning every new tip
  /// segment about its old tip by −2·K_II/K_I measured at the new tip (the hoop-stress angle for
  /// small K_II/K_I), so that K_II → 0 there.
  Index symmetry_iterations = 2;
  StepRule step_rule = StepRule::explicit_step;
  /// predictor_corrector: trial solves per step from step 1 on (1: Heun; more: iterated towards
  /// the implicit trapezoidal rule). Not with local_symmetry (io rejects it).
  Index corrector_iterations = 1;
};

enum class GrowthStop {
  steps,            ///< max_steps increments done
  length,           ///< a crack reached max_length
  below_threshold,  ///< every K_eq < k_threshold
  left_domain,      ///< the next segment of a tip would leave Ω (or touch ∂Ω)
  crossed_crack,    ///< the next segment of a tip would meet another crack (or its own)
};
std::string_view growth_stop_name(GrowthStop stop);

/// One tip at one step, as a row of path.csv.
struct GrowthTipRecord {
  Index step = 0;
  Index crack = 0;
  CrackEnd end = CrackEnd::end;
  Vec2 point{0.0, 0.0};
  double length = 0.0;  ///< the crack's polyline length a
  double k_i = 0.0, k_ii = 0.0;
  double theta = 0.0;   ///< kink angle of the next increment (radians, tip frame)
  double k_eq = 0.0;
  double increment = 0.0;  ///< Δa of the next increment (0 at the last step)
  double cycles = 0.0;     ///< N at this configuration (0 without Paris' law)
  Index dofs = 0;
  double seconds = 0.0;    ///< wall time of the step (build, solve, K)
};

/// What the loop carries from one configuration to the next (and what a restart needs).
struct GrowthState {
  Index step = 0;
  std::vector<std::vector<Vec2>> cracks;  ///< the polylines of ProblemSpec::cracks
  double cycles = 0.0;                    ///< N at the previous configuration
  /// Paris only: the lead tip's increment into this configuration and its rate before it
  /// (index into the tips, crack order, start before end); lead < 0 at the first configuration.
  Index lead = -1;
  double lead_increment = 0.0;
  double lead_rate = 0.0;
};

/// One step's report: the records of its tips, the solution of the configuration, its cost per
/// stage (setup = build_problem; pu_eval, assembly, solve, … of the pipeline; stress_intensity)
/// summed over the step's `solves` (the configuration's, and with local symmetry the inner solves
/// of the turned segments, with the predictor–corrector the trial solves), and the state of the
/// next configuration (unset when the loop stops after this step).
struct GrowthStepReport {
  std::vector<GrowthTipRecord> tips;
  const ProblemSolution* solution = nullptr;
  const ProblemSpec* spec = nullptr;
  StageTimings timings;
  Index solves = 1;
  std::optional<GrowthState> next;
  std::optional<GrowthStop> stop;
};

struct GrowthOutcome {
  GrowthStop stop = GrowthStop::steps;
  Index steps = 0;      ///< configurations solved in this call
  GrowthState last;     ///< the state of the last configuration solved
};

/// How a configuration is solved; empty: solve_problem, with ReusableParts kept over the steps
/// when GrowthSpec::reuse.
using ConfigurationSolver = std::function<ProblemSolution(const ProblemSpec&)>;

/// The next point of a tip: `tip` extended by `increment` at kink angle `theta` (radians) from its
/// direction. Pure geometry.
Vec2 extended_tip(const CrackTip& tip, double theta, double increment);

/// Whether the segment from `from` to `to` leaves the open domain (`to` outside or on ∂Ω, or the
/// segment meets ∂Ω), and whether it meets one of `cracks` (crack `own` only away from its tip
/// segment's end `from`). Pure geometry.
bool segment_leaves_domain(const Domain& domain, const Vec2& from, const Vec2& to);
bool segment_meets_cracks(const std::vector<Crack>& cracks, Index own, const Vec2& from, const Vec2& to);

/// The problem of a configuration: the cracks' polylines replaced and everything a ProblemSpec
/// resolved from the cracks resolved again — the tip enrichments about the new tips, the
/// singular points of the rules (io re-parses the problem file with the new points). Setting
/// ProblemSpec::cracks alone is not enough: the crack-tip functions would stay at the old tips.
using ConfigurationSpec = std::function<ProblemSpec(const std::vector<std::vector<Vec2>>& cracks)>;

/// Runs the loop from `state` (state.step the first step's number, state.cracks its polylines).
/// `on_step` is called after every solved configuration (progress, files). Throws what solving
/// throws; InputError("growth") when a tip has no stress intensity (the problem is not plane
/// elasticity or output.stress_intensity is off). Keeps freed memory in the process from its first
/// step on (keep_freed_memory, core/memory.hpp: process-wide), so that the steps reuse each other's pages.
GrowthOutcome grow_cracks(const ConfigurationSpec& configuration, const GrowthSpec& growth, GrowthState state,
                          const std::function<void(const GrowthStepReport&)>& on_step,
                          const ConfigurationSolver& solve = {});

/// The first state of a problem: step 0, its cracks' points.
GrowthState initial_growth_state(const ProblemSpec& spec);

}  // namespace pum
