// K_III from the interaction integral through the whole pipeline (problem file → solve →
// post/stress_intensity): the antiplane edge crack of issue 11 (benchmarks 1 and 2) against its
// exact K_III = 1, with the plateau over the default rings, and output.stress_intensity's keys.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "io/problem_parser.hpp"
#include "problem/build_problem.hpp"

using namespace pum;
using nlohmann::json;

namespace {

// [−1, 1]², an edge crack from the left side to the tip (0, 0) at `angle` (radians from +x), the
// exact tip field (K_III = μ = 1) as Dirichlet data, FE P1 on n × n nodes.
json edge_crack(Index n, double angle, double tip_radius) {
  const double t = std::tan(angle);
  json crack = {{"points", {{-1.0, -t}, {0.0, 0.0}}}};
  if (tip_radius > 0.0) crack["tip_radius"] = tip_radius;
  return {{"domain", {{"kind", "rectangle"}, {"box", {{-1, -1}, {1, 1}}}}},
          {"nodes", {{"n", {n, n}}}},
          {"pu", {{"kind", "fe_hats"}}},
          {"cracks", {crack}},
          {"exact", {{"kind", "crack_antiplane"}, {"tip", {0, 0}}, {"direction", angle}, {"k_iii", 1}, {"mu", 1}}},
          {"output", {{"vtu", false}, {"condition", "none"}}}};
}

const CrackTipIntensity& only_tip(const ProblemSolution& s) {
  REQUIRE(s.stress_intensity.size() == 1);
  REQUIRE(s.stress_intensity[0].reference);
  return s.stress_intensity[0];
}

}  // namespace

TEST_CASE("K_III of the antiplane edge crack within 0.5 % (geometric tip enrichment, 40 x 40 nodes)",
          "[io][crack][stress_intensity]") {
  // Measured: 1.00005 (crack through the middle of a cell row, every cell along it cut).
  const ProblemSolution s = solve_problem(parse_problem(edge_crack(40, 0.0, 0.3)));
  const CrackTipIntensity& t = only_tip(s);
  CHECK(*t.reference == 1.0);
  CHECK(std::abs(t.intensity.k - 1.0) < 1e-3);
  REQUIRE(t.intensity.rings.size() == 4);
  CHECK(t.intensity.rings.back().outer_radius == Approx(0.75));  // 0.75 of the distance to ∂Ω
  CHECK(t.intensity.spread < 0.02);
  CHECK(s.result.timings.get("stress_intensity") > 0.0);
  // The tip (0, 0) is a cell centre, on the P1 diagonal. Until fan_about's side test allowed for the
  // rounding of a projected centre (docs/results-growth.md, "Conditioning of the growth plate"), one
  // near-tip piece there lost its fan, and its triangulation left a sliver of ~1e-18, dropped and
  // reported; now every near piece is fanned and nothing is dropped.
  CHECK(s.built.crack_quadrature.dropped_triangles == 0);
  CHECK(s.built.warnings.empty());
}

TEST_CASE("K_III converges with topological enrichment and for a crack rotated by 30 degrees",
          "[io][crack][stress_intensity]") {
  // Topological enrichment: the error falls with h (measured 3.6e-3 at 40², 1.8e-3 at 80²).
  const double coarse = std::abs(only_tip(solve_problem(parse_problem(edge_crack(20, 0.0, 0.0)))).intensity.k - 1.0);
  const double fine = std::abs(only_tip(solve_problem(parse_problem(edge_crack(40, 0.0, 0.0)))).intensity.k - 1.0);
  CHECK(fine < 5e-3);
  CHECK(fine < coarse * 1.6);
  // The same crack rotated by 30° about its tip: the tip frame turns with it.
  const ProblemSolution turned = solve_problem(parse_problem(edge_crack(40, std::numbers::pi / 6, 0.3)));
  const CrackTipIntensity& rotated = only_tip(turned);
  CHECK(std::abs(rotated.intensity.k - 1.0) < 5e-3);
  CHECK(rotated.intensity.tip.direction.x() == Approx(std::cos(std::numbers::pi / 6)));
}

