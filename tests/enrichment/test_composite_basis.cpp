// Composite local bases (issue 5): the composite's functions are its parts' functions, block by
// block, bit for bit; analytic derivatives against central differences; flattening of nested
// composites; input errors; thread-safe evaluation; an ApproximationSpace with composite bases on
// some nodes (DOF counts, shape functions, reproduction of a quadratic plus the corner function).
// Also: the corner of a Domain (geometry) gives a CornerSingularBasis vanishing on both corner edges
// (here because geometry's tests do not link enrichment).
#include <catch2/catch.hpp>
#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <thread>

#include "basis_checks.hpp"
#include "core/errors.hpp"
#include "enrichment/composite_basis.hpp"
#include "enrichment/corner_singular_basis.hpp"
#include "enrichment/harmonic_basis.hpp"
#include "enrichment/node_selection.hpp"
#include "enrichment/polynomial_basis.hpp"
#include "geometry/domain.hpp"
#include "pu/fe_hats.hpp"
#include "space/approximation_space.hpp"
#include "space_fit.hpp"

using namespace pum;
using std::numbers::pi;

namespace {

using BasisPtr = std::shared_ptr<const LocalBasis>;

const BasisPtr poly2 = std::make_shared<const PolynomialBasis>(2, PolynomialFamily::monomial);
const BasisPtr legendre3 = std::make_shared<const PolynomialBasis>(3, PolynomialFamily::legendre, false);
const BasisPtr harmonic2 = std::make_shared<const HarmonicBasis>(2);
/// The L-shape's corner function g = r^{2/3} sin(2θ/3) alone (no constant).
const BasisPtr corner_g = std::make_shared<const CornerSingularBasis>(Vec2::Zero(), 0.0, 1.5 * pi, false);

/// Random points of the L-shape (−1,1)² \ [0,1)×(−1,0] with r ≥ r_min inside `box`.
std::vector<Vec2> l_shape_points(const Box& box, int count, double r_min, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x;
  while (static_cast<int>(x.size()) < count) {
    const Vec2 p(box.lo.x() + box.width() * u(rng), box.lo.y() + box.height() * u(rng));
    if ((p.x() >= 0.0 && p.y() <= 0.0) || p.norm() < r_min) continue;
    x.push_back(p);
  }
  return x;
}

using test::fit_residual;

/// A user basis made from a composite: its last function only (so a composite is evaluated inside
/// a part of another composite, with a larger size than the part).
class LastOf final : public LocalBasis {
 public:
  explicit LastOf(std::shared_ptr<const CompositeBasis> inner) : inner_(std::move(inner)) {}
  int size() const override { return 1; }
  void evaluate(const Vec2& x, const Vec2& centre, double scale, Derivatives what, BasisEvaluation& out) const override {
    BasisEvaluation all;
    inner_->evaluate(x, centre, scale, what, all);
    out.values = all.values.tail(1);
    if (wants(what, Derivatives::gradients)) out.gradients = all.gradients.bottomRows(1);
    if (wants(what, Derivatives::hessians)) out.hessians = all.hessians.bottomRows(1);
  }
  std::string name() const override { return "last_of(" + inner_->name() + ")"; }

 private:
  std::shared_ptr<const CompositeBasis> inner_;
};

std::string input_error_path(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.path();
  }
  return "<no InputError>";
}

}  // namespace

TEST_CASE("composite basis: sizes, offsets, names", "[enrichment][composite]") {
  const CompositeBasis c({poly2, corner_g, harmonic2});
  REQUIRE(c.part_count() == 3);
  CHECK(c.size() == 6 + 1 + harmonic2->size());
  CHECK(c.part_offset(0) == 0);
  CHECK(c.part_offset(1) == 6);
  CHECK(c.part_offset(2) == 7);
  CHECK(&c.part(0) == poly2.get());
  CHECK(&c.part(1) == corner_g.get());
  CHECK(c.parts()[2] == harmonic2);
  CHECK(c.name() == poly2->name() + " + " + corner_g->name() + " + " + harmonic2->name());
  CHECK_THROWS_AS(c.part(3), std::out_of_range);
  const CompositeBasis single({corner_g});
  CHECK(single.size() == 1);
  CHECK(single.name() == corner_g->name());
}

