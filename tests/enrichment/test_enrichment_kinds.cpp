// Enrichment kinds behind one contract (EnrichmentFunctions): a kind defined here, in the test,
// plugs into build_node_bases and an approximation space without touching a library file; a
// later entry of a kind replaces an earlier one on its nodes, entries of different kinds stack in
// basis order with the constant first; nodes with the same entries share one basis; each kind
// reports its own integration needs, and invalid parameters are typed errors with their values.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "core/errors.hpp"
#include "enrichment/composite_basis.hpp"
#include "enrichment/corner_singular_enrichment.hpp"
#include "enrichment/enrichment_plan.hpp"
#include "enrichment/harmonic_enrichment.hpp"
#include "enrichment/polynomial_enrichment.hpp"
#include "pu/fe_hats.hpp"
#include "space/approximation_space.hpp"
#include "space_fit.hpp"

using namespace pum;

namespace {

/// The basis {s·x²}: one global function (GFEM style), ignoring the node.
class XSquaredBasis final : public LocalBasis {
 public:
  explicit XSquaredBasis(double s) : s_(s) {}
  int size() const override { return 1; }
  void evaluate(const Vec2& x, const Vec2&, double, Derivatives what, BasisEvaluation& out) const override {
    out.values.setConstant(1, s_ * x.x() * x.x());
    if (wants(what, Derivatives::gradients)) {
      out.gradients.resize(1, 2);
      out.gradients << 2.0 * s_ * x.x(), 0.0;
    }
    if (wants(what, Derivatives::hessians)) {
      out.hessians.resize(1, 3);
      out.hessians << 2.0 * s_, 0.0, 0.0;
    }
  }
  std::string name() const override { return "x_squared"; }

 private:
  double s_;
};

/// A kind known only to this file, placed before the polynomial part (place 5): it never holds
/// the constant, so a polynomial part after it must not either.
class XSquaredEnrichment final : public EnrichmentFunctions {
 public:
  explicit XSquaredEnrichment(double scale = 1.0) : scale_(scale) {
    if (!(scale != 0.0 && std::isfinite(scale))) throw EnrichmentError("scale", scale, "a finite number ≠ 0");
  }
  std::string_view kind() const override { return "x_squared"; }
  int basis_place() const override { return 5; }
  BasisPart local_basis(const BasisContext&) const override { return {std::make_shared<XSquaredBasis>(scale_), false}; }
  IntegrationNeeds integration_needs() const override { return {4, false, {}}; }
  int polynomial_degree() const override { return 2; }
  std::vector<EnrichmentParameter> describe() const override { return {{"scale", scale_}}; }
  double scale() const { return scale_; }

 private:
  double scale_;
};

std::vector<Vec2> random_points(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x;
  for (int k = 0; k < count; ++k) x.emplace_back(u(rng), u(rng));
  return x;
}

std::vector<Index> all_nodes(Index n) {
  std::vector<Index> nodes(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) nodes[static_cast<std::size_t>(i)] = i;
  return nodes;
}

/// The first function of a node's basis: value 1, gradient 0.
void check_constant_first(const LocalBasis& basis) {
  BasisEvaluation e;
  basis.evaluate(Vec2(0.3, -0.2), Vec2(0.1, 0.1), 0.5, Derivatives::hessians, e);
  CHECK(e.values[0] == 1.0);
  CHECK(e.gradients.row(0).norm() == 0.0);
  CHECK(e.hessians.row(0).norm() == 0.0);
}

}  // namespace

TEST_CASE("a kind defined outside the library plugs into build_node_bases and a space", "[enrichment][kinds]") {
  const Box unit{Vec2(0.0, 0.0), Vec2(1.0, 1.0)};
  const auto pu = std::make_shared<const FiniteElementHats>(unit, 4, 4, FeElement::q1_quadrilateral);
  const Index n = pu->node_count();
  const auto x_squared = std::make_shared<XSquaredEnrichment>(0.5);
  const auto bases = build_node_bases(n, {{x_squared, all_nodes(n)}}, ApproximationForm::pum, 1);
  // {1} is put first: the kind's part has no constant.
  for (const auto& b : bases) {
    REQUIRE(b);
    CHECK(b->size() == 2);
    check_constant_first(*b);
    CHECK(b == bases.front());
  }
  // Q1 hats reproduce bilinears only; the enriched space holds x² (Σ φ_i x² = x²) and x²y.
  const ApproximationSpace enriched(pu, bases), plain(pu);
  CHECK(enriched.dof_count() == 2 * n);
  const auto x = random_points(300, 5u);
  const auto u = [](const Vec2& p) { return 1.0 + p.x() - 2.0 * p.x() * p.x() + 3.0 * p.x() * p.x() * p.y(); };
  const double r_enriched = test::fit_residual(enriched, x, u), r_plain = test::fit_residual(plain, x, u);
  INFO("r_enriched = " << r_enriched << ", r_plain = " << r_plain);
  CHECK(r_enriched < 1e-12);
  CHECK(r_plain > 1e-3);
  CHECK(max_enrichment_degree(n, {{x_squared, {0}}}) == 2);
}

