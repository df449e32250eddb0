// Plane linear elasticity (pde.kind "elasticity") through the same path as `pum run`: patch tests
// with every PU that reproduces linears and every essential method, the traction patch test,
// symmetry rollers against the full model, and the energy-norm rates of a smooth manufactured
// field.
#include <catch2/catch.hpp>
#include <cmath>

#include "io/problem_parser.hpp"
#include "io/runner.hpp"
#include "post/convergence_rate.hpp"
#include "problem/build_problem.hpp"
#include "solve_json.hpp"

using namespace pum;
using nlohmann::json;

namespace {

using test::solve;

/// u_x = 0.5 + 2x − 3y, u_y = −1 + x + 0.5y: a constant strain with no body force.
const json linear_displacement = json::array({{{"kind", "linear"}, {"c0", 0.5}, {"c1", 2.0}, {"c2", -3.0}},
                                              {{"kind", "linear"}, {"c0", -1.0}, {"c1", 1.0}, {"c2", 0.5}}});

/// A smooth manufactured field with body force f = −div σ(u) from the exact Hessians.
const json smooth_displacement =
    json::array({{{"kind", "sin_sinh"}}, {{"kind", "exponential"}, {"a", 2.0}, {"centre", {0.3, 0.6}}}});

json elastic(json problem) {
  problem["pde"] = {{"kind", "elasticity"}, {"E", 2.5}, {"nu", 0.3}};
  return problem;
}

double error(const json& r, const char* norm) { return r["errors"][norm].get<double>(); }

}  // namespace

TEST_CASE("elastic patch test: every PU reproducing linears, every essential method", "[convergence][elasticity]") {
  struct Case {
    std::string name;
    json pu, integration, nodes;
    std::vector<std::string> methods;
  };
  const json grid = {{"kind", "grid"}, {"n", {9, 5}}};
  const std::vector<Case> cases = {
      {"FE P1", {{"kind", "fe_hats"}}, json::object(), grid, {"nitsche", "lagrange", "direct"}},
      // Rectangular supports of ρ = 2h align the weights' kinks with the cells (test_poisson.cpp).
      {"MLS n = 1",
       {{"kind", "mls"}, {"order", 1}, {"support", "rectangle"}, {"dilatation", {{"kind", "spacing"}, {"factor", 2.0}}}},
       {{"degree", 20}},
       grid,
       {"nitsche", "lagrange"}},
      // SCNI passes the linear patch test on any node set. Not Nitsche: with Sibson it misses the
      // patch test for Poisson too (L2 5e-3 on a 10 × 6 grid, SCNI or cells), a trace problem of
      // the natural-neighbour gradients on the boundary, not of the elastic terms.
      {"Sibson", {{"kind", "sibson"}}, json::object(),
       json{{"kind", "perturbed"}, {"n", {10, 6}}, {"fraction", 0.3}, {"seed", 3}}, {"lagrange", "direct"}},
  };
  for (const Case& c : cases)
    for (const std::string& method : c.methods) {
      json problem = elastic({{"domain", {{"kind", "rectangle"}, {"box", {{0, 0}, {2, 1}}}}},
                              {"nodes", c.nodes},
                              {"pu", c.pu},
                              {"exact", linear_displacement},
                              {"essential", {{"method", method}}}});
      if (!c.integration.empty()) problem["integration"] = c.integration;
      const json r = solve(problem);
      INFO(c.name << ", " << method << ": " << r["errors"].dump());
      CHECK(r["weak_form"] == "elasticity(plane_strain, E=2.5, nu=0.3)");
      CHECK(error(r, "l2") < 1e-10);
      CHECK(error(r, "energy") < 1e-10);
    }
}

// Penalty is consistent only as α → ∞: the missing traction term leaves an error O(1/α).
TEST_CASE("elastic patch test with a penalty: the error falls like 1/α", "[convergence][elasticity]") {
  json problem = elastic({{"domain", {{"kind", "rectangle"}, {"box", {{0, 0}, {2, 1}}}}},
                          {"nodes", {{"kind", "grid"}, {"n", {9, 5}}}},
                          {"pu", {{"kind", "fe_hats"}}},
                          {"exact", linear_displacement}});
  std::vector<double> energy;
  for (double alpha : {1e6, 1e8, 1e10}) {
    problem["essential"] = {{"method", "penalty"}, {"penalty", alpha}};
    energy.push_back(error(solve(problem), "energy"));
  }
  INFO("energy errors at α = 1e6, 1e8, 1e10: " << energy[0] << ", " << energy[1] << ", " << energy[2]);
  // Measured: 3.30e-7, 3.30e-9, 3.30e-11.
  CHECK(energy[0] < 1e-6);
  CHECK(energy[1] == Approx(1e-2 * energy[0]).epsilon(0.01));
  CHECK(energy[2] == Approx(1e-2 * energy[1]).epsilon(0.01));
}