TEST_CASE("composite basis: values, gradients and Hessians are the parts' block by block", "[enrichment][composite]") {
  const std::vector<BasisPtr> parts{poly2, corner_g, legendre3, harmonic2};
  const CompositeBasis c(parts);
  const Vec2 centre(-0.25, 0.4);
  const double scale = 0.6;
  BasisEvaluation whole, part;
  double worst = 0.0;
  for (const Vec2& x : l_shape_points(Box{{-1, -1}, {1, 1}}, 30, 1e-3, 5u)) {
    for (Derivatives what : {Derivatives::values, Derivatives::gradients, Derivatives::hessians}) {
      c.evaluate(x, centre, scale, what, whole);
      REQUIRE(whole.values.size() == c.size());
      if (wants(what, Derivatives::gradients)) REQUIRE(whole.gradients.rows() == c.size());
      if (wants(what, Derivatives::hessians)) REQUIRE(whole.hessians.rows() == c.size());
      for (int p = 0; p < c.part_count(); ++p) {
        parts[static_cast<std::size_t>(p)]->evaluate(x, centre, scale, what, part);
        const Index first = c.part_offset(p), k = c.part(p).size();
        worst = std::max(worst, (whole.values.segment(first, k) - part.values).cwiseAbs().maxCoeff());
        if (wants(what, Derivatives::gradients))
          worst = std::max(worst, (whole.gradients.middleRows(first, k) - part.gradients).cwiseAbs().maxCoeff());
        if (wants(what, Derivatives::hessians))
          worst = std::max(worst, (whole.hessians.middleRows(first, k) - part.hessians).cwiseAbs().maxCoeff());
      }
    }
  }
  // Copies of the parts' own numbers: identical, not merely close.
  CHECK(worst == 0.0);
}

TEST_CASE("composite basis: analytic derivatives match central differences", "[enrichment][composite]") {
  const CompositeBasis c({poly2, corner_g, legendre3, harmonic2});
  double worst = 0.0;
  for (const Vec2& x : l_shape_points(Box{{-1, -1}, {1, 1}}, 30, 0.05, 9u))
    worst = std::max(worst, test::max_derivative_error(c, x, Vec2(0.1, 0.2), 0.7, 1e-4));
  INFO("worst = " << worst);
  CHECK(worst < 1e-6);
}

TEST_CASE("composite basis: nested composites are flattened", "[enrichment][composite]") {
  const auto inner = std::make_shared<const CompositeBasis>(std::vector<BasisPtr>{poly2, corner_g});
  const CompositeBasis outer({harmonic2, inner, legendre3});
  REQUIRE(outer.part_count() == 4);
  CHECK(outer.parts() == std::vector<BasisPtr>{harmonic2, poly2, corner_g, legendre3});
  CHECK(outer.size() == harmonic2->size() + inner->size() + legendre3->size());
  CHECK(outer.part_offset(1) == harmonic2->size());
  CHECK(outer.part_offset(3) == harmonic2->size() + 7);
  CHECK(outer.name() == harmonic2->name() + " + " + inner->name() + " + " + legendre3->name());
  // Doubly nested: still flat, same functions.
  const auto twice = std::make_shared<const CompositeBasis>(std::vector<BasisPtr>{inner, harmonic2});
  const CompositeBasis three({twice, inner});
  CHECK(three.parts() == std::vector<BasisPtr>{poly2, corner_g, harmonic2, poly2, corner_g});
  BasisEvaluation a, b;
  const Vec2 x(-0.3, 0.2);
  three.evaluate(x, Vec2::Zero(), 1.0, Derivatives::hessians, a);
  twice->evaluate(x, Vec2::Zero(), 1.0, Derivatives::hessians, b);
  CHECK((a.hessians.topRows(twice->size()) - b.hessians).norm() == 0.0);
}

TEST_CASE("composite basis: a composite evaluated inside a part of another", "[enrichment][composite]") {
  // The outer composite's part of size 1 evaluates a composite with larger parts; were the nested
  // call to share the per-size scratch it would grow it while the outer call holds a reference into
  // it. On a fresh thread, so the scratch starts empty whatever ran before.
  const auto inner = std::make_shared<const CompositeBasis>(std::vector<BasisPtr>{legendre3, poly2, corner_g});
  const CompositeBasis outer({corner_g, std::make_shared<const LastOf>(inner), harmonic2});
  const CompositeBasis expected({corner_g, corner_g, harmonic2});
  REQUIRE(outer.size() == expected.size());
  double worst = 1.0;
  std::thread([&] {
    worst = 0.0;
    BasisEvaluation a, b;
    for (const Vec2& x : l_shape_points(Box{{-1, -1}, {1, 1}}, 20, 1e-3, 3u)) {
      outer.evaluate(x, Vec2(0.1, 0.0), 0.5, Derivatives::hessians, a);
      expected.evaluate(x, Vec2(0.1, 0.0), 0.5, Derivatives::hessians, b);
      worst = std::max({worst, (a.values - b.values).norm(), (a.gradients - b.gradients).norm(), (a.hessians - b.hessians).norm()});
    }
  }).join();
  CHECK(worst == 0.0);
}

