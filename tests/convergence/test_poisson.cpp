// Patch tests and h-convergence rates of the Galerkin pipeline (issue 3), built from typed
// problems through the same path as `pum run`.
#include <catch2/catch.hpp>
#include <cmath>

#include "io/problem_parser.hpp"
#include "io/runner.hpp"
#include "solve_json.hpp"
#include "post/convergence_rate.hpp"

using namespace pum;
using nlohmann::json;

namespace {

using test::solve;

const json linear_exact = {{"kind", "linear"}, {"c0", 0.5}, {"c1", 2.0}, {"c2", -3.0}};

/// Fitted rates of L2 and H1 errors against h = 1/(n − 1) over the given node counts.
/// fraction > 0: perturbed grids with that fraction instead of grids.
std::pair<double, double> rates(json problem, const std::vector<Index>& per_side, double fraction = 0.0) {
  std::vector<double> h, l2, h1;
  for (Index n : per_side) {
    problem["nodes"] = {{"kind", "grid"}, {"n", {n, n}}};
    if (fraction > 0.0) problem["nodes"] = {{"kind", "perturbed"}, {"n", {n, n}}, {"fraction", fraction}};
    const json r = solve(problem);
    h.push_back(1.0 / double(n - 1));
    l2.push_back(r["errors"]["l2"].get<double>());
    h1.push_back(r["errors"]["h1"].get<double>());
    INFO("n = " << n << " l2 = " << l2.back() << " h1 = " << h1.back());
  }
  const double rl2 = fit_rate(h, l2), rh1 = fit_rate(h, h1);
  INFO("rates: l2 " << rl2 << ", h1 " << rh1);
  return {rl2, rh1};
}

}  // namespace

TEST_CASE("patch test: MLS n = 1 reproduces a linear solution", "[convergence]") {
  // Tensor-product supports of ρ = 2h on a grid align every kink of the cubic-spline weights
  // with the cell edges, so the rational MLS functions are smooth on each cell and the Gauss
  // rule converges to round-off: the test then checks the discretisation, not the quadrature.
  const std::string method = GENERATE("nitsche", "lagrange");
  json problem = {{"domain", {{"kind", "rectangle"}, {"box", {{0, 0}, {2, 1}}}}},
                  {"nodes", {{"kind", "grid"}, {"n", {9, 5}}}},
                  {"pu", {{"kind", "mls"}, {"order", 1}, {"support", "rectangle"}, {"dilatation", {{"kind", "spacing"}, {"factor", 2.0}}}}},
                  {"exact", linear_exact},
                  {"essential", {{"method", method}}},
                  {"integration", {{"degree", 20}}}};
  const json r = solve(problem);
  INFO(method << ": " << r["errors"].dump());
  CHECK(r["errors"]["l2"].get<double>() < 1e-10);
  CHECK(r["errors"]["h1"].get<double>() < 1e-10);
}

// Penalty is inconsistent: the error vanishes only as α → ∞. With a non-interpolating MLS trace
// space the approach is slower than 1/α (traces with tiny boundary mass converge late), so the
// test checks a strict decrease and the level reached, not the rate.
TEST_CASE("patch test: the penalty error falls as the penalty grows", "[convergence]") {
  json problem = {{"domain", {{"kind", "rectangle"}, {"box", {{0, 0}, {2, 1}}}}},
                  {"nodes", {{"kind", "grid"}, {"n", {9, 5}}}},
                  {"pu", {{"kind", "mls"}, {"order", 1}, {"support", "rectangle"}, {"dilatation", {{"kind", "spacing"}, {"factor", 2.0}}}}},
                  {"exact", linear_exact},
                  {"integration", {{"degree", 20}}}};
  std::vector<double> h1;
  for (double alpha : {1e4, 1e6, 1e8}) {
    problem["essential"] = {{"method", "penalty"}, {"penalty", alpha}};
    h1.push_back(solve(problem)["errors"]["h1"].get<double>());
  }
  INFO("H1 errors at α = 1e4, 1e6, 1e8: " << h1[0] << ", " << h1[1] << ", " << h1[2]);
  CHECK(h1[1] < 0.5 * h1[0]);
  CHECK(h1[2] < 0.5 * h1[1]);
  CHECK(h1[2] < 1e-5);
}

