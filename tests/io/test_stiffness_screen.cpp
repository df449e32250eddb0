// The stiffness screen (issue 15 item 4; DependencyHandling::stiffness_screen, the default): where
// the exact dependency check would begin with a screen that may pass, the solve's Cholesky factor
// of K decides first. These runs compare the default with "screen": "auto" (the exact L2 check,
// the default before) on the same problem: the same solution wherever the stiffness screen
// passes (it removes nothing, and neither does the exact check there), the same dependent set
// where it fails (the exact check then runs), and with "perturb" no check at all.
#include <catch2/catch.hpp>

#include "io/problem_parser.hpp"
#include "io/runner.hpp"

using namespace pum;
using nlohmann::json;

namespace {

json with_screen(json problem, const json& screen) {
  problem["enrichment"]["dependencies"]["screen"] = screen;
  return problem;
}

json edge_crack(json pu, Index n) {
  return {{"domain", {{"kind", "rectangle"}, {"box", {{-1, -1}, {1, 1}}}}},
          {"nodes", {{"n", {n, n}}}},
          {"pu", pu},
          {"cracks", {{{"points", {{-1, 0}, {0, 0}}}}}},
          {"enrichment",
           {{"functions",
             {{{"kind", "heaviside"}, {"crack", 0}},
              {{"kind", "crack_tip"}, {"crack", 0}, {"blending", "cutoff"}, {"cutoff_radii", {0, 1}}}}}}},
          {"exact", {{"kind", "crack_antiplane"}, {"tip", {0, 0}}, {"direction", 0}, {"k_iii", 1}, {"mu", 1}}},
          {"output", {{"vtu", false}}}};
}

double relative_difference(const json& a, const json& b, const char* norm) {
  const double x = a["errors"][norm].get<double>(), y = b["errors"][norm].get<double>();
  return std::abs(x - y) / std::abs(y);
}

}  // namespace

TEST_CASE("stiffness screen: crack spaces without dependencies are solved once, as by the exact check",
          "[io][dependency][stiffness]") {
  const json problem = GENERATE(edge_crack({{"kind", "fe_hats"}}, 10), edge_crack({{"kind", "mls"}, {"order", 2}}, 6));
  INFO(problem["pu"].dump());
  const json fast = run_problem(parse_problem(problem));
  const json exact = run_problem(parse_problem(with_screen(problem, "auto")));
  const json& d = fast["dependencies"];
  CHECK(d["screen"] == "stiffness");
  CHECK(d["method"] == "stiffness");
  CHECK(d["dependent"] == 0);
  const json& s = d["stiffness_screen"];
  CHECK(s["passed"] == true);
  // Measured 1.0e-2 (FE P1, 10²) and 2.2e-2 (MLS 2, 6²): far above the floor 100·tolerance².
  CHECK(s["smallest_relative_pivot"].get<double>() >= s["floor"].get<double>());
  CHECK(s["floor"].get<double>() == Approx(100 * 1e-12).epsilon(1e-12));
  CHECK(s["dof"].get<Index>() >= 0);
  CHECK(s["dof"].get<Index>() < fast["dofs"].get<Index>());
  CHECK(exact["dependencies"]["screen"] == "passed");
  CHECK(exact["dependencies"]["dependent"] == 0);
  CHECK(!exact["dependencies"].contains("stiffness_screen"));
  // One K, one CHOLMOD solve each: the same solution to round-off.
  CHECK(relative_difference(fast, exact, "energy") <= 1e-12);
  CHECK(relative_difference(fast, exact, "l2") <= 1e-12);
}

TEST_CASE("stiffness screen: a duplicated function fails it, and the exact check removes what it removes by default",
          "[io][dependency][stiffness]") {
  // Polynomial and harmonic degree 2 on the 3 × 3 nodes of a box: the harmonic functions lie in
  // the polynomials' span, so every such node duplicates 4 of its functions (36, found by the
  // local check); K is singular and CHOLMOD stops.
  const json box = {{"kind", "box"}, {"box", {{0.3, 0.3}, {0.7, 0.7}}}};
  const json problem = {{"nodes", {{"n", {9, 9}}}},
                        {"enrichment",
                         {{"functions",
                           {{{"kind", "polynomial"}, {"degree", 2}, {"where", box}},
                            {{"kind", "harmonic"}, {"degree", 2}, {"where", box}}}}}},
                        {"output", {{"vtu", false}}}};
  const json fast = run_problem(parse_problem(problem));
  const json exact = run_problem(parse_problem(with_screen(problem, "auto")));
  const json& s = fast["dependencies"]["stiffness_screen"];
  CHECK(s["passed"] == false);
  CHECK(s["reason"].get<std::string>().find("CHOLMOD: not positive definite") == 0);
  CHECK(s["smallest_relative_pivot"].is_null());
  CHECK(fast["dependencies"]["method"] == "exact");
  CHECK(fast["dependencies"]["dependent"] == 36);
  CHECK(fast["dependencies"]["dependent"] == exact["dependencies"]["dependent"]);
  const auto dofs = [](const json& r) {
    std::vector<Index> d;
    for (const json& f : r["dependencies"]["functions"]) d.push_back(f["dof"].get<Index>());
    return d;
  };
  CHECK(dofs(fast) == dofs(exact));
  CHECK(fast["dependencies"]["removed"] == exact["dependencies"]["removed"]);
  CHECK(relative_difference(fast, exact, "energy") <= 1e-12);
}