TEST_CASE("composite basis: empty and null parts are input errors", "[enrichment][composite]") {
  CHECK(input_error_path([] { CompositeBasis c({}); }) == "enrichment");
  CHECK(input_error_path([] { CompositeBasis c({poly2, nullptr}); }) == "enrichment");
  CHECK(input_error_path([] { CompositeBasis c({nullptr}); }) == "enrichment");
}

TEST_CASE("composite basis: concurrent evaluation gives the serial results", "[enrichment][composite]") {
  const CompositeBasis c({poly2, corner_g, legendre3});
  const auto x = l_shape_points(Box{{-1, -1}, {1, 1}}, 200, 1e-3, 13u);
  Eigen::MatrixXd serial(static_cast<Index>(x.size()), c.size());
  BasisEvaluation e;
  for (std::size_t i = 0; i < x.size(); ++i) {
    c.evaluate(x[i], Vec2::Zero(), 1.0, Derivatives::hessians, e);
    serial.row(static_cast<Index>(i)) = e.hessians.col(0).transpose();
  }
  std::vector<Eigen::MatrixXd> threaded(4, Eigen::MatrixXd::Zero(serial.rows(), serial.cols()));
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < threaded.size(); ++t)
    threads.emplace_back([&, t] {
      BasisEvaluation local;
      for (int repeat = 0; repeat < 20; ++repeat)
        for (std::size_t i = 0; i < x.size(); ++i) {
          // Alternate with a differently sized composite so the per-size scratch is exercised.
          c.evaluate(x[i], Vec2::Zero(), 1.0, Derivatives::hessians, local);
          threaded[t].row(static_cast<Index>(i)) = local.hessians.col(0).transpose();
          CompositeBasis({corner_g, harmonic2}).evaluate(x[i], Vec2::Zero(), 1.0, Derivatives::values, local);
        }
    });
  for (auto& th : threads) th.join();
  for (const auto& m : threaded) CHECK((m - serial).norm() == 0.0);
}

