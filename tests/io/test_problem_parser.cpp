// The problem-file parser: malformed files are rejected with their JSON path, defaults are
// resolved as documented, and to_json/parse_problem round-trip exactly.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "core/errors.hpp"
#include "enrichment/corner_singular_enrichment.hpp"
#include "enrichment/polynomial_enrichment.hpp"
#include "io/growth_runner.hpp"
#include "io/json_path.hpp"
#include "io/problem_parser.hpp"

using namespace pum;
using nlohmann::json;

namespace {

const std::string source_dir = PUM_SOURCE_DIR;

/// Expected InputError::path() and a piece of the message for each file in tests/io/malformed/.
struct Malformed {
  std::string path;
  std::string message;
};

const std::map<std::string, Malformed> malformed_files = {
    {"unknown_top_key", {"nodez", "unknown key; allowed keys: description, domain, nodes, pu"}},
    {"crack_outside_domain", {"cracks.0.points.0", "expected a point of the domain"}},
    {"crack_zero_length_segment", {"cracks.0.points.2", "repeats point 1: a zero-length segment"}},
    {"crack_segment_underflow", {"cracks.0.points.1", "is within 1e-12 of the domain's size of point 0"}},
    {"crack_self_intersecting", {"cracks.0.points", "segments 0 and 2 intersect: the polyline intersects itself"}},
    {"cracks_crossing", {"cracks.1.points", "junctions) are not supported"}},
    {"crack_tip_radius_zero", {"cracks.0.tip_radius", "expected a number > 0, got 0"}},
    {"crack_tip_radius_negative", {"enrichment.functions.0.radius", "expected a number > 0, got -0.5"}},
    {"crack_tip_on_boundary", {"enrichment.functions.0.tip", "lies on the domain's boundary"}},
    {"crack_crossing_boundary", {"cracks.0.points", "meet ∂Ω only at its ends"}},
    {"crack_inner_point_on_boundary", {"cracks.0.points.1", "an inner point of the polyline lies on the domain's boundary"}},
    {"crack_face_dirichlet", {"boundary.1.kind", "crack faces take Neumann data only"}},
    {"growth_da_zero", {"growth.da", "expected a number > 0, got 0"}},
    {"growth_paris_c_negative", {"growth.paris.C", "expected a number > 0, got -0.001"}},
    {"growth_unknown_criterion", {"growth.criterion", "expected \"max_hoop_stress\", \"max_energy_release_rate\" or \"local_symmetry\""}},
    {"growth_unknown_step_rule", {"growth.step_rule", "expected \"explicit\" or \"predictor_corrector\", got \"heun\""}},
    {"growth_corrector_iterations_explicit", {"growth.corrector_iterations", "only with step_rule \"predictor_corrector\""}},
    {"growth_corrector_iterations_zero", {"growth.corrector_iterations", "expected an integer 1..10, got 0"}},
    {"growth_predictor_corrector_local_symmetry", {"growth.step_rule", "only with criterion \"max_hoop_stress\" or"}},
    {"elastic_nu_half", {"pde.nu", "expected a Poisson ratio in (-1, 0.5), got 0.5"}},
    {"elastic_nu_minus_one", {"pde.nu", "expected a Poisson ratio in (-1, 0.5), got -1"}},
    {"elastic_nu_half_plane_stress", {"pde.nu", "expected a Poisson ratio in (-1, 0.5), got 0.5"}},
    {"elastic_youngs_zero", {"pde.E", "expected a positive finite Young's modulus, got 0"}},
    {"elastic_williams_nu_mismatch", {"exact.nu", "expected the PDE's Poisson ratio (pde.nu = 0.3) or no \"nu\""}},
    {"elastic_williams_plane_mismatch", {"exact.plane", "expected the PDE's plane condition (pde.plane = \"stress\")"}},
    {"elastic_plane_unknown", {"pde.plane", "expected \"strain\" or \"stress\", got \"plane\""}},
    {"elastic_traction_on_dirichlet", {"boundary.1.part", "a traction on a Dirichlet part"}},
    {"elastic_fix_unknown_component", {"boundary.0.fix", "expected \"x\", \"y\" or \"both\", got \"z\""}},
    {"elastic_fix_two_values", {"boundary.0.value", "for the fixed component u_x alone"}},
    {"elastic_fix_poisson", {"boundary.0.fix", "needs pde.kind \"elasticity\""}},
    {"elastic_fix_neumann", {"boundary.0.fix", "applies to a \"dirichlet\" entry"}},
    {"crack_part_unknown", {"boundary.1.part", "\"crack:1\" names no crack"}},
    {"heaviside_without_cracks", {"enrichment.functions.0.crack", "the problem has no cracks"}},
    {"crack_enrichment_where", {"enrichment.functions.0.where", "(kind is \"heaviside\")"}},
    {"crack_single_point", {"cracks.0.points", "expected a list of >= 2 points"}},
    {"crack_tip_radius_for_none", {"cracks.0.tip_radius", "only meaningful for enrichment auto"}},
    {"exact_crack_mu_zero", {"exact.mu", "expected a number > 0, got 0"}},
    {"crack_constraints_without_cracks", {"pu.crack_constraints", "the problem has no cracks"}},
    {"crack_constraints_mls", {"pu.crack_constraints", "only meaningful for kind sibson or laplace (kind is \"mls\")"}},
    {"crack_constraints_not_boolean", {"pu.crack_constraints", "expected true or false"}},
    {"crack_constraints_direct_edge_crack", {"essential.method", "share a point but not a value"}},
    {"support_criterion_gamma_diffraction", {"pu.support_criterion.gamma", "expected a number >= 1 for diffraction, got 0.5"}},
    {"support_criterion_gamma_transparency", {"pu.support_criterion.gamma", "expected a number >= 2 for transparency, got 1.5"}},
    {"support_criterion_opaque_zero", {"pu.support_criterion.opaque_distance", "expected a number > 0, got 0"}},
    {"support_criterion_near_lift_range", {"pu.support_criterion.near_lift", "expected a number in [0, 1) (a fraction of the support radius), got 1"}},
    {"support_criterion_near_lift_for_diffraction", {"pu.support_criterion.near_lift", "(kind is \"diffraction\")"}},
    {"support_criterion_fe_hats", {"pu.support_criterion", "only meaningful for kind shepard or mls (kind is \"fe_hats\")"}},
    {"support_criterion_sibson", {"pu.support_criterion", "only meaningful for kind shepard or mls (kind is \"sibson\")"}},
    {"support_criterion_rectangle", {"pu.support_criterion", "needs circular supports"}},
    {"support_criterion_gamma_for_visibility", {"pu.support_criterion.gamma", "(kind is \"visibility\")"}},
    {"support_criterion_unknown_kind", {"pu.support_criterion.kind", "got \"opaque\""}},
    {"support_criterion_enlargement_range", {"pu.support_criterion.max_enlargement", "expected a number in [1, 4], got 0.5"}},
    {"support_criterion_without_cracks", {"pu.support_criterion", "the problem has no cracks"}},
    {"support_criterion_domain_boundary_convex", {"pu.support_criterion.domain_boundary", "has no re-entrant corner"}},
    {"order_string", {"pu.order", "expected an integer 0..3, got \"two\""}},
    {"order_out_of_range", {"pu.order", "expected an integer 0..3, got 5"}},
    {"order_for_shepard", {"pu.order", "only meaningful for kind mls (kind is \"shepard\")"}},
    {"unknown_pu_kind", {"pu.kind", "expected \"shepard\", \"mls\", \"fe_hats\", \"sibson\" or \"laplace\", got \"kriging\""}},
    {"direct_with_mls", {"essential.method", "needs an interpolating PU"}},
    {"degenerate_box", {"domain.box", "x0 < x1 and y0 < y1"}},
    {"self_intersecting_polygon", {"domain", ""}},
    {"polygon_without_outer", {"domain.outer", "required for kind \"polygon\""}},
    {"hole_outside", {"domain", ""}},
    {"nodes_n_scalar", {"nodes.n", "expected [nx, ny], each an integer 2..100000, got 11"}},
    {"halton_without_count", {"nodes.count", "required for kind \"halton\""}},
    {"perturbed_fraction", {"nodes.fraction", "expected a number in [0, 0.5), got 0.6"}},
    {"csv_missing_file", {"nodes.file", "cannot open \"data/no-such-nodes.csv\""}},
    {"boundary_unknown_part", {"boundary.0.part", "lefty"}},
    {"boundary_all_neumann", {"boundary", "make at least one part dirichlet"}},
    {"boundary_missing_part", {"boundary.1.part", "required"}},
    {"weight_k_for_cubic", {"pu.weight.k", "only meaningful for kind spline_2k, singular, exponential1 or exponential2"}},
    {"dilatation_negative", {"pu.dilatation.factor", "expected a number in (0, 1000], got -1.0"}},
    {"dependencies_method_word", {"enrichment.dependencies.method", "expected \"auto\" or \"exact\", got \"fast\""}},
    {"dependencies_method_bool", {"enrichment.dependencies.method", "expected \"auto\" or \"exact\", got true"}},
    {"dependencies_screen_word", {"enrichment.dependencies.screen", "expected \"stiffness\", \"auto\", true or false, got \"sometimes\""}},
    {"dilatation_huge", {"pu.dilatation.factor", "expected a number in (0, 1000], got 1e+308"}},
    {"element_for_mls", {"pu.element", "only meaningful for kind fe_hats"}},
    {"fe_hats_halton", {"pu.kind", "nodes.kind \"halton\""}},
    {"fe_mesh_with_nodes", {"nodes", "not allowed with pu.mesh (kind \"generated\")"}},
    {"fe_mesh_size_zero", {"pu.mesh.size", "expected a number > 0, got 0"}},
    {"fe_mesh_angle", {"pu.mesh.min_angle", "in (0, 33.8]"}},
    {"fe_mesh_too_many", {"pu.mesh.size", "more than the limit of 10^6"}},
    {"fe_mesh_refine_outside", {"pu.mesh.refine_near.0.point", "expected a point of the closed domain"}},
    {"fe_mesh_refine_without_radius", {"pu.mesh.refine_near.0.radius", "required"}},
    {"fe_mesh_refine_polyline_short", {"pu.mesh.refine_near.0.polyline", "expected a list of >= 2 points"}},
    {"fe_mesh_refine_polyline_and_point", {"pu.mesh.refine_near.0.polyline", "not both"}},
    {"fe_mesh_refine_polyline_outside", {"pu.mesh.refine_near.0.polyline.1", "expected a point of the closed domain"}},
    {"fe_mesh_refine_polyline_repeat", {"pu.mesh.refine_near.0.polyline.2", "repeats the previous point"}},
    {"fe_mesh_refine_polyline_string", {"pu.mesh.refine_near.0.polyline.0", ""}},
    {"fe_mesh_refine_inner_radius", {"pu.mesh.refine_near.0.inner_radius", "in [0, radius)"}},
    {"fe_mesh_gmsh_missing", {"pu.mesh.file", "cannot open \"data/no-such-mesh.msh\""}},
    {"fe_mesh_q1", {"pu.element", "P1 triangles only"}},
    {"fe_mesh_for_mls", {"pu.mesh", "only meaningful for kind fe_hats"}},
    {"fe_mesh_unknown_kind", {"pu.mesh.kind", "\"structured\", \"generated\" or \"gmsh\", got \"delaunay\""}},
    {"fe_mesh_size_for_gmsh", {"pu.mesh.size", "only meaningful for kind generated"}},
    {"exact_degree_for_sin_sinh", {"exact.degree", "only meaningful for kind polynomial"}},
    {"integration_degree_range", {"integration.degree", "expected an integer 1..30, got 40"}},
    {"integration_nodal_with_mls", {"integration.scheme", "needs a natural-neighbour PU (sibson, laplace); pu.kind is \"mls\""}},
    {"integration_scheme_unknown", {"integration.scheme", "expected \"cells\" or \"nodal\", got \"voronoi\""}},
    {"solver_tolerance_for_cholmod", {"solver.spqr_tolerance", "only meaningful for kind automatic or spqr"}},
    {"output_vtu_string", {"output.vtu", "expected true or false, got \"yes\""}},
    {"output_resolution_small", {"output.resolution", "each an integer 2..10000"}},
    {"pde_unknown_kind", {"pde.kind", "expected \"poisson\", \"reaction_diffusion\", \"helmholtz\" or \"elasticity\", got \"maxwell\""}},
    {"helmholtz_k_zero", {"pde.k", "expected a number > 0, got 0"}},
    {"helmholtz_k_negative", {"pde.k", "expected a number > 0, got -3"}},
    {"helmholtz_k_string", {"pde.k", "expected a number > 0, got \"inf\""}},
    {"helmholtz_without_k", {"pde.k", "required for kind \"helmholtz\""}},
    {"impedance_on_poisson", {"boundary.1.kind", "needs pde.kind \"helmholtz\"; pde.kind is \"poisson\""}},
    {"plane_wave_odd_directions", {"enrichment.functions.0.directions", "expected an even integer 4..64, got 7"}},
    {"plane_wave_three_directions", {"enrichment.functions.0.directions", "expected an even integer 4..64, got 3"}},
    {"plane_wave_too_few_directions", {"enrichment.functions.0.directions", "expected an even integer 4..64, got 2"}},
    {"plane_wave_too_many_directions", {"enrichment.functions.0.directions", "expected an even integer 4..64, got 66"}},
    {"plane_wave_without_k", {"enrichment.functions.0.k", "required for kind \"plane_wave\""}},
    {"plane_wave_band_degree_three", {"enrichment.functions.0.band_degree", "expected an integer 0..2, got 3"}},
    {"exact_plane_wave_k_zero", {"exact.k", "expected a number > 0, got 0"}},
    {"exact_plane_wave_part_single", {"exact.part", "gives both parts"}},
    {"exact_point_source_inside", {"exact.source", "expected a point outside the domain"}},
    {"domain_circle_crossing", {"domain.holes.0", "crosses the outer boundary"}},
    {"domain_circle_radius_zero", {"domain.holes.0.radius", "expected a number > 0, got 0"}},
    {"domain_circle_segments_and_gap", {"domain.holes.0.max_gap", "not both"}},
    {"exact_cylinder_radius_zero", {"exact.radius", "expected a number > 0, got 0"}},
    {"exact_cylinder_k_negative", {"exact.k", "expected a number > 0, got -5"}},
    {"boundary_bad_expression", {"boundary.1.value", "cannot parse the expression \"2*x + \": Unexpected end of expression at position"}},
    {"source_unknown_variable", {"source", "cannot parse the expression \"sin(pi*x) * q\": Unexpected token \"q\" found at position 12"}},
    {"enrichment_degree_range", {"enrichment.functions.0.degree", "expected an integer 1..10, got 11"}},
    {"enrichment_unknown_kind", {"enrichment.functions.0.kind", "expected \"polynomial\", \"harmonic\", \"corner_singular\", \"plane_wave\", \"heaviside\" or \"crack_tip\", got \"wavelet\""}},
    {"enrichment_reentrant_on_rectangle", {"enrichment.functions.0.corner", "the domain has no re-entrant corner"}},
    {"enrichment_degree_for_corner", {"enrichment.functions.0.degree", "only meaningful for kind polynomial or harmonic"}},
    {"enrichment_circle_without_radius", {"enrichment.functions.0.where.radius", "required for kind \"circle\""}},
    {"enrichment_direct_imposition", {"essential.method", "an enriched space does not have"}},
    {"enrichment_form_unknown", {"enrichment.form", "expected \"pum\" or \"hp_cloud\", got \"gfem\""}},
    {"enrichment_epsilon_for_remove", {"enrichment.dependencies.epsilon", "only meaningful for treatment perturb"}},
    {"enrichment_tolerance_range", {"enrichment.dependencies.tolerance", "expected a number in (0, 1), got 2"}},
    {"orthonormalise_threshold_range", {"enrichment.dependencies.svd_threshold", "expected a number in (0, 1), got 1.5"}},
    {"orthonormalise_threshold_without", {"enrichment.dependencies.svd_threshold", "only with \"orthonormalise\": true"}},
    {"orthonormalise_not_boolean", {"enrichment.dependencies.orthonormalise", "expected true or false, got \"svd\""}},
    {"enrichment_vertex_out_of_range", {"enrichment.functions.0.corner", "expected \"vertex:K\" with K in 0..5"}},
    {"enrichment_near_point_outside", {"enrichment.functions.0.where.point", "expected a point of the domain"}},
    {"enrichment_perturb_with_lagrange", {"enrichment.dependencies.treatment", "needs a positive semi-definite system"}},
    {"integration_singular_levels_range", {"integration.singular_levels", "expected an integer 0..30, got 31"}},
    // issue 15: the exit-code contract at the extremes
    {"number_overflow", {"pu.order", "number overflow parsing '1e400'"}},
    {"nesting_too_deep", {"", "nodes.n.0.0.0.0.0.0...: nested deeper than 64 levels"}},
    {"coordinate_huge", {"domain.box.0", "expected coordinates within ±1e100"}},
    {"default_cells_too_many", {"integration.cells", "the default [1, 20346989948], one cell per node interval"}},
    {"default_subdivision_too_many",
     {"integration.subdivision", "split 3 × 3 (the default for MLS order 2 with a cut-off crack tip) exceed the limits"}},
    {"exact_overflows", {"exact", "the field reaches 1e+300 on the domain"}},
    {"exact_centre_overflows", {"exact.centre", "expected coordinates within ±1e100"}},
    {"corner_angle_degenerate", {"enrichment.functions.0.interior_angle", "expected a number in [π/100, 2π]"}},
    {"penalty_overflows", {"essential.penalty", "expected a number in (0, 1e150], got 1e+300"}},
    {"boundary_neumann_overrides", {"boundary", "every segment is neumann (later entries override earlier ones)"}},
    {"empty_key", {"\"\"", "unknown key; allowed keys: description"}},
    {"nul_in_key", {"pu.\"a\\u0000b\"", "unknown key"}},
    {"domain_extent_overflow", {"domain", "the polygon cannot be validated: its coordinates overflow"}},
    {"dilatation_m_for_spacing", {"pu.dilatation.m", "only meaningful for kind neighbour (kind is \"spacing\")"}},
    {"vtu_too_large", {"output.resolution", "[10000, 10000] is 100000000 samples, more than 4000000"}},
    {"integration_crack_tip_rule_unknown", {"integration.crack_tip_rule", "expected \"polar\" or \"graded\", got \"duffy\""}},
    {"integration_crack_min_fraction_range", {"integration.crack_min_fraction", "expected a number in [0, 1e-3]"}},
    {"integration_crack_tip_points_range",
     {"integration.crack_tip_points", "expected [radial, angular], each an integer 1..64, got [8,0]"}},
    {"integration_crack_near_tip_distance_range", {"integration.crack_near_tip_distance", "expected a number in [0, 100], got -1"}},
    {"mesh_hole_touches_outer", {"domain", "hole 0 touches the outer ring at (-0.600000, 0.200000)"}},
    {"exact_interior_crack_no_centre", {"exact.centre", "required for kind \"crack_antiplane_interior\""}},
    {"syntax_error", {"", "JSON syntax error at line 4, column 9: syntax error while parsing object - unexpected string literal"}},
};

/// Runs load + parse on a file and returns the InputError (fails the test if none is thrown).
InputError error_of(const std::string& file) {
  try {
    parse_problem(load_json_file(file));
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for " << file);
  return InputError("", "");
}

json resolved(const json& problem) { return to_json(parse_problem(problem)); }

}  // namespace

TEST_CASE("every malformed problem file is rejected with its JSON path", "[io][parser]") {
  const std::string dir = source_dir + "/tests/io/malformed";
  std::set<std::string> on_disk;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".json") on_disk.insert(entry.path().stem().string());
  // The table and the folder agree, so no file goes untested.
  std::set<std::string> in_table;
  for (const auto& [name, expected] : malformed_files) in_table.insert(name);
  CHECK(on_disk == in_table);
  REQUIRE(on_disk.size() >= 12);