TEST_CASE("stiffness screen off: \"perturb\" looks for no dependent set unless the closed form gives it",
          "[io][dependency][stiffness]") {
  // Shepard 5 × 5 × P7 (p_enrichment.json's series): the exact check finds 14 dependent functions
  // (docs/results-enrichment.md) that the perturbed solve does not need; FE P1 × P3 takes the
  // closed form (15), which costs nothing and gives the condition estimate of the independent ones.
  const json shepard = {{"nodes", {{"n", {5, 5}}}},
                        {"pu", {{"kind", "shepard"}, {"support", "rectangle"}, {"weight", {{"kind", "quartic_spline"}}}}},
                        {"integration", {{"cells", {8, 8}}}},
                        {"enrichment",
                         {{"functions", {{{"kind", "polynomial"}, {"degree", 7}}}},
                          {"dependencies", {{"treatment", "perturb"}}}}},
                        {"output", {{"vtu", false}}}};
  const json fast = run_problem(parse_problem(shepard));
  const json exact = run_problem(parse_problem(with_screen(shepard, "auto")));
  CHECK(fast["dependencies"]["screen"] == "perturbed");
  CHECK(fast["dependencies"]["dependent"].is_null());
  CHECK(fast["timings"].value("dependencies", 0.0) == 0.0);
  CHECK(exact["dependencies"]["dependent"] == 14);
  // The perturbed solve does not depend on the check: the same solution, bit for bit.
  CHECK(fast["errors"]["energy"].get<double>() == exact["errors"]["energy"].get<double>());

  json fe = shepard;
  fe["pu"] = {{"kind", "fe_hats"}};
  fe.erase("integration");
  fe["enrichment"]["functions"][0]["degree"] = 3;
  const json closed = run_problem(parse_problem(fe));
  CHECK(closed["dependencies"]["method"] == "closed_form");
  CHECK(closed["dependencies"]["dependent"] == 15);
}

TEST_CASE("treatment \"auto\": a space that shows its dependencies is solved by the perturbation, not searched",
          "[io][dependency][stiffness]") {
  // Sibson × P4 on 9 × 9 nodes (1,215 functions): Sibson reproduces linears, so Σ φ_i (x − x_i) = 0
  // (case (a) of linear_dependency.hpp) and the exact check's dense QR finds 174 dependent
  // functions (measured 1.4 s against a 0.017 s solve). The default solves the semi-definite
  // system by Babuška's perturbation instead: the same u_h (measured 2e-9 relative in the energy
  // error). Below 1,000 functions (Sibson × P3 on 6 × 6 nodes, 360) "auto" removes.
  const json sibson = {{"nodes", {{"n", {9, 9}}}},
                       {"pu", {{"kind", "sibson"}}},
                       {"enrichment", {{"functions", {{{"kind", "polynomial"}, {"degree", 4}}}}}},
                       {"output", {{"vtu", false}}}};
  const json fast = run_problem(parse_problem(sibson));
  json remove = sibson;
  remove["enrichment"]["dependencies"]["treatment"] = "remove";
  const json removed = run_problem(parse_problem(remove));
  CHECK(fast["dofs"] == 1215);
  CHECK(fast["dependencies"]["screen"] == "perturbed");
  CHECK(fast["dependencies"]["treatment"] == "perturb");
  CHECK(fast["dependencies"]["method"] == "none");
  CHECK(fast["dependencies"]["removed"] == 0);
  CHECK(fast.contains("perturbation"));
  CHECK(removed["dependencies"]["treatment"] == "remove");
  CHECK(removed["dependencies"]["removed"] == 174);
  CHECK(relative_difference(fast, removed, "energy") <= 1e-6);
  CHECK(relative_difference(fast, removed, "l2") <= 1e-6);

  json small = sibson;
  small["nodes"]["n"] = {6, 6};
  small["enrichment"]["functions"][0]["degree"] = 3;
  const json below = run_problem(parse_problem(small));
  CHECK(below["dependencies"]["treatment"] == "remove");
  CHECK(below["dependencies"]["removed"] == 69);
  // Asking for the exact check (an explicit screen, or method "exact") keeps the removal.
  json exact = sibson;
  exact["enrichment"]["dependencies"]["screen"] = "auto";
  const json checked = run_problem(parse_problem(exact));
  CHECK(checked["dependencies"]["treatment"] == "remove");
  CHECK(checked["dependencies"]["removed"] == 174);
}