TEST_CASE("composite basis in an ApproximationSpace: DOF counts, shape functions, reproduction", "[enrichment][composite][space]") {
  const auto element = GENERATE(FeElement::p1_triangle, FeElement::q1_quadrilateral);
  const Box square{Vec2(-1.0, -1.0), Vec2(1.0, 1.0)};
  const auto pu = std::make_shared<const FiniteElementHats>(square, 4, 4, element);
  const auto composite = std::make_shared<const CompositeBasis>(std::vector<BasisPtr>{poly2, corner_g});
  const auto near = nodes_inside_circle(*pu, Vec2::Zero(), 0.75);  // the 9 nodes of [−0.5, 0.5]²
  REQUIRE(near.size() == 9);
  // poly2 everywhere, then {1, ξ, η, ξ², ξη, η², g} on the 9 nodes around the corner.
  const auto bases = assign_basis(pu->node_count(), near, composite,
                                  assign_basis(pu->node_count(), nodes_inside_box(*pu, square), poly2));
  const ApproximationSpace space(pu, bases);
  CHECK(space.dof_count() == 16 * 6 + 9 * 7);
  Index expected_first = 0;
  for (Index i = 0; i < pu->node_count(); ++i) {
    const bool enriched = std::binary_search(near.begin(), near.end(), i);
    CHECK(space.node_dof_count(i) == (enriched ? 7 : 6));
    CHECK(space.first_dof(i) == expected_first);
    expected_first += space.node_dof_count(i);
  }
  // Shape functions of a composite node: φ_i times the composite's functions, DOFs consecutive.
  const Vec2 x(-0.3, 0.2);
  ShapeEvaluation s;
  space.evaluate(x, Derivatives::gradients, s);
  PuEvaluation phi;
  pu->evaluate(x, Derivatives::gradients, phi);
  BasisEvaluation l;
  Index row = 0, checked = 0;
  for (Index a = 0; a < phi.size(); ++a) {
    const Index node = phi.nodes[static_cast<std::size_t>(a)];
    const LocalBasis& basis = *bases[static_cast<std::size_t>(node)];
    basis.evaluate(x, pu->node(node), space.node_scale(node), Derivatives::gradients, l);
    for (int k = 0; k < basis.size(); ++k, ++row) {
      CHECK(s.dofs[static_cast<std::size_t>(row)] == space.first_dof(node) + k);
      CHECK(std::abs(s.values[row] - phi.values[a] * l.values[k]) <= 1e-15);
      if (&basis == composite.get()) ++checked;
    }
  }
  CHECK(row == s.size());
  CHECK(checked > 0);
  // Reproduction where the composite nodes' hats sum to one: quadratic + g lies in the space,
  // not in the poly2-only space (which misses g) nor in the corner-only one (which misses the quadratic).
  const CornerSingularBasis g(Vec2::Zero(), 0.0);
  const auto u = [&g](const Vec2& p) {
    return 1.0 - p.x() + 2.0 * p.y() + 0.5 * p.x() * p.x() - p.x() * p.y() + 3.0 * g.value(p);
  };
  const auto inner = l_shape_points(Box{{-0.5, -0.5}, {0.5, 0.5}}, 300, 1e-3, 31u);
  const double r_composite = fit_residual(space, inner, u);
  const double r_polynomial = fit_residual(ApproximationSpace(pu, assign_basis(pu->node_count(), nodes_inside_box(*pu, square), poly2)), inner, u);
  const double r_corner = fit_residual(ApproximationSpace(pu, assign_basis(pu->node_count(), near, corner_g)), inner, u);
  INFO("r_composite = " << r_composite << ", r_polynomial = " << r_polynomial << ", r_corner = " << r_corner);
  CHECK(r_composite < 1e-10);
  CHECK(r_polynomial > 1e-4);
  CHECK(r_corner > 1e-3);
}

TEST_CASE("a domain's re-entrant corner gives a corner function vanishing on both of its edges", "[enrichment][composite][domain]") {
  // The L-shape (−1,1)² \ [0,1)×(−1,0] in both orientations, a rotated and shifted copy, and the
  // corners of a square hole (all re-entrant for the domain).
  const std::vector<Vec2> l{{-1, -1}, {0, -1}, {0, 0}, {1, 0}, {1, 1}, {-1, 1}};
  std::vector<Vec2> rotated;
  for (const Vec2& p : l) rotated.push_back(Vec2(3.0, -2.0) + Eigen::Rotation2Dd(0.4) * p);
  const std::vector<Domain> domains{Domain::polygon(l), Domain::polygon({l.rbegin(), l.rend()}), Domain::polygon(rotated),
                                    Domain::polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{2, 1}, {3, 2}, {2, 3}, {1, 2}}})};
  const std::vector<std::size_t> expected_count{1, 1, 1, 4};
  for (std::size_t d = 0; d < domains.size(); ++d) {
    const auto corners = domains[d].reentrant_corners();
    REQUIRE(corners.size() == expected_count[d]);
    for (const DomainCorner& c : corners) {
      INFO("domain " << d << ", ring " << c.ring << ", vertex " << c.vertex);
      const CornerSingularBasis basis(c.point, c.theta0, c.interior_angle, false);
      for (double r : {1e-3, 0.1, 0.5}) {
        const Vec2 first = c.point + r * Vec2(std::cos(c.theta0), std::sin(c.theta0));
        const Vec2 second = c.point + r * Vec2(std::cos(c.theta0 + c.interior_angle), std::sin(c.theta0 + c.interior_angle));
        CHECK(domains[d].contains(first));
        CHECK(domains[d].contains(second));
        CHECK(std::abs(basis.value(first)) < 1e-14);
        CHECK(std::abs(basis.value(second)) < 1e-14);
        // Positive inside: sin(λt) > 0 for 0 < t < ω.
        const Vec2 mid = c.point + r * Vec2(std::cos(c.theta0 + 0.5 * c.interior_angle), std::sin(c.theta0 + 0.5 * c.interior_angle));
        CHECK(basis.value(mid) == Approx(std::pow(r, basis.exponent())).epsilon(1e-13));
      }
    }
  }
}
