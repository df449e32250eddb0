// FE P1 hats on unstructured meshes through the pipeline (pu.mesh): the linear patch test on
// generated and Gmsh meshes, h-convergence on an L-shape with a hole, Neumann data on a mesh, and
// the mesh errors that appear only when the mesh is made (exit 2 like the parser's).
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include "core/errors.hpp"
#include "io/problem_parser.hpp"
#include "io/runner.hpp"
#include "post/convergence_rate.hpp"
#include "solve_json.hpp"

using namespace pum;
using nlohmann::json;

namespace {

using test::solve;

const json linear_exact = {{"kind", "linear"}, {"c0", 0.5}, {"c1", 2.0}, {"c2", -3.0}};
const json l_shape = json::parse(R"({"kind": "polygon", "outer": [[-1, -1], [0, -1], [0, 0], [1, 0], [1, 1], [-1, 1]]})");
const json l_shape_with_hole = json::parse(R"({"kind": "polygon", "outer": [[-1, -1], [0, -1], [0, 0], [1, 0], [1, 1], [-1, 1]],
    "holes": [[[-0.6, 0.2], [-0.3, 0.2], [-0.3, 0.5], [-0.6, 0.5]]]})");

json generated(double size) {
  return {{"kind", "fe_hats"}, {"mesh", {{"kind", "generated"}, {"size", size}}}};
}

}  // namespace

TEST_CASE("patch test: FE hats on generated and Gmsh meshes reproduce a linear solution", "[convergence][mesh]") {
  const json gmsh = {{"kind", "fe_hats"},
                     {"mesh", {{"kind", "gmsh"}, {"file", std::string(PUM_SOURCE_DIR) + "/tests/data/l_shape.msh"}}}};
  for (const json& pu : {generated(0.2), gmsh}) {
    for (const char* boundary : {"all dirichlet", "neumann on the outer edges 3-4"}) {
      json problem = {{"domain", l_shape}, {"pu", pu}, {"exact", linear_exact}};
      if (std::string(boundary) != "all dirichlet")
        problem["boundary"] = {{{"part", "all"}}, {{"part", "edge:3-4"}, {"kind", "neumann"}}};
      const json r = solve(problem);
      INFO(pu.dump() << ", " << boundary << ": " << r["errors"].dump());
      CHECK(r["errors"]["l2"].get<double>() < 1e-12);
      CHECK(r["errors"]["h1"].get<double>() < 1e-12);
    }
  }
}

TEST_CASE("h-convergence of FE P1 on generated meshes of an L-shape with a hole", "[convergence][mesh]") {
  // A smooth bump (no corner singularity in u): the rates are the P1 rates 2 and 1, fitted
  // against the size bound h over three halvings.
  std::vector<double> h, l2, h1;
  for (double size : {0.2, 0.1, 0.05, 0.025}) {
    const json problem = {{"domain", l_shape_with_hole},
                          {"pu", generated(size)},
                          {"exact", {{"kind", "exponential"}, {"a", 2.0}, {"centre", {0.2, 0.3}}}}};
    const json r = solve(problem);
    h.push_back(size);
    l2.push_back(r["errors"]["l2"].get<double>());
    h1.push_back(r["errors"]["h1"].get<double>());
    UNSCOPED_INFO("size " << size << ": dofs " << r["dofs"] << ", l2 " << l2.back() << ", h1 " << h1.back());
  }
  const double rl2 = fit_rate(h, l2), rh1 = fit_rate(h, h1);
  INFO("fitted rates: l2 " << rl2 << ", h1 " << rh1);
  CHECK(rl2 == Approx(2.0).margin(0.15));
  CHECK(rh1 == Approx(1.0).margin(0.1));
}

TEST_CASE("mesh errors that appear when the mesh is made exit 2 with the path", "[convergence][mesh]") {
  const auto error_of = [](const json& problem) {
    try {
      run_problem(parse_problem(problem));
    } catch (const InputError& e) {
      return std::pair<std::string, std::string>(e.path(), e.what());
    }
    return std::pair<std::string, std::string>("none", "");
  };
  const std::string v2 = "/tmp/pum_test_gmsh_v2.msh";
  std::ofstream(v2) << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  auto [path, what] = error_of({{"domain", l_shape}, {"pu", {{"kind", "fe_hats"}, {"mesh", {{"kind", "gmsh"}, {"file", v2}}}}}});
  CHECK(path == "pu.mesh.file");
  CHECK_THAT(what, Catch::Contains("expected Gmsh format 4 ASCII"));
  // The committed L-shape mesh on the unit square: another shape than the domain.
  std::tie(path, what) = error_of(
      {{"pu", {{"kind", "fe_hats"},
               {"mesh", {{"kind", "gmsh"}, {"file", std::string(PUM_SOURCE_DIR) + "/tests/data/l_shape.msh"}}}}}});
  CHECK(path == "pu.mesh.file");
  CHECK_THAT(what, Catch::Contains("covers an area of 3"));
}

TEST_CASE("graded meshes restore the optimal rate of the corner singularity", "[convergence][mesh]") {
  // u = r^{2/3} sin(2θ/3) about the re-entrant corner: uniform meshes converge in H1 like
  // N^{−1/3} (h^{2/3}); refine_near the corner (size/20 at the corner within 0.5) gives ≈ N^{−1/2},
  // the rate of a smooth solution. Measured over size 0.2 .. 0.025: 0.32 and 0.47 (docs/results-fe-mesh.md).
  const auto h1_dof_rate = [](bool graded) {
    std::vector<double> dofs, h1;
    for (double size : {0.2, 0.1, 0.05}) {
      json mesh = {{"kind", "generated"}, {"size", size}};
      if (graded) mesh["refine_near"] = {{{"point", {0, 0}}, {"size", size / 20}, {"radius", 0.5}}};
      const json r = solve({{"domain", l_shape}, {"pu", {{"kind", "fe_hats"}, {"mesh", mesh}}},
                            {"exact", {{"kind", "corner_singular"}}}});
      dofs.push_back(r["dofs"].get<double>());
      h1.push_back(r["errors"]["h1"].get<double>());
    }
    return -fit_dof_rate(dofs, h1).slope;
  };
  const double uniform = h1_dof_rate(false), graded = h1_dof_rate(true);
  INFO("H1 rate per DOF: uniform " << uniform << ", graded " << graded);
  CHECK(uniform == Approx(1.0 / 3.0).margin(0.05));
  CHECK(graded >= 0.43);
}
