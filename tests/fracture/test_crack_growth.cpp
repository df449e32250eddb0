// The growth loop (fracture/crack_growth.hpp) on a stand-in solver that returns prescribed K at
// the tips of the configuration it is given: the stops (steps, length, domain, another crack,
// threshold), the increments of several tips, the cycle count against Paris' law integrated
// exactly, and the path of each step rule against a known curve (first and second order). The loop with the real solve runs in the smoke test of problems/growth_smoke.json.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <numbers>

#include "fracture/crack_growth.hpp"

using namespace pum;

namespace {

/// A square [0, 1]² problem with the given cracks.
ProblemSpec square_problem(const std::vector<std::vector<Vec2>>& cracks) {
  ProblemSpec spec;
  spec.domain.box = Box{Vec2(0.0, 0.0), Vec2(1.0, 1.0)};
  for (const auto& c : cracks) spec.cracks.push_back(CrackSpec{c, CrackEnrichment::automatic});
  return spec;
}

/// A stand-in solver that gives every tip K(its frame: point and direction).
ConfigurationSolver stand_in_at_frame(std::function<PlaneFactors(const CrackTip&)> k) {
  return [k](const ProblemSpec& spec) {
    ProblemSolution s;
    s.built.discretisation.domain = make_domain(spec.domain);
    std::vector<std::vector<Vec2>> polylines;
    for (const CrackSpec& c : spec.cracks) polylines.push_back(c.points);
    s.built.cracks = place_cracks(polylines, s.built.discretisation.domain);
    s.result.dofs = 1;
    for (std::size_t j = 0; j < s.built.cracks.size(); ++j)
      for (const CrackEnd end : s.built.cracks[j].tip_ends()) {
        const CrackTip f = s.built.cracks[j].frame(end);
        CrackTipIntensity t;
        t.crack = static_cast<Index>(j);
        t.end = end;
        t.mode = IntensityMode::plane;
        t.plane.tip = {f.point, f.direction};
        const PlaneFactors kk = k(f);
        t.plane.k_i = kk.k_i;
        t.plane.k_ii = kk.k_ii;
        s.stress_intensity.push_back(t);
      }
    return s;
  };
}

/// The same with K(tip point).
ConfigurationSolver stand_in(std::function<PlaneFactors(const Vec2&)> k) {
  return stand_in_at_frame([k](const CrackTip& f) { return k(f.point); });
}

struct Run {
  GrowthOutcome outcome;
  std::vector<GrowthTipRecord> rows;
};

/// The loop from the problem's cracks, numbered from `first_step` (as a restart would be).
Run run(const ProblemSpec& spec, const GrowthSpec& g, const ConfigurationSolver& solve, Index first_step = 0) {
  Run r;
  // Nothing of the stand-in's spec depends on the tips but the cracks themselves.
  const ConfigurationSpec configuration = [spec](const std::vector<std::vector<Vec2>>& cracks) {
    ProblemSpec s = spec;
    for (std::size_t k = 0; k < cracks.size(); ++k) s.cracks[k].points = cracks[k];
    return s;
  };
  GrowthState state = initial_growth_state(spec);
  state.step = first_step;
  r.outcome = grow_cracks(configuration, g, state,
                          [&](const GrowthStepReport& s) { r.rows.insert(r.rows.end(), s.tips.begin(), s.tips.end()); },
                          solve);
  return r;
}

}  // namespace

