// The williams exact field through the parser, and K_I, K_II, J through the problem layer
// (plane_crack_tip_intensities, stress_intensity_json) on a built problem whose two-component
// u_h is the Williams field: the branch functions on every node hold it, and its coefficients
// come from a least-squares fit (no solve: until pde.kind "elasticity" exists no weak form has this
// field as its solution — a two-component Poisson problem would impose ∂u/∂n = 0 on the faces).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "io/problem_parser.hpp"
#include "io/runner.hpp"
#include "parse_error.hpp"
#include "problem/build_problem.hpp"
#include "space_fit.hpp"

using namespace pum;
using nlohmann::json;

namespace {

json williams_exact(double k_i, double k_ii, double angle) {
  return {{"kind", "williams"}, {"tip", {0, 0}}, {"direction", angle}, {"k_i", k_i}, {"k_ii", k_ii},
          {"E", 2.0},           {"nu", 0.3},     {"plane", "strain"}};
}

// [−1, 1]², an edge crack from the left side to the tip (0, 0) at `angle`, FE Q1 on n × n nodes,
// every node carrying the four elastic branch functions.
json edge_crack(Index n, double k_i, double k_ii, double angle) {
  const double t = std::tan(angle);
  return {{"domain", {{"kind", "rectangle"}, {"box", {{-1, -1}, {1, 1}}}}},
          {"nodes", {{"n", {n, n}}}},
          {"pu", {{"kind", "fe_hats"}, {"element", "q1_quadrilateral"}}},
          {"pde", {{"kind", "poisson"}, {"components", 2}}},
          {"cracks", {{{"points", {{-1.0, -t}, {0.0, 0.0}}}}}},
          {"enrichment",
           {{"functions", {{{"kind", "crack_tip"}, {"crack", 0}, {"functions", "elastic"}, {"radius", 3.0}}}}}},
          {"exact", williams_exact(k_i, k_ii, angle)},
          {"output", {{"vtu", false}, {"condition", "none"}}}};
}

const ElasticMaterial material{2.0, 0.3, PlaneCondition::strain};

/// The built problem and a result whose coefficients (dofs × 2) fit the exact field.
struct Fitted {
  BuiltProblem built;
  PipelineResult result;
};

Fitted fitted(const ProblemSpec& spec) {
  Fitted f{build_problem(spec), {}};
  const testing::SpaceFit fit = testing::fit_two_components(
      *f.built.discretisation.space, Box{Vec2(-1.0, -1.0), Vec2(1.0, 1.0)}, 41, 0.01, [&](const Vec2& x) {
        return Vec2(evaluate(spec.exact[0], x).value, evaluate(spec.exact[1], x).value);
      });
  REQUIRE(fit.relative_residual < 1e-10);
  f.result.coefficients = fit.coefficients;
  return f;
}

}  // namespace

TEST_CASE("a williams exact field gives both components of a two-component problem and round-trips",
          "[io][williams]") {
  json problem = edge_crack(5, 1.2, 0.5, 0.3);
  const ProblemSpec spec = parse_problem(problem);
  REQUIRE(spec.exact.size() == 2);
  CHECK(spec.exact[0].kind == AnalyticFieldKind::williams);
  CHECK(spec.exact[0].component == 0);
  CHECK(spec.exact[1].component == 1);
  CHECK(spec.exact[1].k_ii == 0.5);
  CHECK(spec.exact[1].material.condition == PlaneCondition::strain);
  const json again = to_json(spec);
  CHECK(again["exact"] == to_json(parse_problem(again))["exact"]);
  CHECK(again["exact"]["kind"] == "williams");
  CHECK(!again["exact"].contains("component"));
  // One by one: a list with the components named.
  json ux = williams_exact(1.0, 0.0, 0.0), uy = ux;
  ux["component"] = 0;
  uy["component"] = 1;
  problem["exact"] = {ux, uy};
  CHECK(parse_problem(problem).exact[1].component == 1);
  const auto error_of = testing::parse_error_message;
  problem["exact"] = ux;
  CHECK_THAT(error_of(problem), Catch::StartsWith("exact.component: a single \"williams\" object gives both"));
  problem["exact"] = williams_exact(1.0, 0.0, 0.0);
  problem["exact"]["nu"] = 0.5;
  CHECK_THAT(error_of(problem), Catch::StartsWith("exact.nu: expected a Poisson ratio in (-1, 0.5), got 0.5"));
  problem["exact"]["nu"] = 0.45;
  problem["exact"]["plane"] = "stress";
  CHECK(error_of(problem).empty());
  problem["exact"]["plane"] = "membrane";
  CHECK_THAT(error_of(problem), Catch::StartsWith("exact.plane: expected \"strain\" or \"stress\""));
  problem["exact"] = williams_exact(1.0, 0.0, 0.0);
  problem["exact"]["E"] = 0.0;
  CHECK_THAT(error_of(problem), Catch::StartsWith("exact.E: expected a positive finite Young's modulus"));
}