TEST_CASE("parts stack in basis order with the constant first, whatever the entry order", "[enrichment][kinds]") {
  const auto x_squared = std::make_shared<XSquaredEnrichment>();
  const auto p2 = std::make_shared<PolynomialEnrichment>(2, PolynomialFamily::monomial);
  const auto h3 = std::make_shared<HarmonicEnrichment>(3);
  const auto corner = std::make_shared<CornerSingularEnrichment>(Vec2(0.0, 0.0), 0.0);
  // Node 0: every kind, listed against basis order. Node 1: polynomial and harmonic.
  const std::vector<Enrichment> plan = {{corner, {0}}, {h3, {0, 1}}, {p2, {0, 1}}, {x_squared, {0}}};
  const auto pum = build_node_bases(2, plan, ApproximationForm::pum, 1);
  const auto* all = dynamic_cast<const CompositeBasis*>(pum[0].get());
  REQUIRE(all);
  // {1}, x², P2 without its constant (x² came first), harmonic degrees 1..3, g.
  REQUIRE(all->part_count() == 5);
  CHECK(all->part(0).name() == "constant");
  CHECK(all->part(1).name() == "x_squared");
  CHECK(all->part(2).name() == "polynomial(degree=2, family=monomial, constant=false)");
  CHECK(all->part(3).name() == "harmonic(degree=3, lowest=1)");
  CHECK(all->part(4).name().rfind("corner_singular(", 0) == 0);
  CHECK(all->size() == 1 + 1 + 5 + 6 + 1);
  check_constant_first(*pum[0]);
  // Without x², the polynomial part holds the constant and the harmonic part leaves it out.
  const auto* two = dynamic_cast<const CompositeBasis*>(pum[1].get());
  REQUIRE(two);
  REQUIRE(two->part_count() == 2);
  CHECK(two->part(0).name() == "polynomial(degree=2, family=monomial, constant=true)");
  CHECK(two->part(1).name() == "harmonic(degree=3, lowest=1)");
  check_constant_first(*pum[1]);
  // hp-cloud on a PU of consistency 1: {1}, then only what the PU lacks.
  const auto hp = build_node_bases(2, plan, ApproximationForm::hp_cloud, 1);
  CHECK(hp[0]->size() == 1 + 1 + 3 + 4 + 1);
  check_constant_first(*hp[0]);
}

TEST_CASE("a later entry of a kind replaces an earlier one on its nodes; equal entries share a basis", "[enrichment][kinds]") {
  const auto a = std::make_shared<XSquaredEnrichment>(1.0), b = std::make_shared<XSquaredEnrichment>(-2.0);
  const auto p3 = std::make_shared<PolynomialEnrichment>(3);
  // x² (a) on 0..3, then x² (b) on 2..4 replaces a on 2 and 3; P3 on 1, 3 and 5 stacks.
  const std::vector<Enrichment> plan = {{a, {0, 1, 2, 3}}, {b, {2, 3, 4}}, {p3, {1, 3, 5}}};
  const auto bases = build_node_bases(7, plan, ApproximationForm::pum, 1);
  CHECK(bases[0]->size() == 2);           // {1}, a
  CHECK(bases[1]->size() == 1 + 1 + 9);   // {1}, a, P3 \ {1}
  CHECK(bases[2]->size() == 2);           // {1}, b
  CHECK(bases[3]->size() == 1 + 1 + 9);   // {1}, b, P3 \ {1}
  CHECK(bases[4]->size() == 2);
  CHECK(bases[5]->size() == 10);          // P3
  CHECK(bases[6] == nullptr);
  // Which x² a node holds: the value of its second function at x = (1, 0).
  BasisEvaluation e;
  const auto second = [&](Index i) {
    bases[static_cast<std::size_t>(i)]->evaluate(Vec2(1.0, 0.0), Vec2(0.0, 0.0), 1.0, Derivatives::values, e);
    return e.values[1];
  };
  CHECK(second(0) == 1.0);
  CHECK(second(1) == 1.0);
  CHECK(second(2) == -2.0);
  CHECK(second(3) == -2.0);
  CHECK(second(4) == -2.0);
  // Nodes with the same entries share one object; different entries do not.
  CHECK(bases[2] == bases[4]);
  CHECK(bases[0] != bases[2]);
  CHECK(bases[1] != bases[3]);
  // A later entry of the same kind on every node leaves no trace of the earlier one.
  const auto replaced = build_node_bases(2, {{p3, {0, 1}}, {std::make_shared<PolynomialEnrichment>(1), {0, 1}}},
                                         ApproximationForm::pum, 1);
  CHECK(replaced[0]->size() == 3);
  CHECK(replaced[0] == replaced[1]);
  CHECK(max_enrichment_degree(2, {{p3, {0, 1}}, {std::make_shared<PolynomialEnrichment>(1), {0, 1}}}) == 1);
}