TEST_CASE("growth: mode I goes straight, stops at the step count", "[fracture]") {
  const ProblemSpec spec = square_problem({{{0.0, 0.5}, {0.2, 0.5}}});
  GrowthSpec g;
  g.da = 0.05;
  g.max_steps = 4;
  const Run r = run(spec, g, stand_in([](const Vec2&) { return PlaneFactors{1.0, 0.0}; }));
  CHECK(r.outcome.stop == GrowthStop::steps);
  REQUIRE(r.rows.size() == 5);
  for (std::size_t k = 0; k < r.rows.size(); ++k) {
    CHECK(r.rows[k].step == Index(k));
    CHECK(r.rows[k].theta == 0.0);
    CHECK(r.rows[k].point.y() == 0.5);
    CHECK(r.rows[k].length == Approx(0.2 + 0.05 * double(k)).epsilon(1e-14));
  }
  CHECK(r.rows.back().increment == 0.0);
  CHECK(r.outcome.last.cracks[0].size() == 2);  // θ = 0: the tip moves, no new vertex
}

TEST_CASE("growth: the last increment lands on max_length", "[fracture]") {
  const ProblemSpec spec = square_problem({{{0.0, 0.5}, {0.2, 0.5}}});
  GrowthSpec g;
  g.da = 0.07;
  g.max_steps = 100;
  g.max_length = 0.5;
  const Run r = run(spec, g, stand_in([](const Vec2&) { return PlaneFactors{1.0, 0.0}; }));
  CHECK(r.outcome.stop == GrowthStop::length);
  CHECK(r.rows.back().length == Approx(0.5).epsilon(1e-14));
  CHECK(r.rows.size() == 6);  // 0.2, 0.27, 0.34, 0.41, 0.48, 0.5
}

TEST_CASE("growth: a tip about to leave the domain is a typed stop", "[fracture]") {
  const ProblemSpec spec = square_problem({{{0.0, 0.5}, {0.9, 0.5}}});
  GrowthSpec g;
  g.da = 0.05;
  g.max_steps = 50;
  const Run r = run(spec, g, stand_in([](const Vec2&) { return PlaneFactors{1.0, 0.0}; }));
  CHECK(r.outcome.stop == GrowthStop::left_domain);
  CHECK(r.rows.size() >= 2);
  CHECK(r.rows.back().point.x() < 1.0);
  CHECK(r.rows.back().increment == 0.0);
}

TEST_CASE("growth: a tip about to cross another crack is a typed stop", "[fracture]") {
  const ProblemSpec spec = square_problem({{{0.0, 0.5}, {0.3, 0.5}}, {{0.5, 0.2}, {0.5, 0.8}}});
  GrowthSpec g;
  g.da = 0.08;
  g.max_steps = 50;
  // Only crack 0's tip is driven (K_I = 1 at y = 0.5), crack 1's tips see K = 0.
  const Run r = run(spec, g, stand_in([](const Vec2& x) { return PlaneFactors{x.y() == 0.5 ? 1.0 : 0.0, 0.0}; }));
  CHECK(r.outcome.stop == GrowthStop::crossed_crack);
  CHECK(r.outcome.last.cracks[0].back().x() < 0.5);
  CHECK(r.outcome.last.cracks[1].size() == 2);
}

TEST_CASE("growth: K_eq below the threshold stops", "[fracture]") {
  const ProblemSpec spec = square_problem({{{0.0, 0.5}, {0.2, 0.5}}});
  GrowthSpec g;
  g.da = 0.05;
  g.max_steps = 50;
  g.k_threshold = 0.75;
  // K falls with the length: 1.2 − 2(x − 0.2); below 0.75 from x = 0.425 on.
  const Run r = run(spec, g, stand_in([](const Vec2& x) { return PlaneFactors{1.2 - 2.0 * (x.x() - 0.2), 0.0}; }));
  CHECK(r.outcome.stop == GrowthStop::below_threshold);
  CHECK(r.rows.back().point.x() == Approx(0.45).epsilon(1e-14));
}

