// The crack enrichments: branch functions (derivatives against differences, harmonic, zero normal
// derivative on the faces, finite at the tip), the shifted jump, the node selection on grids with
// known answers (FE P1/Q1 hats, circular and square supports; the crack between node rows and
// through them), and spaces that reproduce the crack fields to round-off.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "basis_checks.hpp"
#include "enrichment/crack_selection.hpp"
#include "enrichment/crack_tip_enrichment.hpp"
#include "enrichment/enrichment_plan.hpp"
#include "enrichment/heaviside_enrichment.hpp"
#include "geometry/node_cloud.hpp"
#include "pu/fe_hats.hpp"
#include "pu/shepard.hpp"
#include "space/approximation_space.hpp"
#include "space_fit.hpp"

using namespace pum;

namespace {

constexpr double pi = std::numbers::pi;
const Box square{{-1.0, -1.0}, {1.0, 1.0}};

/// The benchmark's edge crack: from (−1, 0) on ∂Ω to the tip (0, 0).
Crack edge_crack() { return place_cracks({{{-1.0, 0.0}, {0.0, 0.0}}}, Domain::rectangle(square)).front(); }

std::vector<Vec2> points_off_crack(int count, unsigned seed, double gap = 1e-3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec2> x;
  while (static_cast<int>(x.size()) < count) {
    const Vec2 p(u(rng), u(rng));
    if (std::abs(p.y()) > gap || p.x() > gap) x.push_back(p);
  }
  return x;
}

std::shared_ptr<const Shepard> shepard_grid(Index n, double radius, SupportShape shape) {
  NodeCloud nodes = regular_grid(square, n, n);
  const auto count = static_cast<std::size_t>(nodes.size());
  return std::make_shared<const Shepard>(Supports{std::move(nodes), std::vector<double>(count, radius), shape},
                                         WeightParams{});
}

/// Node indices of grid points (i, j) of an n × n grid.
std::vector<Index> grid_nodes(Index n, const std::vector<std::pair<int, int>>& ij) {
  std::vector<Index> out;
  for (auto [i, j] : ij) out.push_back(j * n + i);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("crack tip functions: derivatives match differences", "[enrichment][crack]") {
  const auto functions = GENERATE(BranchFunctions::scalar, BranchFunctions::elastic);
  const double angle = GENERATE(0.0, pi / 6, -2.0);
  const CrackTip tip{{0.2, -0.1}, {std::cos(angle), std::sin(angle)}, {}};
  const CrackTipBasis basis(tip, functions, functions == BranchFunctions::scalar ? 3 : 1);
  CHECK(basis.size() == (functions == BranchFunctions::scalar ? 3 : 4));
  for (const Vec2& local : {Vec2(0.3, 0.2), Vec2(-0.25, 0.1), Vec2(-0.3, -0.05), Vec2(0.05, -0.4)}) {
    const Vec2 x = tip.point + local.x() * tip.direction + local.y() * Vec2(-tip.direction.y(), tip.direction.x());
    INFO("local point " << local.transpose());
    CHECK(test::max_derivative_error(basis, x, x, 1.0, 1e-4) < 1e-7);
  }
}

TEST_CASE("crack tip functions with a cut-off: χF, derivatives match differences", "[enrichment][crack]") {
  const auto functions = GENERATE(BranchFunctions::scalar, BranchFunctions::elastic);
  const double angle = pi / 6;
  const CrackTip tip{{0.2, -0.1}, {std::cos(angle), std::sin(angle)}, {}};
  const TipCutoff cutoff{0.2, 0.5};
  const int terms = functions == BranchFunctions::scalar ? 2 : 1;
  const CrackTipBasis plain(tip, functions, terms), cut(tip, functions, terms, cutoff);
  const Vec2 e1 = tip.direction, e2(-e1.y(), e1.x());
  BasisEvaluation p, c;
  for (const double r : {0.05, 0.19, 0.23, 0.35, 0.49, 0.51, 0.7})
    for (const double theta : {-2.5, -0.3, 1.0, 3.0}) {
      const Vec2 x = tip.point + r * (std::cos(theta) * e1 + std::sin(theta) * e2);
      INFO("r " << r << ", theta " << theta);
      plain.evaluate(x, x, 1.0, Derivatives::hessians, p);
      cut.evaluate(x, x, 1.0, Derivatives::hessians, c);
      const double t = std::clamp((r - 0.2) / 0.3, 0.0, 1.0);
      const double chi = 1.0 - t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
      // Inside r0 the branch functions themselves, to the last bit; beyond r1 nothing.
      if (r < 0.2) {
        CHECK(c.values == p.values);
        CHECK(c.gradients == p.gradients);
        CHECK(c.hessians == p.hessians);
      }
      if (r > 0.5) {
        CHECK(c.values.isZero(0.0));
        CHECK(c.gradients.isZero(0.0));
      }
      CHECK((c.values - chi * p.values).cwiseAbs().maxCoeff() < 1e-15);
      if (r > 0.21 && r < 0.49) CHECK(test::max_derivative_error(cut, x, x, 1.0, 1e-5) < 1e-6);
    }
  CHECK(cut.name().find("cutoff=[0.2, 0.5]") != std::string::npos);
  CHECK_THROWS_AS(CrackTipEnrichment(0, CrackEnd::end, tip, functions, terms, TipCutoff{0.5, 0.5}), EnrichmentError);
  CHECK_THROWS_AS(CrackTipEnrichment(0, CrackEnd::end, tip, functions, terms, TipCutoff{-0.1, 0.5}), EnrichmentError);
}

TEST_CASE("crack tip functions: closed forms, harmonic, traction-free faces, finite at the tip", "[enrichment][crack]") {
  const double angle = pi / 6;
  const CrackTip tip{{0.1, 0.3}, {std::cos(angle), std::sin(angle)}, {}};
  const Vec2 e1 = tip.direction, e2(-e1.y(), e1.x());
  const CrackTipBasis scalar(tip, BranchFunctions::scalar, 3), elastic(tip, BranchFunctions::elastic);
  BasisEvaluation s, e;
  for (double theta : {-3.0, -1.0, 0.0, 0.5, 2.5, pi}) {
    const double r = 0.37;
    const Vec2 x = tip.point + r * (std::cos(theta) * e1 + std::sin(theta) * e2);
    scalar.evaluate(x, x, 1.0, Derivatives::hessians, s);
    elastic.evaluate(x, x, 1.0, Derivatives::hessians, e);
    for (int k = 0; k < 3; ++k) {
      const double lambda = k + 0.5;
      CHECK(s.values[k] == Approx(std::pow(r, lambda) * std::sin(lambda * theta)).margin(1e-14));
      CHECK(std::abs(s.hessians(k, 0) + s.hessians(k, 2)) < 1e-12 * s.hessians.row(k).cwiseAbs().maxCoeff());
    }
    const double sr = std::sqrt(r);
    CHECK(e.values[0] == Approx(sr * std::sin(theta / 2)).margin(1e-14));
    CHECK(e.values[1] == Approx(sr * std::cos(theta / 2)).margin(1e-14));
    CHECK(e.values[2] == Approx(sr * std::sin(theta / 2) * std::sin(theta)).margin(1e-14));
    CHECK(e.values[3] == Approx(sr * std::cos(theta / 2) * std::sin(theta)).margin(1e-14));
  }
  // ∂u/∂n = 0 on the faces (θ = ±π): the e2-component of every scalar gradient.
  for (double side : {1.0, -1.0}) {
    const Vec2 face = tip.point - 0.4 * e1 + side * 1e-12 * e2;
    scalar.evaluate(face, face, 1.0, Derivatives::gradients, s);
    for (int k = 0; k < 3; ++k) CHECK(std::abs(s.gradients.row(k).dot(e2)) < 1e-10);
    // The jump across the faces: √r sin(±π/2) = ±√r.
    CHECK(s.values[0] == Approx(side * std::sqrt(0.4)));
  }
  // On the faces' line itself θ = +π: the + face's values, zero normal derivative.
  const CrackTip straight{{0.0, 0.0}, {1.0, 0.0}, {}};
  const CrackTipBasis on_line(straight, BranchFunctions::scalar, 3);
  on_line.evaluate(Vec2(-0.4, 0.0), Vec2(0, 0), 1.0, Derivatives::gradients, s);
  CHECK(s.values[0] == Approx(std::sqrt(0.4)));
  for (int k = 0; k < 3; ++k) CHECK(std::abs(s.gradients(k, 1)) < 1e-15);
  // At the tip: zeros, never inf or NaN.
  for (const CrackTipBasis* b : {&scalar, &elastic}) {
    b->evaluate(tip.point, tip.point, 1.0, Derivatives::hessians, s);
    CHECK(s.values.isZero(0.0));
    CHECK(s.gradients.isZero(0.0));
    CHECK(s.hessians.isZero(0.0));
  }
  CHECK_THROWS_AS(CrackTipEnrichment(0, CrackEnd::end, tip, BranchFunctions::scalar, 0), EnrichmentError);
  CHECK_THROWS_AS(CrackTipEnrichment(0, CrackEnd::end, tip, BranchFunctions::elastic, 2), EnrichmentError);
  CHECK_THROWS_AS(CrackTipEnrichment(-1, CrackEnd::end, tip), EnrichmentError);
  const CrackTipEnrichment kind(0, CrackEnd::end, tip);
  CHECK(kind.integration_needs().singular);
  CHECK(kind.integration_needs().singular_points == std::vector<Vec2>{tip.point});
}

TEST_CASE("heaviside: the shifted jump", "[enrichment][crack]") {
  const auto crack = std::make_shared<const Crack>(edge_crack());
  const HeavisideBasis h(crack);
  BasisEvaluation e;
  const Vec2 above(-0.5, 0.1), below(-0.5, -0.1), on(-0.5, 0.0);
  h.evaluate(above, below, 1.0, Derivatives::hessians, e);
  CHECK(e.values[0] == 2.0);
  CHECK(e.gradients.isZero(0.0));
  CHECK(e.hessians.isZero(0.0));
  h.evaluate(below, above, 1.0, Derivatives::values, e);
  CHECK(e.values[0] == -2.0);
  h.evaluate(above, Vec2(-0.3, 0.4), 1.0, Derivatives::values, e);
  CHECK(e.values[0] == 0.0);
  // A node on the crack counts as the + side: zero above, −2 below.
  h.evaluate(above, on, 1.0, Derivatives::values, e);
  CHECK(e.values[0] == 0.0);
  h.evaluate(below, on, 1.0, Derivatives::values, e);
  CHECK(e.values[0] == -2.0);
  CHECK(HeavisideEnrichment(0, crack).integration_needs().degree_increase == 0);
  CHECK_THROWS_AS(HeavisideEnrichment(-1, crack), EnrichmentError);
}

TEST_CASE("crack node selection: FE hats, crack through a node row (11 × 11)", "[enrichment][crack]") {
  const Crack crack = edge_crack();
  const Vec2 tip = crack.frame(CrackEnd::end).point;
  SECTION("P1") {
    const FiniteElementHats pu(square, 10, 10, FeElement::p1_triangle);
    // The hexagons of the nodes on y = 0 left of the tip; the rows above and below have the crack
    // on their supports' boundaries.
    CHECK(nodes_cut_by_crack(pu, crack) == grid_nodes(11, {{0, 5}, {1, 5}, {2, 5}, {3, 5}, {4, 5}}));
    CHECK(nodes_near_tip(pu, tip) == grid_nodes(11, {{5, 5}}));
    // Geometric: the 21 nodes within 0.5 (|i|, |j| ≤ 2 without the four corners).
    CHECK(nodes_near_tip(pu, tip, 0.5).size() == 21);
  }
  SECTION("Q1") {
    const FiniteElementHats pu(square, 10, 10, FeElement::q1_quadrilateral);
    CHECK(nodes_cut_by_crack(pu, crack) == grid_nodes(11, {{0, 5}, {1, 5}, {2, 5}, {3, 5}, {4, 5}}));
    CHECK(nodes_near_tip(pu, tip) == grid_nodes(11, {{5, 5}}));
  }
}

TEST_CASE("crack node selection: FE hats, crack between node rows (10 × 10)", "[enrichment][crack]") {
  const Crack crack = edge_crack();
  const Vec2 tip = crack.frame(CrackEnd::end).point;
  SECTION("P1") {
    // The tip (0, 0) is the centre of cell (4, 4), on its diagonal: inside the supports of (4, 4)
    // and (5, 5), on the boundary of those of (5, 4) and (4, 5). The crack from the left edge to
    // the tip cuts rows 4 (i ≤ 3) and 5 (i ≤ 4: for (4, 5) it ends on its support's diagonal edge).
    const FiniteElementHats pu(square, 9, 9, FeElement::p1_triangle);
    CHECK(nodes_cut_by_crack(pu, crack) ==
          grid_nodes(10, {{0, 4}, {1, 4}, {2, 4}, {3, 4}, {0, 5}, {1, 5}, {2, 5}, {3, 5}, {4, 5}}));
    CHECK(nodes_near_tip(pu, tip) == grid_nodes(10, {{4, 4}, {5, 5}}));
  }
  SECTION("Q1") {
    const FiniteElementHats pu(square, 9, 9, FeElement::q1_quadrilateral);
    CHECK(nodes_cut_by_crack(pu, crack) ==
          grid_nodes(10, {{0, 4}, {1, 4}, {2, 4}, {3, 4}, {0, 5}, {1, 5}, {2, 5}, {3, 5}}));
    CHECK(nodes_near_tip(pu, tip) == grid_nodes(10, {{4, 4}, {5, 4}, {4, 5}, {5, 5}}));
  }
}

TEST_CASE("crack node selection: circular and square supports", "[enrichment][crack]") {
  const Crack crack = edge_crack();
  const Vec2 tip = crack.frame(CrackEnd::end).point;
  SECTION("circles of radius 0.4 on 11 × 11") {
    // Rows y = 0, ±0.2 meet the crack; a support is cut where its chord ends left of the tip
    // (x_i ≤ −0.4 for y = 0, tip on the rim at x_i = −0.4; x_i ≤ −√0.12 for y = ±0.2); the
    // nine nodes with |x_i| < 0.4 hold the tip, (±0.4, 0) have it on the rim.
    const auto pu = shepard_grid(11, 0.4, SupportShape::circle);
    std::vector<std::pair<int, int>> cut;
    for (int j : {4, 5, 6})
      for (int i = 0; i <= 3; ++i) cut.push_back({i, j});
    CHECK(nodes_cut_by_crack(*pu, crack) == grid_nodes(11, cut));
    std::vector<std::pair<int, int>> around;
    for (int j : {4, 5, 6})
      for (int i : {4, 5, 6}) around.push_back({i, j});
    CHECK(nodes_near_tip(*pu, tip) == grid_nodes(11, around));
  }
  SECTION("squares of half-width 0.3 on 11 × 11") {
    const auto pu = shepard_grid(11, 0.3, SupportShape::rectangle);
    std::vector<std::pair<int, int>> cut, around;
    for (int j : {4, 5, 6}) {
      for (int i = 0; i <= 3; ++i) cut.push_back({i, j});
      for (int i : {4, 5, 6}) around.push_back({i, j});
    }
    CHECK(nodes_cut_by_crack(*pu, crack) == grid_nodes(11, cut));
    CHECK(nodes_near_tip(*pu, tip) == grid_nodes(11, around));
  }
  SECTION("circles of radius 1.5·h on 10 × 10: the crack between the rows") {
    // h = 2/9, ρ = 1.5·h = 1/3: the rows y = ±1/3 are tangent to the crack line (not cut).
    const auto pu = shepard_grid(10, 1.0 / 3.0, SupportShape::circle);
    const auto cut = nodes_cut_by_crack(*pu, crack);
    // Rows j = 4, 5 (y = ∓1/9): chord half-width √(1/9 − 1/81) = √8/9; cut iff x_i + √8/9 ≤ 0.
    std::vector<std::pair<int, int>> expected;
    for (int j : {4, 5})
      for (int i = 0; i < 10; ++i)
        if (-1.0 + 2.0 * i / 9.0 + std::sqrt(8.0) / 9.0 <= 0.0) expected.push_back({i, j});
    CHECK(expected.size() == 8);
    CHECK(cut == grid_nodes(10, expected));
  }
  CHECK_THROWS_AS(nodes_near_tip(*shepard_grid(3, 1.0, SupportShape::circle), tip, -1.0), InputError);
}

TEST_CASE("crack enrichment: the space reproduces the crack fields", "[enrichment][crack]") {
  const auto crack = std::make_shared<const Crack>(edge_crack());
  const CrackTip tip = crack->frame(CrackEnd::end);
  const auto element = GENERATE(FeElement::p1_triangle, FeElement::q1_quadrilateral);
  const auto pu = std::make_shared<const FiniteElementHats>(square, 8, 8, element);
  const std::vector<Vec2> x = points_off_crack(500, 7u);
  SECTION("the tip field with the next term, tip functions on every node") {
    std::vector<Enrichment> plan{{std::make_shared<CrackTipEnrichment>(0, CrackEnd::end, tip, BranchFunctions::scalar, 2), {}}};
    for (Index i = 0; i < pu->node_count(); ++i) plan[0].nodes.push_back(i);
    const ApproximationSpace space(pu, build_node_bases(pu->node_count(), plan, ApproximationForm::pum, 1));
    const auto u = [&](const Vec2& p) {
      const TipPolar q = tip.polar(p);
      return std::sqrt(2.0 * q.r / pi) * std::sin(q.theta / 2) + 0.3 * std::pow(q.r, 1.5) * std::sin(1.5 * q.theta) +
             0.2 * p.x() - 0.1;
    };
    CHECK(test::fit_residual(space, x, u) < 1e-12);
    const ApproximationSpace plain(pu);
    CHECK(test::fit_residual(plain, x, u) > 1e-3);
  }
  SECTION("Shepard × {1, √r sin(θ/2)} holds the tip field plus a constant") {
    const auto shepard = shepard_grid(9, 0.4, SupportShape::circle);
    std::vector<Enrichment> plan{{std::make_shared<CrackTipEnrichment>(0, CrackEnd::end, tip), {}}};
    for (Index i = 0; i < shepard->node_count(); ++i) plan[0].nodes.push_back(i);
    const ApproximationSpace space(shepard, build_node_bases(shepard->node_count(), plan, ApproximationForm::pum, 0));
    const auto u = [&](const Vec2& p) {
      const TipPolar q = tip.polar(p);
      return 1.3 * std::sqrt(q.r) * std::sin(q.theta / 2) - 0.4;
    };
    CHECK(test::fit_residual(space, x, u) < 1e-12);
  }
  SECTION("a discontinuous piecewise-linear field, Heaviside on the cut supports of a crack through Ω") {
    const auto through =
        std::make_shared<const Crack>(place_cracks({{{-1.0, 0.1}, {1.0, 0.1}}}, Domain::rectangle(square)).front());
    std::vector<Enrichment> plan{{std::make_shared<HeavisideEnrichment>(0, through), nodes_cut_by_crack(*pu, *through)}};
    CHECK(plan[0].nodes.size() == 18);  // the two rows beside y = 0.1
    const ApproximationSpace space(pu, build_node_bases(pu->node_count(), plan, ApproximationForm::pum, 1));
    const auto u = [](const Vec2& p) { return p.y() > 0.1 ? 1.0 + p.x() - 2.0 * p.y() : 0.5 * p.x(); };
    std::vector<Vec2> y;
    for (const Vec2& p : points_off_crack(500, 11u))
      if (std::abs(p.y() - 0.1) > 1e-3) y.push_back(p);
    CHECK(test::fit_residual(space, y, u) < 1e-12);
    CHECK(test::fit_residual(ApproximationSpace(pu), y, u) > 1e-2);
  }
}

TEST_CASE("cut-off selection: supports inside a disc (circle, box, polygon)", "[enrichment][crack]") {
  const Vec2 tip(0.0, 0.0);
  SupportGeometry circle;
  circle.shape = SupportGeometry::Shape::circle;
  circle.centre = Vec2(0.3, 0.0);
  circle.radius = 0.2;
  circle.box = Box{{0.1, -0.2}, {0.5, 0.2}};
  CHECK(support_inside_disc(circle, tip, 0.5));  // reaches 0.5 exactly: closed disc
  CHECK_FALSE(support_inside_disc(circle, tip, 0.49));
  SupportGeometry box;
  box.box = Box{{-0.3, -0.4}, {0.3, 0.4}};
  CHECK(support_inside_disc(box, tip, 0.5));  // corners at 0.5
  CHECK_FALSE(support_inside_disc(box, tip, 0.499));
  // A non-convex L-shaped polygon: inside when its vertices are (the disc is convex).
  SupportGeometry ell;
  ell.shape = SupportGeometry::Shape::polygon;
  ell.polygon = {{0, 0}, {0.4, 0}, {0.4, 0.1}, {0.1, 0.1}, {0.1, 0.4}, {0, 0.4}};
  ell.box = Box{{0, 0}, {0.4, 0.4}};
  CHECK(support_inside_disc(ell, tip, 0.42));
  CHECK_FALSE(support_inside_disc(ell, tip, 0.41));  // (0.4, 0.1) is at 0.412
  // On a 5 × 5 grid of FE hats on [−1, 1]² (h = 0.5) only the centre node's support, the
  // hexagon of its six P1 elements reaching the corners (±0.5, ±0.5), fits into r ≤ 0.75.
  const FiniteElementHats hats(square, 4, 4, FeElement::p1_triangle);
  CHECK(nodes_inside_disc(hats, tip, 0.75) == std::vector<Index>{12});
  CHECK(nodes_inside_disc(hats, tip, 0.7).empty());
}