TEST_CASE("K_I, K_II and J of a discrete Williams field through the pipeline, reported per tip",
          "[io][williams][stress_intensity]") {
  for (const double angle : {0.0, std::numbers::pi / 6.0}) {
    INFO("angle " << angle);
    const ProblemSpec spec = parse_problem(edge_crack(12, 1.2, 0.5, angle));
    Fitted s = fitted(spec);
    const std::vector<CrackTipIntensity> tips = plane_crack_tip_intensities(spec, s.built, s.result, material);
    CHECK(s.result.timings.get("stress_intensity") > 0.0);
    REQUIRE(tips.size() == 1);
    const CrackTipIntensity& t = tips[0];
    CHECK(t.mode == IntensityMode::plane);
    REQUIRE(t.plane_reference);
    CHECK(t.plane_reference->k_i == 1.2);
    CHECK(t.plane_reference->k_ii == 0.5);
    // On the problem's cells (12² nodes, cells of 0.18 against a smallest ring 0.15 < r < 0.3):
    // measured 4e-4 low on K_I, 2e-4 on K_II, the smallest ring 1.1e-3 off.
    CHECK(std::abs(t.plane.k_i - 1.2) < 1e-3);
    CHECK(std::abs(t.plane.k_ii - 0.5) < 5e-4);
    const double j = (1.2 * 1.2 + 0.5 * 0.5) / (2.0 / (1.0 - 0.09));
    CHECK(std::abs(t.plane.j - j) < 1e-3 * j);
    CHECK(std::abs(t.plane.j_from_k - j) < 1e-3 * j);
    REQUIRE(t.plane.rings.size() == 4);
    CHECK(t.plane.rings.back().outer_radius == Approx(0.75));
    CHECK(t.plane.spread < 1.5e-3);
    // The same u_h on the polar rule: the field is the Williams field, so K to round-off.
    const PlaneTipIntensity polar = plane_intensity(*s.built.discretisation.space, s.result.coefficients, t.plane.tip,
                                                    material, InteractionIntegralOptions{{0.3, 0.75}});
    CHECK(std::abs(polar.k_i - 1.2) < 1e-10);
    CHECK(std::abs(polar.k_ii - 0.5) < 1e-10);
    const json report = stress_intensity_json(tips);
    REQUIRE(report.size() == 1);
    const json& r = report[0];
    CHECK(r["crack"] == 0);
    CHECK(r["end"] == "end");
    CHECK(r["k_i"].get<double>() == t.plane.k_i);
    CHECK(r["k_ii"].get<double>() == t.plane.k_ii);
    CHECK(r["j"].get<double>() == t.plane.j);
    CHECK(r["rings"].size() == 4);
    CHECK(r["rings"][0].contains("k_ii"));
    CHECK(r["reference"]["k_ii"] == 0.5);
    CHECK(r["relative_error"]["k_i"].get<double>() == Approx(std::abs(t.plane.k_i - 1.2) / 1.2));
    CHECK(!r.contains("k_iii"));
  }
}

TEST_CASE("plane stress intensity: no reference for another tip, a requested ring beyond the boundary is an error",
          "[io][williams][stress_intensity]") {
  json problem = edge_crack(6, 1.0, 0.0, 0.0);
  Fitted s = fitted(parse_problem(problem));
  // The exact field about another direction is not this tip's reference.
  problem["exact"]["direction"] = 0.1;
  CHECK(!plane_crack_tip_intensities(parse_problem(problem), s.built, s.result, material)[0].plane_reference);
  problem["output"]["stress_intensity"] = {{"radii", {0.5, 1.5}}};
  try {
    plane_crack_tip_intensities(parse_problem(problem), s.built, s.result, material);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(e.path() == "output.stress_intensity.radii");
    CHECK_THAT(e.what(), Catch::Contains("crack 0: a ring of radius 1.5") && Catch::Contains("(at 1.0"));
  }
  problem["output"]["stress_intensity"] = false;
  CHECK(plane_crack_tip_intensities(parse_problem(problem), s.built, s.result, material).empty());
  // Pure mode I: the K_II error is measured against |K| (its reference is 0).
  problem["output"]["stress_intensity"] = true;
  problem["exact"]["direction"] = 0.0;
  const json r = stress_intensity_json(plane_crack_tip_intensities(parse_problem(problem), s.built, s.result, material));
  CHECK(r[0]["relative_error"]["k_ii"].get<double>() == Approx(std::abs(r[0]["k_ii"].get<double>())));
}