TEST_CASE("growth: Paris cycles of one tip against the exact integral", "[fracture]") {
  // K = √x along the crack: da/dN = C·a^{m/2}, m = 4: N = ∫ da / (C a²) = (1/a0 − 1/a1)/C.
  const ProblemSpec spec = square_problem({{{0.0, 0.5}, {0.2, 0.5}}});
  GrowthSpec g;
  g.paris = ParisLaw{2.0, 4.0};
  g.max_steps = 1000;
  g.max_length = 0.6;
  const double exact = (1.0 / 0.2 - 1.0 / 0.6) / 2.0;
  double previous = 0.0;
  for (const double da : {0.04, 0.02, 0.01}) {
    g.da = da;
    const Run r = run(spec, g, stand_in([](const Vec2& x) { return PlaneFactors{std::sqrt(x.x()), 0.0}; }));
    CHECK(r.outcome.stop == GrowthStop::length);
    const double error = std::abs(r.rows.back().cycles - exact) / exact;
    // The trapezoidal rule in a: second order.
    if (previous > 0.0) CHECK(previous / error == Approx(4.0).epsilon(0.05));
    previous = error;
  }
  CHECK(previous < 1e-3);
}

TEST_CASE("growth: two tips grow by Δa scaled by their rates", "[fracture]") {
  // A centre crack whose right tip sees twice the K of the left: with m = 2 its rate is 4×.
  const ProblemSpec spec = square_problem({{{0.4, 0.5}, {0.6, 0.5}}});
  GrowthSpec g;
  g.paris = ParisLaw{1.0, 2.0};
  g.da = 0.04;
  g.max_steps = 1;
  const Run r = run(spec, g, stand_in([](const Vec2& x) { return PlaneFactors{x.x() > 0.5 ? 2.0 : 1.0, 0.0}; }));
  REQUIRE(r.rows.size() == 4);
  CHECK(r.rows[0].end == CrackEnd::start);
  CHECK(r.rows[0].increment == Approx(0.01).epsilon(1e-14));
  CHECK(r.rows[1].increment == Approx(0.04).epsilon(1e-14));
  CHECK(r.rows[2].point.x() == Approx(0.39).epsilon(1e-14));
  CHECK(r.rows[3].point.x() == Approx(0.64).epsilon(1e-14));
  // N after the step: the lead tip's Δa over its rate (4 before and ~4.5 after, trapezoid).
  CHECK(r.rows[3].cycles == Approx(0.04 * 0.5 * (1.0 / 4.0 + 1.0 / 4.0)).epsilon(1e-12));
}

TEST_CASE("growth: local symmetry turns the new segment until K_II = 0 at the new tip", "[fracture]") {
  // K_II = 10·(y − 0.5) − 0.1 at a tip (x, y): zero at the new tip when sin θ = 0.1/(10·Δa) = 0.2,
  // which the hoop-stress kink of K_II/K_I = −0.1 misses by 3·10⁻³ rad.
  const ProblemSpec spec = square_problem({{{0.0, 0.5}, {0.2, 0.5}}});
  GrowthSpec g;
  g.criterion = DirectionCriterion::local_symmetry;
  g.da = 0.05;
  g.max_steps = 1;
  g.symmetry_iterations = 4;
  const Run r = run(spec, g, stand_in([](const Vec2& p) { return PlaneFactors{1.0, 10.0 * (p.y() - 0.5) - 0.1}; }));
  REQUIRE(r.rows.size() == 2);
  CHECK(std::abs(max_hoop_stress_angle(1.0, -0.1) - std::asin(0.2)) > 2e-3);
  CHECK(std::sin(r.rows[0].theta) == Approx(0.2).epsilon(1e-8));  // a factor ~0.02 per iteration
  CHECK(r.rows[1].k_ii == Approx(0.0).margin(1e-8));
  CHECK(r.outcome.last.cracks[0].back().y() == Approx(0.5 + 0.05 * 0.2).epsilon(1e-10));
}