  for (const auto& [name, expected] : malformed_files) {
    const std::string file = dir + "/" + name + ".json";
    const InputError e = error_of(file);
    INFO(name << ": " << e.what());
    if (name == "syntax_error" || name == "nesting_too_deep") {
      CHECK(e.path() == file);  // a syntax error names the file and the position
    } else {
      CHECK(e.path() == expected.path);
      // what() starts with the path, so the message printed by the driver names it
      CHECK(std::string(e.what()).rfind(expected.path + ": ", 0) == 0);
    }
    CHECK_THAT(e.what(), Catch::Contains(expected.message));
  }
}

TEST_CASE("the message format says what was expected and what was got", "[io][parser]") {
  try {
    parse_problem(json::parse(R"({"pu": {"kind": "mls", "order": "two"}})"));
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "pu.order: expected an integer 0..3, got \"two\"");
  }
  try {
    parse_problem(json::parse(R"({"pu": {"kind": "mls", "ordre": 2}})"));
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.path() == "pu.ordre");
    CHECK(std::string(e.what()) ==
          "pu.ordre: unknown key; allowed keys for kind \"mls\": kind, order, weight, support, dilatation, support_criterion");
  }
  // A float with an integral value is an integer; 2.5 is not.
  CHECK(parse_problem(json::parse(R"({"pu": {"order": 2.0}})")).pu.order == 2);
  CHECK_THROWS_AS(parse_problem(json::parse(R"({"pu": {"order": 2.5}})")), InputError);
  CHECK_THROWS_AS(parse_problem(json::parse("[1, 2]")), InputError);
  CHECK_THROWS_AS(parse_problem(json::parse(R"({"pu": 3})")), InputError);
}

