// Loaded crack faces in plane elasticity ("crack:K" with "pressure", issue 12): the traction −p·n
// on both faces, in the weak form and in the interaction integral's face term.
//  - A hydrostatic field σ = −p·I (u linear) has the traction −p·n on every surface, the crack
//    faces included: with the pressure on the faces it is the solution, in the space, and its
//    K_I, K_II vanish (to the rings' quadrature) only with the face term (without, the domain
//    integral alone gives K_I ≈ −0.72·p√π).
// The pressurised centre crack against p√(πa) is in docs/results-fracture.md (too slow for CI).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "io/problem_parser.hpp"
#include "parse_error.hpp"
#include "problem/build_problem.hpp"

using namespace pum;
using nlohmann::json;

namespace {

// [−1, 1]², edge crack y = 0 from x = −1 to the tip (0, 0), FE P1 on 11 × 11 nodes (the crack on
// element edges, so the hats' traces on the faces are linear between the cuts of the face rule, as
// in test_crack_faces.cpp), plane strain E = 1, ν = 0.3, u = a·(x, y) with 2(λ + μ)·a = −p: σ = −p·I.
json hydrostatic(bool faces_loaded) {
  const ElasticMaterial m;
  const double p = 0.7, a = -p / (2.0 * (m.lame_lambda() + m.shear_modulus()));
  json boundary = {{{"part", "all"}, {"kind", "dirichlet"}, {"value", "exact"}}};
  if (faces_loaded) boundary.push_back({{"part", "crack:0"}, {"kind", "neumann"}, {"pressure", p}});
  return {{"domain", {{"kind", "rectangle"}, {"box", {{-1, -1}, {1, 1}}}}},
          {"nodes", {{"n", {11, 11}}}},
          {"pu", {{"kind", "fe_hats"}}},
          {"pde", {{"kind", "elasticity"}}},
          {"cracks", {{{"points", {{-1, 0}, {0, 0}}}, {"tip_radius", 0.3}}}},
          {"exact", {{{"kind", "linear"}, {"c0", 0}, {"c1", a}, {"c2", 0}}, {{"kind", "linear"}, {"c0", 0}, {"c1", 0}, {"c2", a}}}},
          {"source", 0},
          {"boundary", boundary},
          {"output", {{"vtu", false}, {"condition", "none"}, {"stress_intensity", true}}}};
}

}  // namespace

TEST_CASE("pressurised crack faces: a hydrostatic field is exact and has K = 0", "[io][crack][faces][elasticity]") {
  const ProblemSpec spec = parse_problem(hydrostatic(true));
  ProblemSolution loaded = solve_problem(spec);
  REQUIRE(loaded.result.errors);
  // Measured: energy error 3.3e-6 (the antiplane analogue in test_crack_faces.cpp: 2.6e-8; here
  // four branch functions in a tip zone of 0.3 on 10 × 10 cells, κ ≈ 1e10); K_I = −1.27e-3,
  // K_II = −6.4e-4 against the domain term alone, K_I = −0.895: the face term cancels it to
  // 0.14 %, the cell rule's error on the rings at this resolution (the ring spread of benchmark 1
  // at 20² is of the same order).
  CHECK(loaded.result.errors->energy < 1e-5);
  REQUIRE(loaded.stress_intensity.size() == 1);
  const PlaneTipIntensity& k = loaded.stress_intensity[0].plane;
  // The scale: p√(πa) with the distance to the left side.
  const double scale = 0.7 * std::sqrt(std::numbers::pi);
  CHECK(std::abs(k.k_i) < 2e-3 * scale);
  CHECK(std::abs(k.k_ii) < 2e-3 * scale);
  // The same u_h without the face term (a spec whose faces are free): K_I is far from 0.
  ProblemSpec free_faces = spec;
  free_faces.boundary.pop_back();
  const std::vector<CrackTipIntensity> domain_only =
      plane_crack_tip_intensities(free_faces, loaded.built, loaded.result, spec.pde.material);
  REQUIRE(domain_only.size() == 1);
  CHECK(std::abs(domain_only[0].plane.k_i) > 0.5 * scale);
  // Without the face data the field is not the solution (the faces are free).
  const ProblemSolution free = solve_problem(parse_problem(hydrostatic(false)));
  REQUIRE(free.result.errors);
  CHECK(free.result.errors->energy > 1e-2);
}

TEST_CASE("pressurised crack faces: input errors and the echo", "[io][crack][faces][elasticity]") {
  json problem = hydrostatic(true);
  const ProblemSpec spec = parse_problem(problem);
  CHECK(to_json(spec)["boundary"][1]["pressure"] == 0.7);
  CHECK(to_json(parse_problem(to_json(spec)))["boundary"] == to_json(spec)["boundary"]);
  const auto error_of = testing::parse_error_message;
  problem["boundary"][1]["value"] = 1;
  CHECK_THAT(error_of(problem), Catch::StartsWith("boundary.1.value: give either"));
  problem = hydrostatic(true);
  problem["boundary"][1].erase("pressure");
  problem["boundary"][1]["value"] = {0, 1};
  CHECK_THAT(error_of(problem), Catch::StartsWith("boundary.1.value: a traction vector on crack faces"));
  problem = hydrostatic(true);
  problem["boundary"][1]["kind"] = "dirichlet";
  CHECK_THAT(error_of(problem), Catch::StartsWith("boundary.1.pressure: a pressure"));
  problem = hydrostatic(true);
  problem["boundary"][1]["pressure"] = "exact";
  CHECK_THAT(error_of(problem), Catch::StartsWith("boundary.1.pressure"));
}