TEST_CASE("output.stress_intensity: off, given radii, μ, echo", "[io][crack][stress_intensity]") {
  json p = edge_crack(20, 0.0, 0.3);
  p["output"]["stress_intensity"] = false;
  CHECK(solve_problem(parse_problem(p)).stress_intensity.empty());
  CHECK(to_json(parse_problem(p))["output"]["stress_intensity"] == false);
  p["output"]["stress_intensity"] = {{"radii", {0.4, 0.8}}, {"shear_modulus", 2.0}, {"inner_fraction", 0.25}};
  const ProblemSpec spec = parse_problem(p);
  const ProblemSolution s = solve_problem(spec);
  const CrackTipIntensity& t = only_tip(s);
  REQUIRE(t.intensity.rings.size() == 2);
  CHECK(t.intensity.rings[1].inner_radius == Approx(0.2));
  // The exact field has μ = 1, the post-processing is told μ = 2: K_III doubles.
  CHECK(std::abs(t.intensity.k - 2.0) < 0.02);
  const ProblemSpec again = parse_problem(to_json(spec));
  CHECK(again.output.stress_intensity.radii == std::vector<double>{0.4, 0.8});
  CHECK(*again.output.stress_intensity.shear_modulus == 2.0);
  // No cracks: nothing computed.
  CHECK(solve_problem(parse_problem(json{{"output", {{"vtu", false}}}})).stress_intensity.empty());
}

TEST_CASE("K_III at both tips of the interior crack (benchmark 3) within 0.5 %", "[io][crack][stress_intensity]") {
  const ProblemSolution s = solve_problem(parse_problem(load_json_file(std::string(PUM_SOURCE_DIR) + "/problems/crack_antiplane_interior.json")));
  REQUIRE(s.stress_intensity.size() == 2);
  const double k = std::sqrt(std::numbers::pi * 0.5);
  // The start tip's frame is the end tip's turned by π: K_III changes sign with it.
  for (const CrackTipIntensity& t : s.stress_intensity) {
    const double expected = t.end == CrackEnd::start ? -k : k;
    REQUIRE(t.reference);
    CHECK(*t.reference == Approx(expected));
    CHECK(std::abs(t.intensity.k - expected) < 5e-3 * k);
  }
  CHECK(s.stress_intensity[0].end == CrackEnd::start);
  CHECK(s.stress_intensity[0].intensity.tip.point.x() == Approx(-0.5));
  CHECK(s.stress_intensity[0].intensity.tip.direction.x() == Approx(-1.0));
}

TEST_CASE("benchmark 3 with topological tips: K_III within 0.5 % and the plateau within 0.2 %",
          "[io][crack][stress_intensity]") {
  // problems/crack_antiplane_interior.json (geometric 0.2 on 40²) has its blending layer inside
  // the rings (spread 3.4 %). Topological tips on 60² (3662 DOFs), measured: K_III 1.25406 at both
  // tips (6.0e-4), ring spread 3.2e-4; on 80² 4.7e-4 and 1.1e-5 (docs/results-cracks.md).
  json p = load_json_file(std::string(PUM_SOURCE_DIR) + "/problems/crack_antiplane_interior.json");
  p["nodes"]["n"] = {60, 60};
  p["cracks"][0].erase("tip_radius");
  p["output"]["condition"] = "none";
  const ProblemSolution s = solve_problem(parse_problem(p));
  REQUIRE(s.stress_intensity.size() == 2);
  const double k = std::sqrt(std::numbers::pi * 0.5);
  for (const CrackTipIntensity& t : s.stress_intensity) {
    CHECK(std::abs(std::abs(t.intensity.k) - k) < 1e-3 * k);
    CHECK(t.intensity.spread < 1e-3);
  }
}
