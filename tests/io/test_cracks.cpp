// The cracks section: default enrichment entries (heaviside + topological crack_tip per tip),
// switched off or geometric, explicit entries replacing the defaults, "tip": "all" expanding to
// one entry per tip, crack faces as boundary parts, the crack_antiplane exact field, the echo
// round-trip, and the benchmark problems/crack_antiplane_edge.json built and solved.
#include <catch2/catch.hpp>

#include <cmath>

#include "enrichment/crack_tip_enrichment.hpp"
#include "enrichment/heaviside_enrichment.hpp"
#include "io/problem_parser.hpp"
#include "problem/build_problem.hpp"

using namespace pum;
using nlohmann::json;

namespace {

const std::string source_dir = PUM_SOURCE_DIR;

json square_with(json extra) {
  json problem = {{"domain", {{"kind", "rectangle"}, {"box", {{-1, -1}, {1, 1}}}}}};
  problem.update(extra);
  return problem;
}

std::vector<std::string> kinds(const ProblemSpec& spec) {
  std::vector<std::string> out;
  for (const EnrichmentSpec& e : spec.enrichment.functions) out.emplace_back(e.functions.functions->kind());
  return out;
}

}  // namespace

TEST_CASE("cracks: default enrichment, switched off, geometric, explicit", "[io][crack]") {
  SECTION("an edge crack gets the jump and its one tip") {
    const ProblemSpec spec = parse_problem(square_with({{"cracks", {{{"points", {{-1, 0}, {0, 0}}}}}}}));
    REQUIRE(spec.cracks.size() == 1);
    CHECK(kinds(spec) == std::vector<std::string>{"heaviside", "crack_tip"});
    const auto& tip = spec.enrichment.functions[1];
    CHECK(tip.where.kind == NodeRegionKind::crack_tip);
    CHECK(tip.where.tip == CrackEnd::end);
    CHECK(tip.where.radius == 0.0);
    const auto* f = dynamic_cast<const CrackTipEnrichment*>(tip.functions.functions.get());
    REQUIRE(f);
    CHECK(f->tip().point == Vec2(0, 0));
    CHECK(f->tip().direction == Vec2(1, 0));
    // The tip is a singular point of the default integration; the enriched space is imposed by Nitsche.
    CHECK(spec.integration.singular_points == std::vector<Vec2>{Vec2(0, 0)});
    CHECK(spec.essential.method == EssentialMethod::nitsche);
  }
  SECTION("an interior crack: two tips, geometric") {
    const ProblemSpec spec =
        parse_problem(square_with({{"cracks", {{{"points", {{-0.5, 0}, {0, 0.1}, {0.5, 0}}}, {"tip_radius", 0.3}}}}}));
    CHECK(kinds(spec) == std::vector<std::string>{"heaviside", "crack_tip", "crack_tip"});
    CHECK(spec.enrichment.functions[1].where.tip == CrackEnd::start);
    CHECK(spec.enrichment.functions[2].where.tip == CrackEnd::end);
    CHECK(spec.enrichment.functions[2].where.radius == 0.3);
    CHECK(spec.integration.singular_points.size() == 2);
  }
  SECTION("\"enrichment\": \"none\"") {
    const ProblemSpec spec =
        parse_problem(square_with({{"cracks", {{{"points", {{-1, 0}, {0, 0}}}, {"enrichment", "none"}}}}}));
    CHECK(spec.enrichment.functions.empty());
  }
  SECTION("explicit entries replace the defaults of their crack only") {
    const ProblemSpec spec = parse_problem(square_with(
        {{"cracks", {{{"points", {{-1, 0}, {0, 0}}}}, {{"points", {{0.2, 0.5}, {0.8, 0.5}}}}}},
         {"enrichment",
          {{"functions",
            {{{"kind", "crack_tip"}, {"crack", 1}, {"functions", "elastic"}, {"radius", 0.2}},
             {{"kind", "polynomial"}, {"degree", 2}}}}}}}));
    // Crack 1: both tips, elastic (explicit, "tip" defaults to "all"); crack 0: the defaults.
    CHECK(kinds(spec) == std::vector<std::string>{"crack_tip", "crack_tip", "polynomial", "heaviside", "crack_tip"});
    CHECK(spec.enrichment.functions[0].where.crack == 1);
    CHECK(spec.enrichment.functions[3].where.crack == 0);
    CHECK(spec.enrichment.functions[0].functions.functions->describe()[2].value ==
          EnrichmentParameter{"functions", std::string("elastic")}.value);
  }
}

TEST_CASE("cracks: the echo round-trips", "[io][crack]") {
  for (const json& problem :
       {square_with({{"cracks", {{{"points", {{-1, 0}, {0, 0}}}, {"tip_radius", 0.25}}}},
                     {"exact", {{"kind", "crack_antiplane"}, {"k_iii", 2.0}, {"mu", 0.5}, {"next_term", 0.1},
                                {"tip", {0, 0}}, {"direction", 0.0}}},
                     {"boundary", {{{"part", "all"}}, {{"part", "crack:0"}, {"kind", "neumann"}, {"value", 0}}}}}),
        square_with({{"cracks", {{{"points", {{-0.5, -0.5}, {0, 0}, {0.5, 0}}}, {"enrichment", "none"}}}},
                     {"enrichment", {{"functions", {{{"kind", "heaviside"}}, {{"kind", "crack_tip"}, {"tip", "end"}, {"terms", 2}}}}}}})}) {
    INFO(problem.dump());
    const json once = to_json(parse_problem(problem));
    CHECK(once.contains("cracks"));
    CHECK(to_json(parse_problem(once)) == once);
    CHECK(to_json(parse_problem(json::parse(once.dump()))) == once);
  }
}

TEST_CASE("cracks: the benchmark problem builds and solves", "[io][crack]") {
  const ProblemSpec spec = parse_problem(load_json_file(source_dir + "/problems/crack_antiplane_edge.json"));
  const ProblemSolution s = solve_problem(spec);
  // 21 × 21 hats; the ten nodes on y = 0 left of the tip get the jump, the tip node its function.
  CHECK(s.built.nodes == 441);
  CHECK(s.built.enriched_nodes == 11);
  CHECK(s.built.warnings.empty());
  REQUIRE(s.result.errors);
  // Uncut, ungraded element rules today (the cut cells and the tip rule come with the cut
  // quadrature): finite and below 10 %, measured 8.5e-2.
  CHECK(std::isfinite(s.result.errors->h1));
  CHECK(s.result.errors->h1 < 0.1);
}

TEST_CASE("cracks: geometric tip enrichment takes its nodes from the jump", "[io][crack]") {
  json problem = load_json_file(source_dir + "/problems/crack_antiplane_edge.json");
  problem["cracks"][0]["tip_radius"] = 0.5;
  const BuiltProblem built = build_problem(parse_problem(problem));
  // 81 nodes within 0.5 of the tip (h = 0.1: i² + j² ≤ 25); of the ten nodes cut on y = 0 the
  // five with x ≥ −0.5 hold the tip functions instead of the jump.
  CHECK(built.enriched_nodes == 81 + 5);
  CHECK(built.discretisation.space->dof_count() == 441 + 81 + 5);
}