TEST_CASE("growth: a step's cost per stage sums the configuration's solve and the inner solves", "[fracture]") {
  // costs.csv (io/growth_runner.cpp) writes these: with local symmetry every inner solve counts.
  const ProblemSpec spec = square_problem({{{0.0, 0.5}, {0.2, 0.5}}});
  const ConfigurationSolver base = stand_in([](const Vec2& p) { return PlaneFactors{1.0, 10.0 * (p.y() - 0.5) - 0.1}; });
  const ConfigurationSolver timed = [&](const ProblemSpec& s) {
    ProblemSolution solution = base(s);
    solution.built.setup_seconds = 0.25;
    solution.result.timings.add("solve", 0.5);
    return solution;
  };
  const ConfigurationSpec configuration = [spec](const std::vector<std::vector<Vec2>>& cracks) {
    ProblemSpec s = spec;
    s.cracks[0].points = cracks[0];
    return s;
  };
  for (const DirectionCriterion criterion : {DirectionCriterion::max_hoop_stress, DirectionCriterion::local_symmetry}) {
    GrowthSpec g;
    g.criterion = criterion;
    g.da = 0.05;
    g.max_steps = 1;
    g.symmetry_iterations = 3;
    std::vector<Index> solves;
    std::vector<double> setup, solve;
    grow_cracks(configuration, g, initial_growth_state(spec), [&](const GrowthStepReport& r) {
      solves.push_back(r.solves);
      setup.push_back(r.timings.get("setup"));
      solve.push_back(r.timings.get("solve"));
    }, timed);
    REQUIRE(solves.size() == 2);
    // Step 0 grows (1 + 3 solves with local symmetry); step 1 stops at the step count (1 solve).
    const Index n = criterion == DirectionCriterion::local_symmetry ? 4 : 1;
    CHECK(solves[0] == n);
    CHECK(setup[0] == 0.25 * static_cast<double>(n));
    CHECK(solve[0] == 0.5 * static_cast<double>(n));
    CHECK(solves[1] == 1);
    CHECK(setup[1] == 0.25);
  }
}

namespace {

/// A stand-in whose criterion direction is a prescribed field ψ(x): at a tip of direction φ it
/// returns K_I = 1 and the K_II whose hoop-stress kink is θ = ψ(x) − φ (K_I sinθ + K_II(3cosθ − 1) = 0).
ConfigurationSolver direction_field(std::function<double(const Vec2&)> psi) {
  return stand_in_at_frame([psi](const CrackTip& f) {
    const double theta = std::remainder(psi(f.point) - std::atan2(f.direction.y(), f.direction.x()), 2.0 * std::numbers::pi);
    return PlaneFactors{1.0, -std::sin(theta) / (3.0 * std::cos(theta) - 1.0)};
  });
}

}  // namespace