TEST_CASE("an empty problem resolves to the documented defaults", "[io][parser]") {
  const ProblemSpec spec = parse_problem(json::object());
  CHECK(spec.domain.kind == DomainKind::rectangle);
  CHECK(spec.domain.box.lo == Vec2(0.0, 0.0));
  CHECK(spec.domain.box.hi == Vec2(1.0, 1.0));
  CHECK(spec.nodes.kind == NodesKind::grid);
  CHECK(spec.nodes.n == std::array<Index, 2>{11, 11});
  CHECK(spec.pu.kind == PuKind::mls);
  CHECK(spec.pu.order == 1);
  CHECK(spec.pu.weight.kind == WeightKind::cubic_spline);
  CHECK(spec.pu.support == SupportShape::circle);
  CHECK(spec.pu.dilatation.kind == DilatationKind::spacing);
  CHECK(spec.pu.dilatation.factor == 2.0);
  CHECK(spec.exact.front().kind == AnalyticFieldKind::sin_sinh);
  REQUIRE(spec.boundary.size() == 1);
  CHECK(spec.boundary[0].part == "all");
  CHECK(spec.boundary[0].kind == BoundaryKind::dirichlet);
  CHECK(spec.essential.method == EssentialMethod::nitsche);
  // "auto" (0): γ from a local eigenproblem per boundary patch (physics/nitsche_parameter.hpp).
  CHECK(spec.essential.nitsche_beta == 0.0);
  CHECK(parse_problem(json::parse(R"({"essential": {"beta": "auto"}})")).essential.nitsche_beta == 0.0);
  CHECK(parse_problem(json::parse(R"({"essential": {"beta": 7.5}})")).essential.nitsche_beta == 7.5);
  CHECK_THROWS_WITH(parse_problem(json::parse(R"({"essential": {"beta": "big"}})")),
                    Catch::Contains("essential.beta") && Catch::Contains("\"auto\""));
  CHECK(spec.integration.cells_x == 10);
  CHECK(spec.integration.cells_y == 10);
  CHECK(spec.integration.degree == 4);
  CHECK(spec.integration.boundary_degree == 4);
  CHECK(spec.solver.kind == SolverKind::automatic);
  CHECK(spec.output.vtu);
  CHECK(spec.output.resolution == std::array<Index, 2>{101, 101});
  CHECK(spec.output.condition == ConditionMode::automatic);
}