TEST_CASE("patch test: FE hats with direct imposition reproduce a linear solution", "[convergence]") {
  const std::string element = GENERATE("p1_triangle", "q1_quadrilateral");
  json problem = {{"nodes", {{"kind", "grid"}, {"n", {7, 6}}}},
                  {"pu", {{"kind", "fe_hats"}, {"element", element}}},
                  {"exact", linear_exact},
                  {"essential", {{"method", "direct"}}}};
  const json r = solve(problem);
  CHECK(r["errors"]["l2"].get<double>() < 1e-12);
  CHECK(r["errors"]["h1"].get<double>() < 1e-12);
}

TEST_CASE("h-convergence of MLS n = 1 and FE P1 on the unit square", "[convergence][slow]") {
  SECTION("MLS n = 1, Nitsche") {
    const auto [l2, h1] = rates({{"pu", {{"kind", "mls"}, {"order", 1}}}}, {5, 9, 17, 33});
    CHECK(l2 >= 1.8);
    CHECK(h1 >= 0.9);
  }
  SECTION("FE P1, direct") {
    const auto [l2, h1] = rates({{"pu", {{"kind", "fe_hats"}, {"element", "p1_triangle"}}}}, {5, 9, 17, 33, 65});
    CHECK(l2 >= 1.9);
    CHECK(h1 >= 0.95);
  }
}

TEST_CASE("h-convergence of MLS n = 2 on the unit square", "[convergence][slow]") {
  const auto [l2, h1] = rates({{"pu", {{"kind", "mls"}, {"order", 2}}}}, {5, 9, 17, 33});
  CHECK(l2 >= 2.7);
  CHECK(h1 >= 1.8);
}

// Natural-neighbour PUs integrate with stabilized conforming nodal integration by default
// (integration.scheme "nodal", Yoo, Moran & Chen 2004), which passes the linear patch test on any
// node set by construction. The background-cell Gauss rule does so only on a grid, where the
// functions are piecewise polynomial on the cells; on 9 × 9 nodes perturbed by 0.3h it left L2 errors of 4.8e-3 (Sibson) and 7.3e-3 (Laplace).
TEST_CASE("patch test: natural-neighbour PUs with direct imposition on a grid", "[convergence]") {
  const std::string kind = GENERATE("sibson", "laplace");
  const std::string scheme = GENERATE("nodal", "cells");
  json problem = {{"nodes", {{"kind", "grid"}, {"n", {9, 7}}}},
                  {"pu", {{"kind", kind}}},
                  {"exact", linear_exact},
                  {"essential", {{"method", "direct"}}},
                  {"integration", {{"scheme", scheme}}}};
  const json r = solve(problem);
  INFO(kind << ", " << scheme << ": " << r["errors"].dump());
  CHECK(r["errors"]["l2"].get<double>() < 1e-10);
  CHECK(r["errors"]["h1"].get<double>() < 1e-10);
}

TEST_CASE("patch test: natural-neighbour PUs with SCNI on perturbed and Halton nodes", "[convergence]") {
  const std::string kind = GENERATE("sibson", "laplace");
  const json nodes = GENERATE(json{{"kind", "perturbed"}, {"n", {12, 9}}, {"fraction", 0.3}, {"seed", 7}},
                              json{{"kind", "perturbed"}, {"n", {10, 10}}, {"fraction", 0.4}, {"seed", 2}},
                              json{{"kind", "halton"}, {"count", 150}, {"boundary_per_edge", 10}});
  json problem = {{"domain", {{"kind", "rectangle"}, {"box", {{-1.0, 0.0}, {1.0, 1.5}}}}},
                  {"nodes", nodes},
                  {"pu", {{"kind", kind}}},
                  {"exact", linear_exact},
                  {"essential", {{"method", "direct"}}}};
  const json r = solve(problem);
  INFO(kind << ", " << nodes.dump() << ": " << r["errors"].dump());
  CHECK(r["errors"]["l2"].get<double>() < 1e-10);
  CHECK(r["errors"]["h1"].get<double>() < 1e-10);
}