TEST_CASE("growth: the predictor–corrector follows a known path to second order", "[fracture]") {
  // ψ(x) = κ(x − 0.2): the path from the tip (0.2, 0.5), direction +x, has dy/dx = tan κ(x − 0.2),
  // y(x) = 0.5 − ln cos(κ(x − 0.2))/κ. Error = the largest |y − y(x)| over the vertices, after an
  // extension of 0.4 (the direction turns by 0.69 rad). (A circular field would flatter Heun: the
  // chord of a circle is exactly the mean of its end tangents.)
  const double kappa = 2.0;
  const ConfigurationSolver field = direction_field([kappa](const Vec2& x) { return kappa * (x.x() - 0.2); });
  const auto exact = [kappa](double x) { return 0.5 - std::log(std::cos(kappa * (x - 0.2))) / kappa; };
  const ProblemSpec spec = square_problem({{{0.0, 0.5}, {0.2, 0.5}}});
  // The field as the stand-in reports it: θ = ψ − φ back from the K it gives, to 1e-12.
  CHECK(max_hoop_stress_angle(1.0, -std::sin(0.3) / (3.0 * std::cos(0.3) - 1.0)) == Approx(0.3).epsilon(1e-12));
  // (rule, corrector iterations, first step): explicit; Heun; iterated towards the implicit
  // trapezoidal rule; Heun from the first segment on (a run numbered from step 1, as a restart).
  struct Variant {
    StepRule rule;
    Index iterations;
    Index first_step;
  };
  const Variant variants[] = {{StepRule::explicit_step, 1, 0}, {StepRule::predictor_corrector, 1, 0},
                              {StepRule::predictor_corrector, 3, 0}, {StepRule::predictor_corrector, 1, 1}};
  for (const auto& [rule, iterations, first_step] : variants) {
    CAPTURE(iterations, first_step);
    std::vector<double> errors;
    for (const double da : {0.04, 0.02, 0.01}) {
      GrowthSpec g;
      g.da = da;
      g.max_steps = first_step + static_cast<Index>(std::lround(0.4 / da));
      g.step_rule = rule;
      g.corrector_iterations = iterations;
      const Run r = run(spec, g, field, first_step);
      REQUIRE(r.outcome.stop == GrowthStop::steps);
      double error = 0.0;
      for (const Vec2& p : r.outcome.last.cracks[0])
        if (p.x() >= 0.2) error = std::max(error, std::abs(p.y() - exact(p.x())));
      errors.push_back(error);
      // Step 0 is the plain kink (θ = 0 here: the tip starts on the tangent).
      if (first_step == 0) CHECK(r.rows[0].theta == Approx(0.0).margin(1e-14));
    }
    const double rate0 = std::log2(errors[0] / errors[1]), rate1 = std::log2(errors[1] / errors[2]);
    if (rule == StepRule::explicit_step) {
      CHECK(rate0 == Approx(1.0).margin(0.05));
      CHECK(rate1 == Approx(1.0).margin(0.05));
    } else {
      CHECK(rate0 == Approx(2.0).margin(0.05));
      CHECK(rate1 == Approx(2.0).margin(0.05));
      // From step 0 the error is the plain first step's, the chord along the tangent: κΔa²/2 =
      // 1e-4 at Δa = 0.01 (second order too); with the corrector from the first segment on it is
      // Heun's own, a tenth of that.
      const double first = kappa * 0.01 * 0.01 / 2.0;
      if (first_step == 0) CHECK(errors[2] == Approx(first).epsilon(0.06));
      else CHECK(errors[2] < 0.15 * first);
    }
  }
}

TEST_CASE("growth: with the predictor–corrector a mode-I crack stays straight; trial solves counted", "[fracture]") {
  const ProblemSpec spec = square_problem({{{0.0, 0.5}, {0.2, 0.5}}});
  const ConfigurationSolver mode_one = stand_in([](const Vec2&) { return PlaneFactors{1.0, 0.0}; });
  for (const Index iterations : {Index(1), Index(3)}) {
    GrowthSpec g;
    g.da = 0.05;
    g.max_steps = 4;
    g.step_rule = StepRule::predictor_corrector;
    g.corrector_iterations = iterations;
    std::vector<Index> solves;
    std::vector<GrowthTipRecord> rows;
    const ConfigurationSpec configuration = [spec](const std::vector<std::vector<Vec2>>& cracks) {
      ProblemSpec s = spec;
      s.cracks[0].points = cracks[0];
      return s;
    };
    grow_cracks(configuration, g, initial_growth_state(spec), [&](const GrowthStepReport& r) {
      solves.push_back(r.solves);
      rows.insert(rows.end(), r.tips.begin(), r.tips.end());
    }, mode_one);
    REQUIRE(rows.size() == 5);
    for (const GrowthTipRecord& r : rows) {
      CHECK(std::abs(r.theta) <= 1e-10);
      CHECK(std::abs(r.point.y() - 0.5) <= 1e-10);
    }
    CHECK(rows.back().point.x() == Approx(0.4).epsilon(1e-14));
    // Step 0: the plain kink (1 solve); steps 1–3: 1 + iterations; step 4 stops (1).
    const std::vector<Index> expected{1, 1 + iterations, 1 + iterations, 1 + iterations, 1};
    CHECK(solves == expected);
  }
}
