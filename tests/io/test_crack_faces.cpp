// Neumann data on crack faces ("crack:K", issue 11): points on both faces, each a hair off the
// crack with its side's outward normal, the piece at the tip mapped so that √r is integrated
// exactly. The antiplane edge crack with the exact field u = 1 + 2x + 3y, continuous across the
// crack but with ∂u/∂n = ∓3 on the faces: u is in the space, so with the faces' data the Galerkin
// solution is u to round-off; traction-free faces (the default) miss it by O(1).
#include <catch2/catch.hpp>

#include "io/problem_parser.hpp"
#include "post/convergence_rate.hpp"
#include "problem/build_problem.hpp"

using namespace pum;
using nlohmann::json;

namespace {

json linear_field_with_crack(Index n, bool face_data) {
  json boundary = {{{"part", "all"}}};
  if (face_data) boundary.push_back({{"part", "crack:0"}, {"kind", "neumann"}, {"value", "exact"}});
  return {{"domain", {{"kind", "rectangle"}, {"box", {{-1, -1}, {1, 1}}}}},
          {"nodes", {{"n", {n, n}}}},
          {"pu", {{"kind", "fe_hats"}}},
          {"cracks", {{{"points", {{-1, 0}, {0, 0}}}, {"tip_radius", 0.3}}}},
          {"exact", {{"kind", "linear"}, {"c0", 1}, {"c1", 2}, {"c2", 3}}},
          {"boundary", boundary},
          {"output", {{"vtu", false}, {"condition", "none"}, {"stress_intensity", false}}}};
}

}  // namespace

TEST_CASE("crack faces: Neumann data make a field with face tractions exact", "[io][crack][faces]") {
  // 11 × 11 hats: the crack runs along element edges, so the traces on the faces are polynomial
  // between the grid lines where the rule cuts. Measured: energy error 2.6e-8 with the data (the
  // tip cells' quadrature and κ of geometric enrichment; 2.6e-10 topological),
  // 0.31 without.
  const ProblemSolution with = solve_problem(parse_problem(linear_field_with_crack(11, true)));
  REQUIRE(with.result.errors);
  CHECK(with.result.errors->energy < 1e-7);
  const ProblemSolution without = solve_problem(parse_problem(linear_field_with_crack(11, false)));
  REQUIRE(without.result.errors);
  CHECK(without.result.errors->energy > 0.1);
}

TEST_CASE("crack faces: through P1 elements the face rule converges", "[io][crack][faces]") {
  // n even: the crack crosses the P1 diagonals, kinks of the hats' traces inside the pieces the
  // rule does not cut at (only at the background grid's lines): a quadrature error of rate 1 in the
  // energy norm, FE P1's own rate. Measured 1.08e-3, 5.64e-4, 2.80e-4 (rate 0.99).
  std::vector<double> dofs, errors;
  for (const Index n : {10, 20, 40}) {
    const ProblemSolution s = solve_problem(parse_problem(linear_field_with_crack(n, true)));
    REQUIRE(s.result.errors);
    dofs.push_back(double(s.built.discretisation.space->dof_count()));
    errors.push_back(s.result.errors->energy);
  }
  CHECK(fit_dof_rate(dofs, errors).rate_h > 0.95);
  CHECK(errors.back() < 3.5e-4);
}

TEST_CASE("crack faces: echo and errors", "[io][crack][faces]") {
  const json problem = linear_field_with_crack(11, true);
  const json once = to_json(parse_problem(problem));
  CHECK(to_json(parse_problem(once)) == once);
  json dirichlet = problem;
  dirichlet["boundary"][1] = {{"part", "crack:0"}, {"kind", "dirichlet"}};
  CHECK_THROWS_WITH(parse_problem(dirichlet), Catch::Contains("crack faces take Neumann data only"));
}