// Uniaxial tension σxx = 1 on the right edge, rollers on the left (u_x = 0) and bottom (u_y = 0):
// the exact field is linear, u_x = (1 − ν²)x/E, u_y = −ν(1 + ν)y/E in plane strain, and the
// stress is uniform. Given as data (not "exact"), so the traction and the rollers are tested.
TEST_CASE("elastic traction patch test: a uniform traction gives a uniform stress", "[convergence][elasticity]") {
  const double E = 2.5, nu = 0.3;
  const std::string method = GENERATE("nitsche", "lagrange", "direct");
  const json pu = method == "direct" ? json{{"kind", "fe_hats"}}
                                     : json{{"kind", "mls"}, {"order", 1}, {"support", "rectangle"},
                                            {"dilatation", {{"kind", "spacing"}, {"factor", 2.0}}}};
  json problem = elastic({{"domain", {{"kind", "rectangle"}, {"box", {{0, 0}, {2, 1}}}}},
                          {"nodes", {{"kind", "grid"}, {"n", {9, 5}}}},
                          {"pu", pu},
                          {"exact", json::array({{{"kind", "linear"}, {"c0", 0.0}, {"c1", (1 - nu * nu) / E}, {"c2", 0.0}},
                                                 {{"kind", "linear"}, {"c0", 0.0}, {"c1", 0.0}, {"c2", -nu * (1 + nu) / E}}})},
                          {"source", 0},
                          {"boundary", {{{"part", "left"}, {"kind", "dirichlet"}, {"fix", "x"}, {"value", 0}},
                                        {{"part", "bottom"}, {"kind", "dirichlet"}, {"fix", "y"}, {"value", 0}},
                                        {{"part", "right"}, {"kind", "neumann"}, {"value", {1.0, 0.0}}},
                                        {{"part", "top"}, {"kind", "neumann"}, {"value", 0}}}},
                          {"essential", {{"method", method}}}});
  if (method != "direct") problem["integration"] = {{"degree", 20}};
  const json r = solve(problem);
  INFO(method << ": " << r["errors"].dump());
  CHECK(error(r, "l2") < 1e-10);
  CHECK(error(r, "energy") < 1e-10);
}

// A load symmetric about x = 0 on [−1, 1] × [0, 1] (clamped bottom, traction on top, body force
// odd in x for u_x) and the right half with rollers u_x = 0 on x = 0: on Q1 elements (mirror
// symmetric, unlike the P1 diagonals) with direct imposition the full model's discrete solution is
// symmetric, so its right half solves the half model's equations: the nodal values agree to
// round-off.
TEST_CASE("elastic symmetry rollers: the half model equals the full model", "[convergence][elasticity]") {
  const std::string method = GENERATE("direct", "nitsche", "lagrange");
  const json load = {{"source", {"x", "-0.5"}}};
  const auto model = [&](double x0, Index nx, bool rollers) {
    json boundary = {{{"part", "bottom"}, {"kind", "dirichlet"}, {"value", 0}},
                     {{"part", "top"}, {"kind", "neumann"}, {"value", {"0.2*x", "1 + x^2"}}},
                     {{"part", "right"}, {"kind", "neumann"}, {"value", 0}}};
    boundary.push_back(rollers ? json{{"part", "left"}, {"kind", "dirichlet"}, {"fix", "x"}, {"value", 0}}
                               : json{{"part", "left"}, {"kind", "neumann"}, {"value", 0}});
    json problem = elastic({{"domain", {{"kind", "rectangle"}, {"box", {{x0, 0}, {1, 1}}}}},
                            {"nodes", {{"kind", "grid"}, {"n", {nx, 9}}}},
                            {"pu", {{"kind", "fe_hats"}, {"element", "q1_quadrilateral"}}},
                            {"exact", nullptr},
                            {"source", load["source"]},
                            {"boundary", boundary},
                            {"essential", {{"method", method}}},
                            {"output", {{"vtu", false}, {"condition", "none"}}}});
    return solve_problem(parse_problem(problem));
  };
  const ProblemSolution full = model(-1.0, 17, false), half = model(0.0, 9, true);
  const PartitionOfUnity& full_pu = full.built.discretisation.space->pu();
  const PartitionOfUnity& half_pu = half.built.discretisation.space->pu();
  double difference = 0.0, size = 0.0, mirror = 0.0;
  for (Index i = 0; i < half_pu.node_count(); ++i) {
    // The full grid's nodes: (x0 + 2k/16, l/8); the half grid's (k/8, l/8) is full node 8 + k in its row.
    const Vec2 x = half_pu.node(i);
    const Index k = std::lround(x.x() * 8.0), l = std::lround(x.y() * 8.0);
    const Index right = l * 17 + 8 + k, left = l * 17 + 8 - k;
    REQUIRE((full_pu.node(right) - x).norm() < 1e-14);
    for (int c = 0; c < 2; ++c) {
      difference = std::max(difference, std::abs(full.result.coefficients(right, c) - half.result.coefficients(i, c)));
      size = std::max(size, std::abs(full.result.coefficients(right, c)));
    }
    // The full model's symmetry: u_x odd, u_y even in x.
    mirror = std::max({mirror, std::abs(full.result.coefficients(right, 0) + full.result.coefficients(left, 0)),
                       std::abs(full.result.coefficients(right, 1) - full.result.coefficients(left, 1))});
  }
  INFO(method << ": max nodal difference " << difference << " of max |u| " << size << ", mirror defect " << mirror);
  CHECK(size > 0.1);
  if (method == "direct") CHECK(mirror < 1e-12 * size);
  // Direct and the multipliers (piecewise linear on the Q1 trace's own pieces) fix u_x = 0 at
  // the nodes of x = 0: the same discrete equations. Nitsche's weak rollers: 2.4e-5 measured.
  CHECK(difference < (method == "nitsche" ? 1e-4 : 1e-10) * size);
}

