#include "fracture/crack_growth.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "core/memory.hpp"
#include "core/timer.hpp"

namespace pum {

std::string_view growth_stop_name(GrowthStop stop) {
  switch (stop) {
    case GrowthStop::steps: return "steps";
    case GrowthStop::length: return "length";
    case GrowthStop::below_threshold: return "below_threshold";
    case GrowthStop::left_domain: return "left_domain";
    case GrowthStop::crossed_crack: return "crossed_crack";
  }
  return "?";
}

Vec2 extended_tip(const CrackTip& tip, double theta, double increment) {
  const double c = std::cos(theta), s = std::sin(theta);
  const Vec2 e1 = tip.direction, e2(-e1.y(), e1.x());
  return tip.point + increment * (c * e1 + s * e2);
}

bool segment_leaves_domain(const Domain& domain, const Vec2& from, const Vec2& to) {
  if (!domain.contains(to)) return true;
  for (const BoundarySegment& s : domain.segments())
    if (segments_intersect(from, to, s.a, s.b)) return true;
  return false;
}

bool segment_meets_cracks(const std::vector<Crack>& cracks, Index own, const Vec2& from, const Vec2& to) {
  for (std::size_t k = 0; k < cracks.size(); ++k) {
    const std::vector<Vec2>& p = cracks[k].points();
    for (std::size_t j = 0; j + 1 < p.size(); ++j) {
      // The tip's own segment ends at `from`: it touches the new segment there by construction.
      if (static_cast<Index>(k) == own && (p[j] == from || p[j + 1] == from)) continue;
      if (segments_intersect(from, to, p[j], p[j + 1])) return true;
    }
  }
  return false;
}

namespace {

/// Adds a solve's seconds per stage (setup = its build) to `timings`.
void add_stage_seconds(StageTimings& timings, const ProblemSolution& solution) {
  timings.add("setup", solution.built.setup_seconds);
  for (const auto& [stage, s] : solution.result.timings.all()) timings.add(stage, s);
}

/// The configuration's polylines `from` with every tip t of `tips` with increments[t] > 0
/// extended by increments[t] at kink thetas[t] (a kink below `straight_angle` moves the tip
/// without a new vertex). Sets `stop` at the first segment that leaves Ω or meets a crack.
std::vector<std::vector<Vec2>> extended_polylines(const std::vector<std::vector<Vec2>>& from,
                                                  const std::vector<CrackTipIntensity>& tips,
                                                  const std::vector<Crack>& cracks, const Domain& domain,
                                                  const std::vector<double>& thetas,
                                                  const std::vector<double>& increments, double straight_angle,
                                                  std::optional<GrowthStop>& stop) {
  std::vector<std::vector<Vec2>> next = from;
  for (std::size_t t = 0; t < tips.size() && !stop; ++t) {
    if (!(increments[t] > 0.0)) continue;
    const Crack& crack = cracks.at(static_cast<std::size_t>(tips[t].crack));
    const CrackTip frame = crack.frame(tips[t].end);
    const Vec2 to = extended_tip(frame, thetas[t], increments[t]);
    if (segment_leaves_domain(domain, frame.point, to)) stop = GrowthStop::left_domain;
    else if (segment_meets_cracks(cracks, tips[t].crack, frame.point, to)) stop = GrowthStop::crossed_crack;
    std::vector<Vec2>& p = next.at(static_cast<std::size_t>(tips[t].crack));
    const bool straight = std::abs(thetas[t]) < straight_angle;
    if (tips[t].end == CrackEnd::end) {
      if (straight) p.back() = to;
      else p.push_back(to);
    } else {
      if (straight) p.front() = to;
      else p.insert(p.begin(), to);
    }
  }
  return next;
}

/// The tip of a trial configuration's `tips` that is `tip` (the same crack and end); null if none.
const CrackTipIntensity* same_tip(const std::vector<CrackTipIntensity>& tips, const CrackTipIntensity& tip) {
  const auto found = std::find_if(tips.begin(), tips.end(),
                                  [&](const CrackTipIntensity& n) { return n.crack == tip.crack && n.end == tip.end; });
  return found == tips.end() ? nullptr : &*found;
}

/// The angle of a direction (radians) and an angle difference wrapped to (−π, π].
double angle_of(const Vec2& d) { return std::atan2(d.y(), d.x()); }
double wrapped(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

GrowthState initial_growth_state(const ProblemSpec& spec) {
  GrowthState s;
  for (const CrackSpec& c : spec.cracks) s.cracks.push_back(c.points);
  return s;
}

GrowthOutcome grow_cracks(const ConfigurationSpec& configuration, const GrowthSpec& growth, GrowthState state,
                          const std::function<void(const GrowthStepReport&)>& on_step,
                          const ConfigurationSolver& given) {
  // Every step allocates and frees the same tens of MB (the assembly's sparse arrays, the solver's):
  // keep them in the process instead of faulting fresh pages in each step (core/memory.hpp).
  keep_freed_memory();
  ReusableParts reuse;
  const ConfigurationSolver solve =
      given ? given : [&](const ProblemSpec& s) { return solve_problem(s, growth.reuse ? &reuse : nullptr); };
  GrowthOutcome outcome;
  for (;;) {
    Stopwatch watch;
    const ProblemSpec spec = configuration(state.cracks);
    const ProblemSolution solution = solve(spec);
    const std::vector<CrackTipIntensity>& tips = solution.stress_intensity;
    const Domain& domain = solution.built.discretisation.domain;
    const std::vector<Crack>& cracks = solution.built.cracks;
    if (tips.empty())
      throw InputError("growth", "the problem gives no stress intensity factors: growth needs pde.kind "
                                 "\"elasticity\", a crack with a tip and output.stress_intensity on");

    GrowthStepReport report;
    report.solution = &solution;
    report.spec = &spec;
    std::vector<GrowthDirection> directions;
    std::vector<double> rates;
    for (const CrackTipIntensity& t : tips) {
      directions.push_back(growth_direction(growth.criterion, t.plane.k_i, t.plane.k_ii));
      // Quasi-static: every tip above the threshold by Δa; fatigue: by its Paris rate.
      const double k_eq = directions.back().k_eq;
      rates.push_back(growth.paris ? growth.paris->rate(k_eq) : (k_eq > growth.k_threshold ? 1.0 : 0.0));
    }
    double cycles = 0.0;
    if (growth.paris) {
      cycles = state.cycles;
      if (state.lead >= 0) {
        const double now = rates.at(static_cast<std::size_t>(state.lead));
        cycles += now > 0.0 ? state.lead_increment * 0.5 * (1.0 / state.lead_rate + 1.0 / now)
                            : state.lead_increment / state.lead_rate;
      }
    }
    std::vector<double> increments = scaled_increments(rates, growth.da);

    // Stops that need no new segment.
    std::optional<GrowthStop> stop;
    double longest = 0.0;
    for (const Crack& c : cracks) longest = std::max(longest, c.length());
    if (state.step >= growth.max_steps) stop = GrowthStop::steps;
    else if (longest >= growth.max_length * (1.0 - 1e-12)) stop = GrowthStop::length;
    else if (growth.k_threshold > 0.0 &&
             std::all_of(directions.begin(), directions.end(),
                         [&](const GrowthDirection& d) { return d.k_eq < growth.k_threshold; }))
      stop = GrowthStop::below_threshold;

    // The increments, cut so that no crack passes max_length.
    if (!stop && std::isfinite(growth.max_length)) {
      for (std::size_t k = 0; k < cracks.size(); ++k) {
        double sum = 0.0;
        for (std::size_t t = 0; t < tips.size(); ++t)
          if (tips[t].crack == static_cast<Index>(k)) sum += increments[t];
        const double room = growth.max_length - cracks[k].length();
        if (sum > room && sum > 0.0)
          for (std::size_t t = 0; t < tips.size(); ++t)
            if (tips[t].crack == static_cast<Index>(k)) increments[t] *= room / sum;
      }
    }
    // The new points, checked against ∂Ω and the cracks.
    std::vector<double> thetas;
    for (const GrowthDirection& d : directions) thetas.push_back(d.theta);
    std::vector<std::vector<Vec2>> next = state.cracks;
    if (!stop) next = extended_polylines(state.cracks, tips, cracks, domain, thetas, increments, growth.straight_angle, stop);
    // Predictor–corrector (Heun, file comment): the direction at each trial tip, D* = φ* + θ*,
    // averaged with the one at the old tip, D = φ + θ; not from the initial crack (step 0).
    if (!stop && growth.step_rule == StepRule::predictor_corrector && state.step > 0) {
      for (Index it = 0; it < growth.corrector_iterations && !stop; ++it) {
        const ProblemSolution trial = solve(configuration(next));
        add_stage_seconds(report.timings, trial);
        ++report.solves;
        std::vector<double> corrected = thetas;
        for (std::size_t t = 0; t < tips.size(); ++t) {
          if (!(increments[t] > 0.0)) continue;
          const CrackTipIntensity* found = same_tip(trial.stress_intensity, tips[t]);
          if (!found) continue;
          const std::size_t k = static_cast<std::size_t>(tips[t].crack);
          const double start = angle_of(cracks.at(k).frame(tips[t].end).direction) + directions[t].theta;
          const double end = angle_of(trial.built.cracks.at(k).frame(tips[t].end).direction) +
                             growth_direction(growth.criterion, found->plane.k_i, found->plane.k_ii).theta;
          corrected[t] = directions[t].theta + 0.5 * wrapped(end - start);
        }
        thetas = corrected;
        next = extended_polylines(state.cracks, tips, cracks, domain, thetas, increments, growth.straight_angle, stop);
      }
      for (std::size_t t = 0; t < tips.size(); ++t) directions[t].theta = thetas[t];
    }
    // Local symmetry: turn each new segment about its old tip until K_II ≈ 0 at the new tip.
    if (!stop && growth.criterion == DirectionCriterion::local_symmetry) {
      for (Index it = 0; it < growth.symmetry_iterations && !stop; ++it) {
        const ProblemSolution trial = solve(configuration(next));
        add_stage_seconds(report.timings, trial);
        ++report.solves;
        for (std::size_t t = 0; t < tips.size() && !stop; ++t) {
          if (!(increments[t] > 0.0)) continue;
          const CrackTipIntensity* found = same_tip(trial.stress_intensity, tips[t]);
          if (!found || !(found->plane.k_i > 0.0)) continue;
          directions[t].theta -= 2.0 * found->plane.k_ii / found->plane.k_i;
          const CrackTip frame = cracks.at(static_cast<std::size_t>(tips[t].crack)).frame(tips[t].end);
          const Vec2 to = extended_tip(frame, directions[t].theta, increments[t]);
          if (segment_leaves_domain(domain, frame.point, to)) stop = GrowthStop::left_domain;
          else if (segment_meets_cracks(cracks, tips[t].crack, frame.point, to)) stop = GrowthStop::crossed_crack;
          std::vector<Vec2>& p = next.at(static_cast<std::size_t>(tips[t].crack));
          (tips[t].end == CrackEnd::end ? p.back() : p.front()) = to;
        }
      }
    }
    if (stop) std::fill(increments.begin(), increments.end(), 0.0);

    const double seconds = watch.seconds();
    for (std::size_t t = 0; t < tips.size(); ++t) {
      GrowthTipRecord r;
      r.step = state.step;
      r.crack = tips[t].crack;
      r.end = tips[t].end;
      r.point = tips[t].plane.tip.point;
      r.length = cracks.at(static_cast<std::size_t>(r.crack)).length();
      r.k_i = tips[t].plane.k_i;
      r.k_ii = tips[t].plane.k_ii;
      r.theta = directions[t].theta;
      r.k_eq = directions[t].k_eq;
      r.increment = increments[t];
      r.cycles = cycles;
      r.dofs = solution.result.dofs;
      r.seconds = seconds;
      report.tips.push_back(r);
    }
    add_stage_seconds(report.timings, solution);
    report.stop = stop;
    GrowthState current = state;
    current.cycles = cycles;
    if (!stop) {
      GrowthState n;
      n.step = state.step + 1;
      n.cracks = next;
      n.cycles = cycles;
      if (growth.paris) {
        n.lead = static_cast<Index>(std::max_element(rates.begin(), rates.end()) - rates.begin());
        n.lead_increment = increments[static_cast<std::size_t>(n.lead)];
        n.lead_rate = rates[static_cast<std::size_t>(n.lead)];
      }
      report.next = n;
    }
    on_step(report);
    ++outcome.steps;
    outcome.last = current;
    if (stop) {
      outcome.stop = *stop;
      return outcome;
    }
    state = *report.next;
  }
}

}  // namespace pum