TEST_CASE("defaults sized to the PU", "[io][parser]") {
  CHECK(default_dilatation_factor(PuKind::mls, 0) == 1.5);
  CHECK(default_dilatation_factor(PuKind::mls, 1) == 2.0);
  CHECK(default_dilatation_factor(PuKind::mls, 2) == 2.8);
  CHECK(default_dilatation_factor(PuKind::mls, 3) == 3.6);
  CHECK(default_dilatation_factor(PuKind::shepard, 0) == 1.5);
  CHECK(default_dilatation_factor(PuKind::fe_hats, 1) == 0.0);

  const ProblemSpec mls3 = parse_problem(json::parse(R"({"pu": {"order": 3}, "nodes": {"n": [9, 5]}})"));
  CHECK(mls3.pu.dilatation.factor == 3.6);
  CHECK(mls3.integration.degree == 14);
  CHECK(mls3.integration.cells_x == 8);
  CHECK(mls3.integration.cells_y == 4);

  const ProblemSpec q1 = parse_problem(json::parse(R"({"pu": {"kind": "fe_hats", "element": "q1_quadrilateral"}})"));
  CHECK(q1.essential.method == EssentialMethod::direct);  // interpolating PU
  CHECK(q1.integration.degree == 3);
  CHECK(q1.pu.dilatation.factor == 0.0);
  CHECK(parse_problem(json::parse(R"({"pu": {"kind": "fe_hats"}})")).integration.degree == 2);

  const ProblemSpec sibson = parse_problem(json::parse(R"({"pu": {"kind": "sibson"}, "nodes": {"kind": "halton", "count": 400}})"));
  CHECK(sibson.essential.method == EssentialMethod::direct);
  CHECK(sibson.integration.degree == 4);
  CHECK(sibson.integration.scheme == IntegrationScheme::stabilized_nodal);
  CHECK(sibson.nodes.boundary_per_edge == 20);
  // 400 + 80 boundary nodes on the unit square: round(√480) − 1 = 21 intervals per direction.
  CHECK(sibson.integration.cells_x == 21);
  CHECK(sibson.integration.cells_y == 21);

  // An explicit degree carries over to the boundary unless that is given too.
  const ProblemSpec deg = parse_problem(json::parse(R"({"integration": {"degree": 7}})"));
  CHECK(deg.integration.boundary_degree == 7);
  CHECK(parse_problem(json::parse(R"({"integration": {"degree": 7, "boundary_degree": 3}})")).integration.boundary_degree == 3);

  // The neighbour dilatation defaults to m = 4 (distance h on a grid) and the order's factor.
  const ProblemSpec nb = parse_problem(json::parse(R"({"pu": {"order": 2, "dilatation": {"kind": "neighbour"}}})"));
  CHECK(nb.pu.dilatation.m == 4);
  CHECK(nb.pu.dilatation.factor == 2.8);
}

