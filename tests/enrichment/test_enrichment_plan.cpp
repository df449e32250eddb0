// Which nodes get which functions: the per-node bases of build_node_bases for the PUM and
// hp-cloud forms, replacement of an enrichment of the same kind, and the hierarchical
// polynomial and harmonic bases the hp-cloud form uses.
#include <catch2/catch.hpp>
#include <cmath>

#include "basis_checks.hpp"
#include "core/errors.hpp"
#include "enrichment/composite_basis.hpp"
#include "enrichment/corner_singular_enrichment.hpp"
#include "enrichment/enrichment_plan.hpp"
#include "enrichment/harmonic_basis.hpp"
#include "enrichment/polynomial_basis.hpp"
#include "enrichment/polynomial_enrichment.hpp"

using namespace pum;

namespace {

Enrichment polynomial(int degree, std::vector<Index> nodes) {
  return {std::make_shared<PolynomialEnrichment>(degree), std::move(nodes)};
}

}  // namespace

TEST_CASE("build_node_bases: sizes by form, replacement and sharing", "[enrichment][plan]") {
  const Enrichment corner{std::make_shared<CornerSingularEnrichment>(Vec2(0.0, 0.0), 0.0), {3, 4}};
  // Degree 2 everywhere, then degree 4 on nodes 0 and 1 (replaces), corner function on 3 and 4.
  const std::vector<Enrichment> plan = {polynomial(2, {0, 1, 2, 3}), polynomial(4, {0, 1}), corner};
  const auto pum = build_node_bases(6, plan, ApproximationForm::pum, 1);
  REQUIRE(pum.size() == 6);
  CHECK(pum[0]->size() == 15);  // P4
  CHECK(pum[2]->size() == 6);   // P2
  CHECK(pum[3]->size() == 7);   // P2 + g
  CHECK(pum[4]->size() == 2);   // {1} + g: the constant is put first when no part has it
  CHECK(pum[5] == nullptr);     // never enriched: the plain PU function
  CHECK(pum[0] == pum[1]);      // same parts, one object
  CHECK(max_enrichment_degree(6, plan) == 4);
  // The first function of every enriched node is the constant (the PU function itself).
  BasisEvaluation e;
  for (Index i : {0, 2, 3, 4}) {
    pum[static_cast<std::size_t>(i)]->evaluate(Vec2(0.3, -0.2), Vec2(0.1, 0.1), 0.5, Derivatives::hessians, e);
    CHECK(e.values[0] == 1.0);
    CHECK(e.gradients.row(0).norm() == 0.0);
  }

  // hp-cloud on a PU of consistency 1: {1} + degrees 2..p; P1 enrichment adds nothing.
  const auto hp = build_node_bases(6, plan, ApproximationForm::hp_cloud, 1);
  CHECK(hp[0]->size() == 1 + 12);  // 15 − {1, ξ, η}
  CHECK(hp[2]->size() == 1 + 3);
  CHECK(hp[3]->size() == 1 + 3 + 1);
  CHECK(hp[4]->size() == 2);
  const auto linear = build_node_bases(3, {polynomial(1, {0, 1, 2})}, ApproximationForm::hp_cloud, 1);
  for (const auto& b : linear) CHECK(b->size() == 1);
  // On a Shepard PU (k = 0) hp-cloud and PUM have the same number of functions.
  const auto shepard = build_node_bases(2, {polynomial(3, {0, 1})}, ApproximationForm::hp_cloud, 0);
  CHECK(shepard[0]->size() == 10);

  CHECK_THROWS_AS(build_node_bases(2, {polynomial(2, {2})}, ApproximationForm::pum, 1), InputError);
  CHECK_THROWS_AS(build_node_bases(2, {polynomial(11, {0})}, ApproximationForm::pum, 1), InputError);
  // The kind rejects the degree when it is made, naming the parameter and the value (io adds the
  // JSON path); a node index outside the node range names the entry.
  try {
    build_node_bases(2, {polynomial(2, {0}), polynomial(0, {1})}, ApproximationForm::pum, 1);
    FAIL("no error for degree 0");
  } catch (const EnrichmentError& err) {
    CHECK(err.parameter() == "degree");
    CHECK(err.value == 0.0);
  }
  try {
    build_node_bases(2, {polynomial(2, {0}), polynomial(3, {2})}, ApproximationForm::pum, 1);
    FAIL("no error for node 2 of 2");
  } catch (const EnrichmentError& err) {
    CHECK(err.parameter() == "nodes");
    CHECK(err.value == 2.0);
    CHECK(err.entry == 1);
  }
}

TEST_CASE("hierarchical polynomial and harmonic bases hold exactly the degrees asked for", "[enrichment][plan]") {
  const Vec2 x(0.37, -0.21), c(0.1, 0.05);
  const double rho = 0.4;
  for (const PolynomialFamily family : {PolynomialFamily::monomial, PolynomialFamily::legendre}) {
    const PolynomialBasis full(5, family, true);
    const PolynomialBasis upper = PolynomialBasis::with_degrees(2, 5, family);
    CHECK(upper.size() == full.size() - 3);
    CHECK(upper.lowest_degree() == 2);
    CHECK(!upper.includes_constant());
    BasisEvaluation a, b;
    full.evaluate(x, c, rho, Derivatives::hessians, a);
    upper.evaluate(x, c, rho, Derivatives::hessians, b);
    // Same functions as the full basis without its first three, in the same order.
    for (int k = 0; k < upper.size(); ++k) {
      CHECK(upper.exponents(k) == full.exponents(k + 3));
      CHECK(b.values[k] == a.values[k + 3]);
      CHECK((b.gradients.row(k) - a.gradients.row(k + 3)).norm() == 0.0);
      CHECK((b.hessians.row(k) - a.hessians.row(k + 3)).norm() == 0.0);
    }
    CHECK(test::max_derivative_error(upper, x, c, rho, 1e-4) < 1e-7);
  }
  CHECK_THROWS_AS(PolynomialBasis::with_degrees(3, 2, PolynomialFamily::monomial), InputError);

  const HarmonicBasis full(4), upper(2, 4);
  CHECK(upper.size() == full.size() - 3);  // without 1, Re w, Im w
  BasisEvaluation a, b;
  full.evaluate(x, c, rho, Derivatives::hessians, a);
  upper.evaluate(x, c, rho, Derivatives::hessians, b);
  for (int k = 0; k < upper.size(); ++k) {
    CHECK(b.values[k] == a.values[k + 3]);
    CHECK((b.gradients.row(k) - a.gradients.row(k + 3)).norm() == 0.0);
    CHECK((b.hessians.row(k) - a.hessians.row(k + 3)).norm() == 0.0);
  }
  CHECK(test::max_derivative_error(upper, x, c, rho, 1e-4) < 1e-7);
  CHECK(HarmonicBasis(1, 1).size() == 2);
  CHECK_THROWS_AS(HarmonicBasis(3, 2), InputError);
}