// Non-convex domains and holes: the constrained natural-neighbour PU (CNEM) with SCNI on the
// median-dual cells of its constrained triangulation. The rings' vertices become nodes where the
// cloud misses them (even grids, perturbed and Halton nodes). Measured: L2 ≤ 5e-16, H1 ≤ 5e-15.
TEST_CASE("patch test: natural-neighbour PUs on the L-shape and a square with a hole", "[convergence]") {
  const std::string kind = GENERATE("sibson", "laplace");
  const json domain = GENERATE(
      json{{"kind", "polygon"}, {"outer", {{-1, -1}, {0, -1}, {0, 0}, {1, 0}, {1, 1}, {-1, 1}}}},
      json{{"kind", "polygon"}, {"outer", {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}},
           {"holes", {{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}}}},
      json{{"kind", "polygon"}, {"outer", {{-1, -1}, {0, -1}, {0, 0}, {1, 0}, {1, 1}, {-1, 1}}},
           {"holes", {{{-0.7, 0.2}, {-0.3, 0.2}, {-0.3, 0.6}, {-0.7, 0.6}}}}});
  const json nodes = GENERATE(json{{"kind", "grid"}, {"n", {9, 9}}}, json{{"kind", "grid"}, {"n", {8, 8}}},
                              json{{"kind", "perturbed"}, {"n", {12, 12}}, {"fraction", 0.3}, {"seed", 4}},
                              json{{"kind", "halton"}, {"count", 200}, {"boundary_per_edge", 10}});
  json problem = {{"domain", domain},
                  {"nodes", nodes},
                  {"pu", {{"kind", kind}}},
                  {"exact", linear_exact},
                  {"essential", {{"method", "direct"}}}};
  const json r = solve(problem);
  INFO(kind << ", " << domain.dump() << ", " << nodes.dump() << ": " << r["errors"].dump());
  CHECK(r["errors"]["l2"].get<double>() < 1e-10);
  CHECK(r["errors"]["h1"].get<double>() < 1e-10);
}

// Mixed conditions: the Neumann load is integrated on the smoothing cells' own edge points, so
// the divergence identity closes on Γ_N too (background-grid boundary pieces would straddle the
// kinks of ψ at the boundary nodes).
TEST_CASE("patch test: natural-neighbour PUs with SCNI and a Neumann side", "[convergence]") {
  const std::string kind = GENERATE("sibson", "laplace");
  json problem = {{"nodes", {{"kind", "perturbed"}, {"n", {11, 11}}, {"fraction", 0.35}}},
                  {"pu", {{"kind", kind}}},
                  {"exact", linear_exact},
                  {"boundary", {{{"part", "all"}, {"kind", "dirichlet"}}, {{"part", "right"}, {"kind", "neumann"}}}}};
  const json r = solve(problem);
  INFO(kind << ": " << r["errors"].dump());
  CHECK(r["errors"]["l2"].get<double>() < 1e-10);
  CHECK(r["errors"]["h1"].get<double>() < 1e-10);
}

// SCNI (the default for natural-neighbour PUs) on grids and on perturbed grids.
TEST_CASE("h-convergence of Sibson and Laplace PUs", "[convergence][slow]") {
  const std::string kind = GENERATE("sibson", "laplace");
  const double fraction = GENERATE(0.0, 0.3);
  INFO(kind << ", fraction " << fraction);
  const auto [l2, h1] = rates({{"pu", {{"kind", kind}}}}, {5, 9, 17, 33, 65}, fraction);
  INFO("rates: l2 " << l2 << ", h1 " << h1);
  CHECK(l2 >= 1.8);
  CHECK(h1 >= 0.9);
}