TEST_CASE("to_json echoes every default and round-trips exactly", "[io][parser]") {
  const std::vector<std::string> problems = {
      "{}",
      R"({"description": "shepard", "pu": {"kind": "shepard", "weight": {"kind": "exponential2", "k": 2, "c": 0.3},
          "support": "rectangle", "dilatation": {"kind": "neighbour", "m": 6, "factor": 1.7}}})",
      R"({"pu": {"kind": "fe_hats", "element": "q1_quadrilateral"}, "nodes": {"n": [7, 4]},
          "domain": {"box": [[-1.5, 1.0e-3], [2.0, 0.25]]}})",
      R"({"pu": {"kind": "laplace"}, "nodes": {"kind": "halton", "count": 333, "boundary_per_edge": 0},
          "essential": {"method": "lagrange"}, "solver": {"kind": "spqr", "spqr_tolerance": 1e-12}})",
      R"({"domain": {"kind": "polygon", "outer": [[0, 0], [3, 0], [3, 2], [0, 2]],
                     "holes": [[[1, 0.5], [2, 0.5], [2, 1.5], [1, 1.5]]]},
          "nodes": {"kind": "perturbed", "n": [31, 21], "fraction": 0.123456789, "seed": 42},
          "pu": {"order": 2, "weight": {"kind": "singular", "k": 3}},
          "boundary": [{"part": "all", "kind": "dirichlet"}, {"part": "hole:0", "kind": "neumann"}],
          "essential": {"method": "penalty", "penalty": 1e8},
          "exact": {"kind": "exponential", "a": 25.5, "centre": [0.1, 0.7]},
          "integration": {"cells": [40, 30], "degree": 9, "boundary_degree": 12},
          "output": {"vtu": false, "resolution": [11, 21], "condition": "lanczos"}})",
      R"({"exact": {"kind": "linear", "c0": 0.1, "c1": -0.2, "c2": 1e-17}, "pu": {"order": 0},
          "boundary": [{"part": "left"}, {"part": "edge:1", "kind": "neumann"}]})",
      R"({"exact": {"kind": "polynomial", "degree": 4}, "solver": {"kind": "cholmod"}})",
      R"({"pu": {"kind": "fe_hats"}, "enrichment": {"form": "hp_cloud", "functions": [
            {"kind": "polynomial", "degree": 3, "family": "monomial"},
            {"kind": "harmonic", "degree": 2, "where": {"kind": "circle", "centre": [0.5, 0.5], "radius": 0.3}},
            {"kind": "polynomial", "degree": 5, "where": {"kind": "box", "box": [[0, 0], [0.5, 0.25]]}}],
          "dependencies": {"treatment": "perturb", "epsilon": 1e-9, "max_iterations": 7, "detect": "local",
                           "method": "exact"}}})",
      R"({"domain": {"kind": "polygon", "outer": [[-1, -1], [0, -1], [0, 0], [1, 0], [1, 1], [-1, 1]]},
          "exact": {"kind": "corner_singular"},
          "enrichment": {"functions": [{"kind": "corner_singular", "where": {"kind": "near", "radius": 0.25}},
                                       {"kind": "polynomial", "where": {"kind": "near", "point": "vertex:4"}}],
                         "dependencies": {"tolerance": 1e-10, "detect": "none"}}})",
  };
  for (const std::string& text : problems) {
    INFO(text);
    const ProblemSpec spec = parse_problem(json::parse(text));
    const json once = to_json(spec);
    // Every section is echoed, resolved.
    for (const char* key : {"description", "domain", "nodes", "pu", "enrichment", "pde", "exact", "source", "boundary",
                            "essential", "integration", "solver", "output"})
      CHECK(once.contains(key));
    const ProblemSpec again = parse_problem(once);
    CHECK(to_json(again) == once);
    // And the typed values themselves, where doubles could drift through text.
    CHECK(again.nodes.fraction == spec.nodes.fraction);
    CHECK(again.pu.dilatation.factor == spec.pu.dilatation.factor);
    CHECK(again.pu.weight.c == spec.pu.weight.c);
    CHECK(again.exact.front().c2 == spec.exact.front().c2);
    CHECK(again.domain.box.lo == spec.domain.box.lo);
    CHECK(again.domain.box.hi == spec.domain.box.hi);
    CHECK(again.domain.holes.size() == spec.domain.holes.size());
    CHECK(again.integration.cells_x == spec.integration.cells_x);
    CHECK(again.integration.degree == spec.integration.degree);
    CHECK(again.essential.penalty == spec.essential.penalty);
    CHECK(again.solver.spqr_tolerance == spec.solver.spqr_tolerance);
    // Through text as well: what result.json will hold.
    CHECK(to_json(parse_problem(json::parse(once.dump()))) == once);
  }
  // Keys that do not apply to the chosen kind are not echoed.
  const json fe = resolved(json::parse(R"({"pu": {"kind": "fe_hats"}})"));
  CHECK(fe["pu"] == json::parse(R"({"kind": "fe_hats", "element": "p1_triangle"})"));
  CHECK(fe["essential"] == json::parse(R"({"method": "direct"})"));
}

