// Node selection for enrichment on FE hats over (−1,1)², 4×4 cells (node (i, j) = 5j + i at
// (−1 + i/2, −1 + j/2)), and the per-node basis vector.
#include <catch2/catch.hpp>

#include "core/errors.hpp"
#include "enrichment/node_selection.hpp"
#include "enrichment/polynomial_basis.hpp"
#include "pu/fe_hats.hpp"

using namespace pum;
using Nodes = std::vector<Index>;

namespace {
const Box square{Vec2(-1.0, -1.0), Vec2(1.0, 1.0)};
}

TEST_CASE("node selection: circle and box", "[enrichment][selection]") {
  const FiniteElementHats pu(square, 4, 4, FeElement::q1_quadrilateral);
  CHECK(nodes_inside_circle(pu, Vec2::Zero(), 0.75) == Nodes{6, 7, 8, 11, 12, 13, 16, 17, 18});
  CHECK(nodes_inside_circle(pu, Vec2::Zero(), 0.5) == Nodes{7, 11, 12, 13, 17});  // closed disc: r = 0.5 counts
  CHECK(nodes_inside_circle(pu, Vec2(0.1, 0.1), 0.1).empty());
  CHECK(nodes_inside_circle(pu, Vec2::Zero(), 10.0).size() == 25);
  CHECK(nodes_inside_box(pu, Box{Vec2(-0.1, -0.1), Vec2(0.6, 0.6)}) == Nodes{12, 13, 17, 18});
  CHECK(nodes_inside_box(pu, Box{Vec2(0.5, 0.5), Vec2(0.5, 0.5)}) == Nodes{18});
  CHECK_THROWS_AS(nodes_inside_circle(pu, Vec2::Zero(), -1.0), InputError);
  CHECK_THROWS_AS(nodes_inside_box(pu, Box{Vec2(1.0, 0.0), Vec2(0.0, 1.0)}), InputError);
}

TEST_CASE("node selection: nodes whose support contains a point", "[enrichment][selection]") {
  const FiniteElementHats p1(square, 4, 4, FeElement::p1_triangle);
  const FiniteElementHats q1(square, 4, 4, FeElement::q1_quadrilateral);
  // (0.1, 0.2): cell [0, 0.5]², above its diagonal for P1.
  CHECK(nodes_whose_support_contains(p1, Vec2(0.1, 0.2)) == Nodes{12, 17, 18});
  CHECK(nodes_whose_support_contains(q1, Vec2(0.1, 0.2)) == Nodes{12, 13, 17, 18});
  CHECK(nodes_whose_support_box_contains(p1, Vec2(0.1, 0.2)) == Nodes{12, 13, 17, 18});
  // A mesh vertex lies inside only its own hat's (open) support, but in 9 support boxes.
  CHECK(nodes_whose_support_contains(p1, Vec2::Zero()) == Nodes{12});
  CHECK(nodes_whose_support_contains(q1, Vec2::Zero()) == Nodes{12});
  CHECK(nodes_whose_support_box_contains(q1, Vec2::Zero()) == Nodes{6, 7, 8, 11, 12, 13, 16, 17, 18});
  // Outside every support box: nothing (no PU evaluation outside the mesh).
  CHECK(nodes_whose_support_contains(q1, Vec2(3.0, 0.0)).empty());
}

TEST_CASE("node selection: the per-node basis vector", "[enrichment][selection]") {
  const auto quadratic = std::make_shared<const PolynomialBasis>(2, PolynomialFamily::monomial);
  const auto cubic = std::make_shared<const PolynomialBasis>(3, PolynomialFamily::legendre);
  auto bases = assign_basis(6, {1, 4}, quadratic);
  REQUIRE(bases.size() == 6);
  CHECK(bases[1] == quadratic);
  CHECK(bases[4] == quadratic);
  CHECK(bases[0] == nullptr);
  bases = assign_basis(6, {4, 5}, cubic, bases);  // later assignments win
  CHECK(bases[1] == quadratic);
  CHECK(bases[4] == cubic);
  CHECK(bases[5] == cubic);
  CHECK(assign_basis(3, {}, cubic) == std::vector<std::shared_ptr<const LocalBasis>>(3));
  CHECK_THROWS_AS(assign_basis(6, {6}, cubic), InputError);
  CHECK_THROWS_AS(assign_basis(6, {-1}, cubic), InputError);
  CHECK_THROWS_AS(assign_basis(6, {0}, nullptr), InputError);
  CHECK_THROWS_AS(assign_basis(5, {0}, cubic, bases), InputError);
}