// Energy-norm rates of the smooth manufactured field (Dirichlet all round, Nitsche for MLS, direct
// for the hats): 1 for FE P1, 2 (or better) for MLS n = 2, fitted over three refinements.
TEST_CASE("elastic h-convergence: energy rates of FE P1 and MLS n = 2", "[convergence][elasticity]") {
  const auto rate = [](const json& pu, const std::vector<Index>& per_side) {
    std::vector<double> h, energy;
    for (Index n : per_side) {
      const json r = solve(elastic({{"nodes", {{"kind", "grid"}, {"n", {n, n}}}}, {"pu", pu}, {"exact", smooth_displacement}}));
      h.push_back(1.0 / double(n - 1));
      energy.push_back(error(r, "energy"));
      UNSCOPED_INFO("n = " << n << ": energy " << energy.back());
    }
    const double fitted = fit_rate(h, energy);
    UNSCOPED_INFO(pu.dump() << ": energy errors " << energy[0] << ", " << energy[1] << ", " << energy[2] << ", rate " << fitted);
    return fitted;
  };
  const double fe = rate({{"kind", "fe_hats"}}, {9, 17, 33});
  CHECK(fe == Approx(1.0).margin(0.08));
  const double mls = rate({{"kind", "mls"}, {"order", 2}}, {9, 17, 33});
  // On grids MLS n = 2 converges faster than h²: 2.37, as the H1 error of Poisson on the same
  // grids (1.1e-2, 2.2e-3, 4.1e-4: 2.37).
  CHECK(mls >= 1.9);
  CHECK(mls <= 2.6);
}

namespace {

/// u_h at x, both components.
Vec2 displacement_at(const ProblemSolution& s, const Vec2& x) {
  const ApproximationSpace& space = *s.built.discretisation.space;
  ShapeEvaluation e;
  space.evaluate(x, Derivatives::values, e);
  return {space.value(s.result.coefficients.col(0), e), space.value(s.result.coefficients.col(1), e)};
}

}  // namespace