TEST_CASE("enrichment.dependencies.method: \"auto\" by default, \"exact\" on request, echoed", "[io][parser]") {
  const ProblemSpec plain = parse_problem(json::parse(R"({"enrichment": {"functions": [{"kind": "polynomial"}]}})"));
  CHECK(plain.enrichment.dependencies.options.method == DependencyMethod::automatic);
  CHECK(to_json(plain)["enrichment"]["dependencies"]["method"] == "auto");
  const ProblemSpec exact = parse_problem(json::parse(
      R"({"enrichment": {"functions": [{"kind": "polynomial"}], "dependencies": {"method": "exact"}}})"));
  CHECK(exact.enrichment.dependencies.options.method == DependencyMethod::exact);
  CHECK(to_json(exact)["enrichment"]["dependencies"]["method"] == "exact");
}

TEST_CASE("fe_hats on unstructured meshes: defaults, echo without nodes, round trip", "[io][parser][mesh]") {
  const std::string msh = source_dir + "/tests/data/l_shape.msh";
  const json l_shape = json::parse(R"({"kind": "polygon", "outer": [[-1, -1], [0, -1], [0, 0], [1, 0], [1, 1], [-1, 1]]})");
  const json generated = {
      {"domain", l_shape},
      {"pu", {{"kind", "fe_hats"},
              {"mesh", {{"kind", "generated"}, {"size", 0.125},
                        {"refine_near", {{{"point", {0, 0}}, {"size", 0.01}, {"radius", 0.3}},
                                         {{"polyline", {{-0.5, 0.5}, {0.5, 0.5}}}, {"size", 0.02}, {"radius", 0.2}}}}}}}}};
  const ProblemSpec g = parse_problem(generated);
  CHECK(g.pu.mesh.kind == FeMeshKind::generated);
  CHECK(g.pu.mesh.generated.size == 0.125);
  CHECK(g.pu.mesh.generated.min_angle_degrees == 25.0);  // the default
  REQUIRE(g.pu.mesh.generated.refine_near.size() == 2);
  CHECK(g.pu.mesh.generated.refine_near[0].radius == 0.3);
  CHECK(g.pu.mesh.generated.refine_near[0].polyline.empty());
  CHECK(g.pu.mesh.generated.refine_near[1].polyline == std::vector<Vec2>{Vec2(-0.5, 0.5), Vec2(0.5, 0.5)});
  CHECK(g.essential.method == EssentialMethod::direct);  // interpolating: nodal values
  // Background cells (boundary pieces, error norms) at the mesh size: 2/0.125 = 16 per direction.
  CHECK(g.integration.cells_x == 16);
  CHECK(g.integration.degree == 2);
  const json once = to_json(g);
  CHECK_FALSE(once.contains("nodes"));  // the mesh brings them; a nodes section would be an error
  CHECK(once["pu"]["mesh"] == json::parse(R"({"kind": "generated", "size": 0.125, "min_angle": 25.0,
      "refine_near": [{"point": [0.0, 0.0], "size": 0.01, "radius": 0.3, "inner_radius": 0.0},
                      {"polyline": [[-0.5, 0.5], [0.5, 0.5]], "size": 0.02, "radius": 0.2, "inner_radius": 0.0}]})"));
  CHECK(to_json(parse_problem(once)) == once);
  CHECK(to_json(parse_problem(json::parse(once.dump()))) == once);

  const json gmsh = {{"domain", l_shape}, {"pu", {{"kind", "fe_hats"}, {"mesh", {{"kind", "gmsh"}, {"file", msh}}}}}};
  const ProblemSpec m = parse_problem(gmsh);
  CHECK(m.pu.mesh.file == msh);
  CHECK(m.integration.cells_x == 0);  // the node count is known once the file is read
  const json echoed = to_json(m);
  CHECK(echoed["pu"]["mesh"] == json({{"kind", "gmsh"}, {"file", msh}}));
  CHECK(to_json(parse_problem(echoed)) == echoed);
  // A structured fe_hats echoes no mesh (unchanged); "structured" may be said explicitly.
  const json structured = resolved(json::parse(R"({"pu": {"kind": "fe_hats", "mesh": {"kind": "structured"}}})"));
  CHECK(structured["pu"] == json::parse(R"({"kind": "fe_hats", "element": "p1_triangle"})"));
  CHECK(structured.contains("nodes"));
}

TEST_CASE("csv nodes: the file must exist, cells are left to the runner", "[io][parser]") {
  const std::string file = source_dir + "/tests/io/valid/nodes.csv";
  const ProblemSpec spec = parse_problem({{"nodes", {{"kind", "csv"}, {"file", file}}}});
  CHECK(spec.nodes.file == file);
  CHECK(spec.integration.cells_x == 0);
  CHECK(spec.integration.degree == 4);
  const json once = to_json(spec);
  CHECK_FALSE(once["integration"].contains("cells"));
  CHECK(to_json(parse_problem(once)) == once);
  // The runner fills the cells in once it knows the node count (5 nodes on the unit square).
  const IntegrationOptions o = default_integration(spec.pu, node_intervals(spec.nodes, Box{}, 5));
  CHECK(o.cells_x == 1);
  CHECK(o.cells_y == 1);
}

TEST_CASE("boundary part names are checked against the domain", "[io][parser]") {
  CHECK_NOTHROW(parse_problem(json::parse(R"({"boundary": [{"part": "edge:3"}, {"part": "top", "kind": "neumann"}]})")));
  // A polygon has no "left"; its holes are named hole:K.
  const std::string polygon = R"("domain": {"kind": "polygon", "outer": [[0,0],[2,0],[2,2],[0,2]], "holes": [[[0.5,0.5],[1,0.5],[1,1]]]})";
  CHECK_NOTHROW(parse_problem(json::parse("{" + polygon + R"(, "boundary": [{"part": "outer"}, {"part": "hole:0", "kind": "neumann"}]})")));
  try {
    parse_problem(json::parse("{" + polygon + R"(, "boundary": [{"part": "outer"}, {"part": "hole:1"}]})"));
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.path() == "boundary.1.part");
  }
  CHECK(domain_area(parse_problem(json::parse("{" + polygon + "}")).domain) == Approx(4.0 - 0.125).epsilon(1e-15));
}

