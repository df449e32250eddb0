// Cracks in the pipeline's integration rules (quadrature/crack_quadrature.hpp): the cells a crack
// cuts are replaced by the pieces on each side. Without an enrichment the space does not see the
// crack, so a linear field whose gradient runs along the crack (∂u/∂n = 0 on its faces, the
// traction-free default) is still the solution: the patch test must pass on the cut rule as on
// the plain one.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.hpp"
#include "problem/build_problem.hpp"

using namespace pum;

namespace {

ProblemSpec linear_problem(PuKind kind, Index n, const Vec2& gradient) {
  ProblemSpec spec;
  spec.nodes.n = {n, n};
  spec.pu.kind = kind;
  spec.pu.order = 1;
  spec.pu.dilatation.factor = default_dilatation_factor(kind, 1);
  AnalyticFieldParams u;
  u.kind = AnalyticFieldKind::linear;
  u.c0 = 0.5;
  u.c1 = gradient.x();
  u.c2 = gradient.y();
  spec.exact = {u};
  return spec;
}

}  // namespace

TEST_CASE("cracks cut the domain rule: patch tests pass on the cut cells", "[problem][cracks]") {
  const Vec2 gradient(2.0, -3.0);
  const Vec2 along = gradient.normalized();
  SECTION("MLS, an interior crack with two tips, and an edge crack") {
    ProblemSpec spec = linear_problem(PuKind::mls, 11, gradient);
    const ProblemSolution plain = solve_problem(spec);
    spec.cracks = {{{Vec2(0.31, 0.67), Vec2(0.31, 0.67) + 0.4 * along}},
                   {{Vec2(0.8, 1.0), Vec2(0.8, 1.0) + 0.23 * along}}};
    const ProblemSolution cut = solve_problem(spec);
    const CrackQuadratureReport& r = cut.built.crack_quadrature;
    CHECK(r.tip_cells == 3);
    CHECK(r.cut_cells >= 6);
    CHECK(r.dropped_pieces == 0);
    CHECK(cut.built.warnings.empty());
    CHECK(cut.result.quadrature_points > plain.result.quadrature_points);
    REQUIRE(cut.result.errors);
    // Same discretisation, another exact rule for the polynomial parts: errors of the same size.
    CAPTURE(plain.result.errors->l2, cut.result.errors->l2, plain.result.errors->h1, cut.result.errors->h1);
    CHECK(cut.result.errors->h1 < 2.0 * plain.result.errors->h1 + 1e-12);
    CHECK(cut.result.errors->l2 < 2.0 * plain.result.errors->l2 + 1e-12);
  }
  SECTION("P1 hats: exact to rounding, cut elements included") {
    ProblemSpec spec = linear_problem(PuKind::fe_hats, 9, gradient);
    spec.essential.method = EssentialMethod::direct;
    spec.cracks = {{{Vec2(0.27, 0.61), Vec2(0.27, 0.61) + 0.5 * along}}};
    const ProblemSolution s = solve_problem(spec);
    CHECK(s.built.crack_quadrature.tip_cells == 2);
    REQUIRE(s.result.errors);
    CHECK(s.result.errors->h1 < 1e-12);
  }
  SECTION("a crack 1e-8 of a cell from a cell edge: nothing dropped, no NaN") {
    ProblemSpec spec = linear_problem(PuKind::mls, 11, Vec2(2.0, 0.0));
    const double y = 0.5 + 1e-8 * 0.1;  // default cells: 10 × 10, edges at y = k/10
    const ProblemSolution plain = solve_problem(spec);
    spec.cracks = {{{Vec2(0.0, y), Vec2(0.64, y)}}};
    const ProblemSolution s = solve_problem(spec);
    CHECK(s.built.crack_quadrature.dropped_pieces == 0);
    CHECK(s.built.crack_quadrature.cut_cells == 7);
    REQUIRE(s.result.errors);
    CHECK(std::isfinite(s.result.errors->h1));
    CAPTURE(plain.result.errors->h1, s.result.errors->h1);
    CHECK(s.result.errors->h1 < 2.0 * plain.result.errors->h1 + 1e-12);
  }
  SECTION("a tip exactly on a node: the four cells around it are tip cells") {
    ProblemSpec spec = linear_problem(PuKind::mls, 11, Vec2(2.5, 1.0));
    const ProblemSolution plain = solve_problem(spec);
    spec.cracks = {{{Vec2(0.0, 0.3), Vec2(0.5, 0.5)}}};  // (0.5, 0.5): a node of the 10 × 10 cells
    const ProblemSolution s = solve_problem(spec);
    CHECK(s.built.crack_quadrature.tip_cells == 4);
    CHECK(s.built.crack_quadrature.dropped_pieces == 0);
    REQUIRE(s.result.errors);
    CAPTURE(plain.result.errors->h1, s.result.errors->h1);
    CHECK(s.result.errors->h1 < 2.0 * plain.result.errors->h1 + 1e-12);
  }
  SECTION("integration.crack_tip_rule graded: the tip cells by quadtree, the same patch test") {
    ProblemSpec spec = linear_problem(PuKind::mls, 11, gradient);
    const ProblemSolution plain = solve_problem(spec);
    spec.cracks = {{{Vec2(0.31, 0.67), Vec2(0.31, 0.67) + 0.4 * along}}};
    spec.integration.crack_tip_rule = CrackTipRule::graded;
    const ProblemSolution s = solve_problem(spec);
    CHECK(s.built.crack_quadrature.tip_cells == 2);
    CHECK(s.built.crack_quadrature.near_tip_cells == 0);
    REQUIRE(s.result.errors);
    CHECK(s.result.errors->h1 < 2.0 * plain.result.errors->h1 + 1e-12);
  }
  SECTION("stabilized nodal integration cannot be cut: InputError") {
    ProblemSpec spec = linear_problem(PuKind::sibson, 7, gradient);
    spec.pu.order = 1;
    spec.integration.scheme = IntegrationScheme::stabilized_nodal;
    spec.cracks = {{{Vec2(0.0, 0.5), Vec2(0.5, 0.5)}}};
    CHECK_THROWS_AS(build_problem(spec), InputError);
  }
}
