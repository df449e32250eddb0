// Why the growth plate's system is near-singular (docs/results-growth.md, "Conditioning of the
// growth plate"): the geometric tip enrichment (every node within tip_radius of the tip gets the
// four branch functions) on supports of size h far from the tip. There the branch functions are
// smooth on the support, nearly affine: with φ_i, the node's five functions span little more than
// φ_i·{1, x, y}, and the last of them is left with a relative residual of ~1e-6 against the
// others. Diagonal scaling does not see this (κ of D^-½KD^-½ ≥ 1/residual²); the per-node
// orthonormalisation (space/local_orthonormalisation.hpp) removes it without dropping a function,
// so the span and K_I, K_II stay the same to round-off.
// The plate: the edge crack of problems/growth_edge_crack.json (half the height), coarse (0.1)
// except a patch of size 0.004 at distance 0.12 from the tip, inside tip_radius 0.2 (r/h ≈ 30; on
// the growth plate of the docs r/h ≈ 18 at the nodes with the smallest residuals).
#include <catch2/catch.hpp>

#include "io/problem_parser.hpp"
#include "io/runner.hpp"

using namespace pum;
using nlohmann::json;

namespace {

json tip_patch_plate(bool orthonormalise) {
  json p = {{"domain", {{"kind", "polygon"}, {"outer", {{0, -0.5}, {1, -0.5}, {1, -0.01}, {1, 0.01}, {1, 0.5}, {0, 0.5}}}}},
            {"pu", {{"kind", "fe_hats"},
                    {"mesh", {{"kind", "generated"},
                              {"size", 0.1},
                              {"refine_near", {{{"point", {0.42, 0.0}}, {"size", 0.004}, {"radius", 0.04}}}}}}}},
            {"enrichment", {{"dependencies", {{"detect", "local"}}}}},
            {"pde", {{"kind", "elasticity"}}},
            {"cracks", {{{"points", {{0, 0}, {0.3, 0}}}, {"tip_radius", 0.2}}}},
            {"exact", nullptr},
            {"source", 0},
            {"boundary", {{{"part", "edge:2"}, {"kind", "dirichlet"}, {"value", 0}},
                          {{"part", "edge:0"}, {"kind", "neumann"}, {"value", {0, -1}}},
                          {{"part", "edge:4"}, {"kind", "neumann"}, {"value", {0, 1}}}}},
            {"essential", {{"method", "nitsche"}}},
            {"output", {{"vtu", false}, {"condition", "dense"}}}};
  if (orthonormalise) p["enrichment"]["dependencies"]["orthonormalise"] = true;
  return p;
}

}  // namespace

TEST_CASE("geometric tip enrichment on small supports far from the tip: near-singular, cured per node",
          "[io][crack][conditioning]") {
  const json plain = run_problem(parse_problem(tip_patch_plate(false)));
  const json ortho = run_problem(parse_problem(tip_patch_plate(true)));
  INFO("condition " << plain["condition"] << " -> " << ortho["condition"]);
  // Measured 6.8e11 (564 DOFs, dense eigenvalues of the scaled system): the local check keeps the
  // nearly dependent branch function (its residual is above the tolerance 1e-6), so it stays.
  CHECK(plain["condition"].get<double>() > 1e11);
  CHECK(plain["dependencies"]["dependent"] == 0);
  // The cause lies inside single nodes' blocks: their smallest relative singular value (3.3e-6).
  const json& o = ortho["orthonormalisation"];
  CHECK(o["dropped"] == 0);
  CHECK(o["smallest_kept"].get<double>() < 1e-5);
  // Orthonormalised: 6.2e6, the same DOFs, and the same stress intensity factors to round-off
  // (measured 1.2e-14 relative for K_I, 1.3e-15 absolute for K_II).
  CHECK(ortho["condition"].get<double>() < 1e7);
  CHECK(ortho["dofs"] == plain["dofs"]);
  const json& a = plain["stress_intensity"][0];
  const json& b = ortho["stress_intensity"][0];
  CHECK(b["k_i"].get<double>() == Approx(a["k_i"].get<double>()).epsilon(1e-10));
  CHECK(std::abs(b["k_ii"].get<double>() - a["k_ii"].get<double>()) < 1e-10);
}