// A crack through the whole plate (y = 0.6, off the grid lines) splits it in two; the exact field
// is the uniaxial state σxx = s of both pieces with the upper one moved rigidly by (0, 0.2), so its
// faces are traction-free. The shifted Heaviside functions in each component, with FE P1 on the
// cut cells, reproduce it to round-off. Rollers u_x = 0 on the left, u_y prescribed on the bottom
// and the top, the traction (s, 0) on the right.
TEST_CASE("elastic crack: the Heaviside enrichment per component reproduces a jump", "[convergence][elasticity]") {
  const double E = 2.5, nu = 0.3, s = 1.5;
  const double a = s * (1 - nu * nu) / E, b = s * nu * (1 + nu) / E, jump = 0.2;
  json problem = elastic({{"domain", {{"kind", "rectangle"}, {"box", {{0, 0}, {2, 1}}}}},
                          {"nodes", {{"kind", "grid"}, {"n", {9, 5}}}},
                          {"pu", {{"kind", "fe_hats"}}},
                          {"cracks", {{{"points", {{0.0, 0.6}, {2.0, 0.6}}}}}},
                          {"exact", nullptr},
                          {"source", 0},
                          {"boundary", {{{"part", "left"}, {"kind", "dirichlet"}, {"fix", "x"}, {"value", 0}},
                                        {{"part", "bottom"}, {"kind", "dirichlet"}, {"fix", "y"}, {"value", 0}},
                                        {{"part", "top"}, {"kind", "dirichlet"}, {"fix", "y"}, {"value", -b + jump}},
                                        {{"part", "right"}, {"kind", "neumann"}, {"value", {s, 0.0}}}}},
                          {"essential", {{"method", "nitsche"}}},
                          {"output", {{"vtu", false}, {"condition", "none"}}}});
  const ProblemSolution solution = solve_problem(parse_problem(problem));
  CHECK(solution.built.enriched_nodes == 18);  // the two node rows either side of the crack
  double worst = 0.0;
  for (const double x : {0.1, 0.55, 1.3, 1.95})
    for (const double y : {0.05, 0.4, 0.59, 0.61, 0.7, 0.99}) {
      const Vec2 u = displacement_at(solution, Vec2(x, y));
      const Vec2 exact(a * x, -b * y + (y > 0.6 ? jump : 0.0));
      worst = std::max(worst, (u - exact).norm());
    }
  INFO("largest |u_h − u| at the sample points: " << worst);
  CHECK(worst < 1e-10);
}

// An edge crack (y = 0, x ≤ 0) in [−0.5, 0.5]² under tension σyy = ±1 on the top and the bottom,
// the right side clamped: the elastic tip functions (the default for pde.kind elasticity) give the
// opening its √r profile near the tip, COD(4r)/COD(r) = 2 for r → 0; with the jump alone the
// crack closes over the last (not completely cut) supports and the profile is not √r. Q1 elements
// keep the mesh mirror symmetric about the crack, so u_y is odd in y.
TEST_CASE("elastic crack: the four tip functions give the √r opening", "[convergence][elasticity]") {
  json problem = elastic({{"domain", {{"kind", "rectangle"}, {"box", {{-0.5, -0.5}, {0.5, 0.5}}}}},
                          {"nodes", {{"kind", "grid"}, {"n", {20, 20}}}},
                          {"pu", {{"kind", "fe_hats"}, {"element", "q1_quadrilateral"}}},
                          {"cracks", {{{"points", {{-0.5, 0.0}, {0.0, 0.0}}}, {"tip_radius", 0.1}}}},
                          {"exact", nullptr},
                          {"source", 0},
                          {"boundary", {{{"part", "right"}, {"kind", "dirichlet"}, {"value", 0}},
                                        {{"part", "top"}, {"kind", "neumann"}, {"value", {0.0, 1.0}}},
                                        {{"part", "bottom"}, {"kind", "neumann"}, {"value", {0.0, -1.0}}},
                                        {{"part", "left"}, {"kind", "neumann"}, {"value", 0}}}},
                          {"essential", {{"method", "nitsche"}}},
                          {"output", {{"vtu", false}, {"condition", "none"}}}});
  const bool tip = GENERATE(true, false);
  if (!tip) problem["enrichment"] = {{"functions", {{{"kind", "heaviside"}}}}};
  const ProblemSolution solution = solve_problem(parse_problem(problem));
  const json echo = to_json(parse_problem(problem));
  if (tip) CHECK(echo["enrichment"]["functions"][1]["functions"] == "elastic");
  const auto opening = [&](double r) {
    const double above = displacement_at(solution, Vec2(-r, 1e-9)).y(), below = displacement_at(solution, Vec2(-r, -1e-9)).y();
    return above - below;
  };
  const double r = 0.0025, near = opening(r), far = opening(4 * r);
  // Mirror symmetry of the load: u_y is odd in y, so the faces open by twice u_y(−r, 0⁺).
  const double above = displacement_at(solution, Vec2(-r, 1e-9)).y();
  INFO((tip ? "tip functions" : "jump alone") << ": COD(" << r << ") = " << near << ", COD(" << 4 * r << ") = " << far
                                               << ", ratio " << far / near);
  if (tip) {
    CHECK(near > 0.0);
    CHECK(std::abs(near - 2.0 * above) <= 1e-6 * near);
    CHECK(far / near == Approx(2.0).epsilon(0.04));
  } else {
    // Measured: COD 3e-9 at both radii (the load opens the crack by ~0.15 there with the tip functions).
    CHECK(std::abs(near) < 1e-6);
    CHECK(std::abs(far) < 1e-6);
  }
}