TEST_CASE("load_json_file accepts comments and names the file on errors", "[io][parser]") {
  const ProblemSpec spec = parse_problem(load_json_file(source_dir + "/tests/io/valid/commented.json"));
  CHECK(spec.description == "MLS order 2 on a perturbed grid");
  CHECK(spec.nodes.kind == NodesKind::perturbed);
  CHECK(spec.nodes.n == std::array<Index, 2>{9, 7});
  CHECK(spec.nodes.fraction == 0.25);
  CHECK(spec.nodes.seed == 7u);
  CHECK(spec.pu.order == 2);
  CHECK(spec.pu.weight.kind == WeightKind::spline_2k);
  CHECK(spec.pu.weight.k == 3);
  CHECK(spec.pu.dilatation.factor == 2.8);
  try {
    load_json_file(source_dir + "/tests/io/no-such-file.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("no-such-file.json: cannot open"));
  }
}

TEST_CASE("spec names are the file's names", "[io][parser]") {
  CHECK(spec_name(PuKind::fe_hats) == "fe_hats");
  CHECK(spec_name(WeightKind::exponential3) == "exponential3");
  CHECK(spec_name(ConditionMode::automatic) == "auto");
  CHECK(spec_name(EssentialMethod::lagrange) == "lagrange");
}

TEST_CASE("dotted JSON paths: find, set, remove", "[io][json_path]") {
  json j = json::parse(R"({"pu": {"order": 1}, "boundary": [{"part": "all", "kind": "dirichlet"}]})");
  REQUIRE(find_json_path(j, "pu.order") != nullptr);
  CHECK(*find_json_path(j, "pu.order") == 1);
  CHECK(*find_json_path(j, "boundary.0.kind") == "dirichlet");
  CHECK(find_json_path(j, "boundary.1.kind") == nullptr);
  CHECK(find_json_path(j, "pu.order.x") == nullptr);
  CHECK(find_json_path(j, "nodes.n") == nullptr);

  set_json_path(j, "pu.order", 2);
  set_json_path(j, "nodes.n", json::array({5, 5}));  // creates "nodes"
  set_json_path(j, "boundary.0.kind", "neumann");
  set_json_path(j, "boundary.1", {{"part", "left"}});  // appends
  set_json_path(j, "boundary.1.kind", "dirichlet");
  CHECK(j == json::parse(R"({"pu": {"order": 2}, "nodes": {"n": [5, 5]},
      "boundary": [{"part": "all", "kind": "neumann"}, {"part": "left", "kind": "dirichlet"}]})"));
  set_json_path(j, "pu.order", nullptr);  // removes
  CHECK(j["pu"] == json::object());
  set_json_path(j, "essential.beta", nullptr);  // removing what is not there is a no-op
  CHECK_FALSE(j.contains("essential"));

  const auto path_of = [&](const std::string& path) {
    try {
      set_json_path(j, path, 1);
    } catch (const InputError& e) {
      return e.path();
    }
    return std::string("no error");
  };
  CHECK(path_of("boundary.5.kind") == "boundary.5.kind");
  CHECK(path_of("boundary.kind") == "boundary.kind");
  CHECK(path_of("nodes.n.0.x") == "nodes.n.0.x");  // crosses the number 5
  CHECK(path_of("pu..order") == "pu..order");
  CHECK_THROWS_AS(split_json_path(""), InputError);
  CHECK(split_json_path("boundary.0.kind") == std::vector<std::string>{"boundary", "0", "kind"});
}

TEST_CASE("enrichment: named corners, graded integration and degree-dependent defaults", "[io][parser]") {
  const json l_shape = {{"kind", "polygon"}, {"outer", {{-1, -1}, {0, -1}, {0, 0}, {1, 0}, {1, 1}, {-1, 1}}}};
  const ProblemSpec corner = parse_problem(
      {{"domain", l_shape},
       {"exact", {{"kind", "corner_singular"}}},
       {"enrichment", {{"functions", {{{"kind", "corner_singular"}, {"where", {{"kind", "near"}, {"radius", 0.5}}}}}}}}});
  REQUIRE(corner.enrichment.functions.size() == 1);
  const auto* f = dynamic_cast<const CornerSingularEnrichment*>(corner.enrichment.functions[0].functions.functions.get());
  REQUIRE(f);
  // The re-entrant corner of the L: the domain starts along +x and turns through 3π/2.
  CHECK(f->corner().norm() == 0.0);
  CHECK(std::abs(f->theta0()) < 1e-15);
  CHECK(std::abs(f->interior_angle() - 1.5 * std::numbers::pi) < 1e-14);
  CHECK(corner.exact.front().corner.norm() == 0.0);
  CHECK(corner.enrichment.functions[0].where.kind == NodeRegionKind::near);
  CHECK(corner.enrichment.functions[0].where.radius == 0.5);
  // Graded cells towards the one singular point, log2(10 cells) rounded up = 4 levels; the MLS
  // degree 4 plus 4 for the singular function.
  REQUIRE(corner.integration.singular_points.size() == 1);
  CHECK(corner.integration.singular_points[0].norm() == 0.0);
  CHECK(corner.integration.singular_levels == 4);
  CHECK(corner.integration.degree == 8);
  CHECK(corner.essential.method == EssentialMethod::nitsche);

  // Polynomial enrichment of degree p: integration degree + 2p, and an FE PU switches from direct
  // imposition to Nitsche (β from the enriched space's own patch eigenproblems).
  const ProblemSpec p3 = parse_problem(
      {{"pu", {{"kind", "fe_hats"}}}, {"enrichment", {{"functions", {{{"kind", "polynomial"}, {"degree", 3}}}}}}});
  CHECK(p3.integration.degree == 2 + 6);
  CHECK(p3.essential.method == EssentialMethod::nitsche);
  CHECK(p3.essential.nitsche_beta == 0.0);
  CHECK(p3.enrichment.form == ApproximationForm::pum);
  const auto* p = dynamic_cast<const PolynomialEnrichment*>(p3.enrichment.functions[0].functions.functions.get());
  REQUIRE(p);
  CHECK(p->family() == PolynomialFamily::legendre);
  CHECK(p3.enrichment.dependencies.treatment == DependencyTreatment::automatic);
  CHECK(p3.enrichment.dependencies.stiffness_screen);
  CHECK(p3.enrichment.dependencies.options.local);
  CHECK(p3.enrichment.dependencies.options.global);
  // SCNI is exact for linears only: an enriched natural-neighbour space integrates on cells.
  CHECK(parse_problem({{"pu", {{"kind", "sibson"}}}}).integration.scheme == IntegrationScheme::stabilized_nodal);
  CHECK(parse_problem({{"pu", {{"kind", "sibson"}}}, {"enrichment", {{"functions", {{{"kind", "polynomial"}}}}}}})
            .integration.scheme == IntegrationScheme::background_cells);
}

TEST_CASE("load_json_file names the path of a number that overflows, inside lists too", "[io][parser]") {
  const std::string file = (std::filesystem::temp_directory_path() / "pum-test-overflow.json").string();
  const auto error_for = [&](const std::string& text) {
    std::ofstream(file) << text;
    try {
      load_json_file(file);
    } catch (const InputError& e) {
      std::filesystem::remove(file);
      return std::string(e.what());
    }
    std::filesystem::remove(file);
    return std::string("no error");
  };
  CHECK_THAT(error_for(R"({"boundary": [{"part": "all"}, {"part": "left", "value": -1e400}]})"),
             Catch::StartsWith("boundary.1.value: number overflow parsing '-1e400'"));
  CHECK_THAT(error_for(R"({"domain": {"box": [[0, 0], [1e400, 1]]}})"), Catch::StartsWith("domain.box.1.0: number overflow"));
  CHECK_THAT(error_for(R"([[[1e999]]])"), Catch::StartsWith("0.0.0: number overflow"));
  // 64 levels are read, 65 are refused before the parser descends further
  CHECK(error_for(std::string(64, '[') + std::string(64, ']')) == "no error");
  CHECK_THAT(error_for(std::string(66, '[') + std::string(66, ']')), Catch::Contains("nested deeper than 64 levels"));
}

TEST_CASE("integration.crack_tip_rule and crack_min_fraction: defaults, values, echo", "[io][cracks]") {
  const ProblemSpec plain = parse_problem(nlohmann::json::object());
  CHECK(plain.integration.crack_tip_rule == CrackTipRule::almost_polar);
  CHECK(plain.integration.crack_min_fraction == 1e-12);
  CHECK_FALSE(to_json(plain)["integration"].contains("crack_tip_rule"));  // other echoes unchanged
  const ProblemSpec graded =
      parse_problem({{"integration", {{"crack_tip_rule", "graded"}, {"crack_min_fraction", 1e-10}}}});
  CHECK(graded.integration.crack_tip_rule == CrackTipRule::graded);
  CHECK(graded.integration.crack_min_fraction == 1e-10);
  const ProblemSpec again = parse_problem(to_json(graded));
  CHECK(again.integration.crack_tip_rule == CrackTipRule::graded);
  CHECK(again.integration.crack_min_fraction == 1e-10);
}

TEST_CASE("integration.crack_tip_points and crack_near_tip_distance: defaults, values, echo", "[io][cracks]") {
  const ProblemSpec plain = parse_problem(nlohmann::json::object());
  CHECK(plain.integration.crack_tip_radial_points == 0);  // derived from the degree
  CHECK(plain.integration.crack_tip_angular_points == 0);
  CHECK(plain.integration.crack_near_tip_distance == 1.0);
  CHECK_FALSE(to_json(plain)["integration"].contains("crack_tip_points"));
  CHECK_FALSE(to_json(plain)["integration"].contains("crack_near_tip_distance"));
  const ProblemSpec given =
      parse_problem({{"integration", {{"crack_tip_points", {12, 16}}, {"crack_near_tip_distance", 0.5}}}});
  CHECK(given.integration.crack_tip_radial_points == 12);
  CHECK(given.integration.crack_tip_angular_points == 16);
  CHECK(given.integration.crack_near_tip_distance == 0.5);
  const ProblemSpec again = parse_problem(to_json(given));
  CHECK(again.integration.crack_tip_radial_points == 12);
  CHECK(again.integration.crack_tip_angular_points == 16);
  CHECK(again.integration.crack_near_tip_distance == 0.5);
}

TEST_CASE("--print-problem echoes the growth section with its defaults, and the echo echoes to the same",
          "[io][parser][growth]") {
  for (const char* name : {"growth_smoke", "growth_edge_crack", "growth_inclined", "growth_hole"}) {
    CAPTURE(name);
    const json file = load_json_file(source_dir + "/problems/" + name + ".json");
    const json once = resolved_problem_json(file);
    REQUIRE(once.contains("growth"));
    // Every key, defaults included, and the values of the file.
    for (const char* key : {"criterion", "da", "steps", "k_threshold", "straight_angle", "reuse", "step_rule"})
      CHECK(once["growth"].contains(key));
    CHECK(once["growth"]["da"] == file["growth"]["da"]);
    CHECK(once["growth"]["steps"] == file["growth"]["steps"]);
    CHECK(once["growth"]["straight_angle"].get<double>() == Approx(0.05).epsilon(1e-15));
    // The echo is a valid input (pum run and pum grow accept it) and a fixed point.
    CHECK(resolved_problem_json(once) == once);
    CHECK(resolved_problem_json(json::parse(once.dump())) == once);
    const GrowthProblem again = parse_growth_problem(once);
    CHECK(growth_json(again.growth) == once["growth"]);
    CHECK(to_json(again.problem) == to_json(parse_problem(file)));
  }
  const json smoke = resolved_problem_json(load_json_file(source_dir + "/problems/growth_smoke.json"));
  CHECK(smoke["growth"]["paris"] == json({{"C", 1e-3}, {"m", 3}}));
  CHECK(smoke["growth"]["reference_path"] == json::parse("[[0.3, 0], [0.45, 0]]"));
  // local_symmetry echoes its inner solves; they are bad input with another criterion.
  json file = load_json_file(source_dir + "/problems/growth_smoke.json");
  file["growth"]["criterion"] = "local_symmetry";
  const json symmetric = resolved_problem_json(file);
  CHECK(symmetric["growth"]["symmetry_iterations"] == 2);
  CHECK(resolved_problem_json(symmetric) == symmetric);
  file["growth"]["criterion"] = "max_hoop_stress";
  file["growth"]["symmetry_iterations"] = 2;
  CHECK_THROWS_WITH(resolved_problem_json(file), Catch::Contains("growth.symmetry_iterations") &&
                                                    Catch::Contains("only with criterion \"local_symmetry\""));
  // The predictor–corrector echoes its trial solves per step.
  file.erase("growth");
  file["growth"] = {{"da", 0.05}, {"step_rule", "predictor_corrector"}, {"corrector_iterations", 3}};
  const json heun = resolved_problem_json(file);
  CHECK(heun["growth"]["step_rule"] == "predictor_corrector");
  CHECK(heun["growth"]["corrector_iterations"] == 3);
  CHECK(parse_growth_problem(heun).growth.step_rule == StepRule::predictor_corrector);
  CHECK(resolved_problem_json(heun) == heun);
  // A problem without growth echoes none.
  CHECK_FALSE(resolved_problem_json(load_json_file(source_dir + "/tests/io/valid/base_problem.json")).contains("growth"));
}