TEST_CASE("each kind reports its parts, integration needs and parameters", "[enrichment][kinds]") {
  const PolynomialEnrichment p3(3, PolynomialFamily::monomial);
  CHECK(p3.kind() == "polynomial");
  CHECK(p3.polynomial_degree() == 3);
  CHECK(p3.integration_needs().degree_increase == 6);
  CHECK_FALSE(p3.integration_needs().singular);
  const auto p3_parameters = p3.describe();
  REQUIRE(p3_parameters.size() == 2);
  CHECK(p3_parameters[0].name == "degree");
  CHECK(std::get<int>(p3_parameters[0].value) == 3);
  CHECK(std::get<std::string>(p3_parameters[1].value) == "monomial");
  // Parts by form: PUM from degree 0, hp-cloud from k + 1; nothing when the PU reproduces degree p.
  CHECK(p3.local_basis({ApproximationForm::pum, 1, false}).basis->size() == 10);
  CHECK(p3.local_basis({ApproximationForm::pum, 1, false}).starts_with_constant);
  CHECK(p3.local_basis({ApproximationForm::hp_cloud, 1, true}).basis->size() == 7);
  CHECK(p3.local_basis({ApproximationForm::hp_cloud, 3, true}).basis == nullptr);
  CHECK(HarmonicEnrichment(2).local_basis({ApproximationForm::pum, 1, false}).basis->size() == 5);
  CHECK(HarmonicEnrichment(2).local_basis({ApproximationForm::pum, 1, true}).basis->size() == 4);
  CHECK(HarmonicEnrichment(2).integration_needs().degree_increase == 4);

  const CornerSingularEnrichment corner(Vec2(0.5, -0.25), 0.1, std::numbers::pi);
  CHECK(corner.polynomial_degree() == 0);
  const IntegrationNeeds c = corner.integration_needs();
  CHECK(c.degree_increase == 4);
  CHECK(c.singular);
  REQUIRE(c.singular_points.size() == 1);
  CHECK(c.singular_points[0] == Vec2(0.5, -0.25));
  const auto basis = corner.local_basis({ApproximationForm::pum, 1, true});
  CHECK(basis.basis->size() == 1);
  CHECK_FALSE(basis.starts_with_constant);
  CHECK(std::get<double>(corner.describe()[2].value) == std::numbers::pi);

  // Together: the largest smooth increase plus the largest singular one, the points of all.
  const CornerSingularEnrichment other(Vec2(1.0, 1.0), 0.0, 0.5 * std::numbers::pi);
  const IntegrationNeeds all = combine({p3.integration_needs(), c, HarmonicEnrichment(5).integration_needs(),
                                        other.integration_needs(), c});
  CHECK(all.degree_increase == 10 + 4);
  CHECK(all.singular);
  CHECK(all.singular_points == std::vector<Vec2>{Vec2(0.5, -0.25), Vec2(1.0, 1.0)});
  CHECK(combine({}).degree_increase == 0);
  CHECK_FALSE(combine({}).singular);
}

TEST_CASE("invalid kind parameters are typed errors with their values", "[enrichment][kinds]") {
  const auto check = [](auto make, const std::string& parameter, double value) {
    try {
      make();
      FAIL("no EnrichmentError for " << parameter << " = " << value);
    } catch (const EnrichmentError& e) {
      CHECK(e.parameter() == parameter);
      CHECK(e.value == value);
      CHECK(e.detail().find("expected ") == 0);
    }
  };
  for (int bad : {0, 11, -3}) {
    check([&] { PolynomialEnrichment(bad, PolynomialFamily::legendre); }, "degree", bad);
    check([&] { HarmonicEnrichment{bad}; }, "degree", bad);
  }
  check([] { CornerSingularEnrichment(Vec2(0.0, 0.0), 0.0, 0.0); }, "interior_angle", 0.0);
  check([] { CornerSingularEnrichment(Vec2(0.0, 0.0), 0.0, 7.0); }, "interior_angle", 7.0);
  check([] { CornerSingularEnrichment(Vec2(0.0, 0.0), INFINITY); }, "theta0", INFINITY);
  CHECK_NOTHROW(CornerSingularEnrichment(Vec2(0.0, 0.0), 0.0, 2.0 * std::numbers::pi));
  CHECK_NOTHROW(PolynomialEnrichment(10));
  // An EnrichmentError is an input error: one that escapes io still reads as bad input.
  CHECK_THROWS_AS(PolynomialEnrichment(11), InputError);
  try {
    PolynomialEnrichment(11);
  } catch (const EnrichmentError& e) {
    CHECK(e.detail() == "expected an integer 1..10, got 11");
  }
  CHECK_THROWS_AS(build_node_bases(1, {{nullptr, {0}}}, ApproximationForm::pum, 1), std::invalid_argument);
}
