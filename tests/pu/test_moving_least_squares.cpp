// MLS (Fries & Matthies 2004, §4.2, §4.6) and Shepard (§4.2.5): reproduction of the basis with
// derivatives on three kinds of node sets, the Shepard/MLS(0) identity, the Kronecker delta of
// the singular weight, and the typed errors on degenerate inputs.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/errors.hpp"
#include "pu/moving_least_squares.hpp"
#include "pu/shepard.hpp"

using namespace pum;

namespace {

enum class NodeSet { regular, perturbed, halton };

const Box domain{Vec2(-1.0, 2.0), Vec2(1.0, 3.5)};  // off the origin, so monomials are not trivial

// Nodes with spacing ≈ 0.1 (regular and perturbed: 21 × 16) and dilatations large enough for
// order n everywhere, corners included.
Supports make_supports(NodeSet set, SupportShape shape, int order) {
  Supports s;
  s.shape = shape;
  const double shape_factor = shape == SupportShape::circle ? 1.0 : 0.85;
  if (set == NodeSet::halton) {
    s.nodes = halton_points(domain, 300, 12);
    // ρ_i from the local spacing: a multiple of the distance to the (k+4)-th nearest node.
    const Index k = MovingLeastSquares::basis_size(order);
    s.radius = dilatation_from_neighbour(s.nodes, (order == 3 ? 1.9 : 1.6) * shape_factor, k + 4);
    return s;
  }
  s.nodes = set == NodeSet::regular ? regular_grid(domain, 21, 16) : perturbed_grid(domain, 21, 16, 0.4, 17);
  const double factor = order == 0 ? 1.8 : (order == 3 ? 4.0 : 2.0 + 0.5 * order);
  s.radius = dilatation_from_spacing(s.nodes, factor * shape_factor, 0.1);
  return s;
}

// x^a y^b with gradient and Hessian.
struct Monomial {
  int a, b;
  double value(const Vec2& x) const { return std::pow(x.x(), a) * std::pow(x.y(), b); }
  double d(const Vec2& x, int da, int db) const {
    if (da > a || db > b) return 0.0;
    double c = 1.0;
    for (int i = 0; i < da; ++i) c *= a - i;
    for (int i = 0; i < db; ++i) c *= b - i;
    return c * std::pow(x.x(), a - da) * std::pow(x.y(), b - db);
  }
};

std::vector<Vec2> random_points(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x;
  for (int i = 0; i < count; ++i)
    x.emplace_back(domain.lo.x() + domain.width() * u(rng), domain.lo.y() + domain.height() * u(rng));
  return x;
}

}  // namespace

TEST_CASE("MLS of order n reproduces every monomial of degree <= n with its derivatives", "[pu][mls]") {
  const int order = GENERATE(0, 1, 2, 3);
  const NodeSet set = GENERATE(NodeSet::regular, NodeSet::perturbed, NodeSet::halton);
  const auto shape = GENERATE(SupportShape::circle, SupportShape::rectangle);
  const WeightParams weight = GENERATE(WeightParams{WeightKind::cubic_spline, 1, 0.4},
                                       WeightParams{WeightKind::exponential2, 1, 0.4},
                                       WeightParams{WeightKind::singular, 2, 0.4});
  if (weight.kind == WeightKind::singular && shape == SupportShape::rectangle) return;
  const MovingLeastSquares mls(make_supports(set, shape, order), weight, order);
  INFO(mls.name() << " node set " << int(set));
  std::vector<Monomial> monomials;
  for (int deg = 0; deg <= order; ++deg)
    for (int b = 0; b <= deg; ++b) monomials.push_back({deg - b, b});
  // Errors relative to the size of the sum, Σ_i |φ_i m(x_i)| (and alike for each derivative).
  double err_value = 0.0, err_gradient = 0.0, err_hessian = 0.0;
  PuEvaluation ev;
  const int derivative[5][2] = {{1, 0}, {0, 1}, {2, 0}, {1, 1}, {0, 2}};
  for (const Vec2& x : random_points(300, 7)) {
    mls.evaluate(x, Derivatives::hessians, ev);
    for (const Monomial& m : monomials) {
      Eigen::VectorXd u(ev.size());
      for (Index a = 0; a < ev.size(); ++a) u(a) = m.value(mls.node(ev.nodes[static_cast<std::size_t>(a)]));
      auto rel = [&](const auto& phi, double exact) {
        return std::abs(phi.dot(u) - exact) / (phi.cwiseAbs().dot(u.cwiseAbs()) + std::abs(exact));
      };
      err_value = std::max(err_value, rel(ev.values, m.value(x)));
      for (int c = 0; c < 2; ++c)
        err_gradient = std::max(err_gradient, rel(ev.gradients.col(c), m.d(x, derivative[c][0], derivative[c][1])));
      for (int c = 0; c < 3; ++c)
        err_hessian = std::max(err_hessian, rel(ev.hessians.col(c), m.d(x, derivative[2 + c][0], derivative[2 + c][1])));
    }
  }
  CHECK(err_value <= 1e-10);
  CHECK(err_gradient <= 1e-10);
  CHECK(err_hessian <= 1e-10);
  // The next degree is not reproduced (the check above could fail): x^{n+1} has an error.
  const Monomial next{order + 1, 0};
  double miss = 0.0;
  for (const Vec2& x : random_points(50, 8)) {
    mls.evaluate(x, Derivatives::values, ev);
    double uh = 0.0;
    for (Index a = 0; a < ev.size(); ++a) uh += ev.values(a) * next.value(mls.node(ev.nodes[static_cast<std::size_t>(a)]));
    miss = std::max(miss, std::abs(uh - next.value(x)));
  }
  CHECK(miss > 1e-6);
}

TEST_CASE("MLS of order 0 is Shepard's method", "[pu][mls][shepard]") {
  const auto shape = GENERATE(SupportShape::circle, SupportShape::rectangle);
  const WeightParams weight{WeightKind::quartic_spline, 1, 0.4};
  const MovingLeastSquares mls(make_supports(NodeSet::perturbed, shape, 0), weight, 0);
  const Shepard shepard(make_supports(NodeSet::perturbed, shape, 0), weight);
  PuEvaluation a, b;
  for (const Vec2& x : random_points(500, 9)) {
    mls.evaluate(x, Derivatives::hessians, a);
    shepard.evaluate(x, Derivatives::hessians, b);
    REQUIRE(a.nodes == b.nodes);
    CHECK((a.values - b.values).cwiseAbs().maxCoeff() <= 1e-14);
    CHECK((a.gradients - b.gradients).cwiseAbs().maxCoeff() <= 1e-12 * b.gradients.cwiseAbs().maxCoeff());
    CHECK((a.hessians - b.hessians).cwiseAbs().maxCoeff() <= 1e-12 * b.hessians.cwiseAbs().maxCoeff());
  }
  CHECK(shepard.consistency_order() == 0);
  CHECK(!shepard.is_interpolating());
}

TEST_CASE("singular weight: Kronecker delta at and extremely near the nodes, never NaN", "[pu][mls][shepard]") {
  const int order = GENERATE(-1, 0, 1, 2, 3);
  const WeightParams weight{WeightKind::singular, GENERATE(1, 2, 3), 0.4};
  Supports s = make_supports(NodeSet::perturbed, SupportShape::circle, std::max(order, 0));
  std::unique_ptr<PartitionOfUnity> pu;
  if (order < 0)
    pu = std::make_unique<Shepard>(std::move(s), weight);
  else
    pu = std::make_unique<MovingLeastSquares>(std::move(s), weight, order);
  INFO(pu->name() << " k = " << weight.k);
  CHECK(pu->is_interpolating());
  PuEvaluation ev;
  for (Index j = 0; j < pu->node_count(); j += 7) {
    for (const double offset : {0.0, 1e-300, 1e-17, 1e-13}) {
      const Vec2 x = pu->node(j) + offset * Vec2(0.6, 0.8);
      pu->evaluate(x, Derivatives::hessians, ev);
      REQUIRE(ev.values.allFinite());
      REQUIRE(ev.gradients.allFinite());
      REQUIRE(ev.hessians.allFinite());
      for (Index a = 0; a < ev.size(); ++a) {
        const double delta = ev.nodes[static_cast<std::size_t>(a)] == j ? 1.0 : 0.0;
        CHECK(std::abs(ev.values(a) - delta) <= (offset == 0.0 ? 0.0 : 1e-11));
      }
    }
  }
}

TEST_CASE("MLS: degenerate inputs throw PartitionOfUnityError with context, never NaN", "[pu][mls]") {
  const WeightParams weight{};  // cubic spline
  SECTION("collinear nodes with n = 1") {
    Supports s;
    for (int i = 0; i <= 20; ++i) s.nodes.points.emplace_back(0.05 * i, 0.3 + 0.02 * i);
    s.radius.assign(s.nodes.points.size(), 0.2);
    const MovingLeastSquares mls(s, weight, 1);
    PuEvaluation ev;
    for (const Vec2& x : {Vec2(0.5, 0.5), Vec2(0.51, 0.49), Vec2(0.3, 0.45)}) {
      try {
        mls.evaluate(x, Derivatives::gradients, ev);
        FAIL("no error at (" << x.x() << ", " << x.y() << ")");
      } catch (const PartitionOfUnityError& e) {
        CHECK(e.order == 1);
        CHECK(e.point == x);
        CHECK(e.neighbours >= 3);  // enough nodes, but all on one line
        CHECK(!(e.rcond >= mls.tolerances().min_rcond));
      }
    }
    // Shepard needs no moment matrix: fine on the same nodes.
    const Shepard shepard(s, weight);
    shepard.evaluate(Vec2(0.5, 0.5), Derivatives::hessians, ev);
    CHECK(ev.values.sum() == Approx(1.0).epsilon(1e-14));
  }
  SECTION("nodes on a circle with n = 2: x² + y² − r² vanishes at every node") {
    Supports s;
    for (int i = 0; i < 16; ++i) s.nodes.points.emplace_back(std::cos(0.4 * i), std::sin(0.4 * i));
    s.radius.assign(s.nodes.points.size(), 3.0);
    const MovingLeastSquares mls(s, weight, 2);
    PuEvaluation ev;
    CHECK_THROWS_AS(mls.evaluate(Vec2(0.1, 0.2), Derivatives::hessians, ev), PartitionOfUnityError);
    const MovingLeastSquares linear(s, weight, 1);  // n = 1 is fine there
    linear.evaluate(Vec2(0.1, 0.2), Derivatives::hessians, ev);
    CHECK(ev.values.sum() == Approx(1.0).epsilon(1e-13));
  }
  SECTION("fewer neighbours than the basis size, and none at all") {
    const int order = GENERATE(1, 2, 3);
    const int k = MovingLeastSquares::basis_size(order);
    Supports s;
    for (int i = 0; i < k - 1; ++i) s.nodes.points.emplace_back(std::cos(1.3 * i), 0.7 * std::sin(2.1 * i));
    s.radius.assign(s.nodes.points.size(), 5.0);
    const MovingLeastSquares mls(s, weight, order);
    PuEvaluation ev;
    try {
      mls.evaluate(Vec2(0.0, 0.1), Derivatives::values, ev);
      FAIL("no error");
    } catch (const PartitionOfUnityError& e) {
      CHECK(e.neighbours == k - 1);
      CHECK(e.order == order);
    }
    try {
      mls.evaluate(Vec2(100.0, 0.0), Derivatives::values, ev);
      FAIL("no error");
    } catch (const PartitionOfUnityError& e) {
      CHECK(e.neighbours == 0);
    }
    const Shepard shepard(s, weight);
    CHECK_THROWS_AS(shepard.evaluate(Vec2(100.0, 0.0), Derivatives::values, ev), PartitionOfUnityError);
  }
  SECTION("a strict consistency tolerance is enforced") {
    MlsTolerances strict;
    strict.max_consistency_residual = 1e-300;
    const MovingLeastSquares mls(make_supports(NodeSet::perturbed, SupportShape::circle, 2), weight, 2, strict);
    PuEvaluation ev;
    try {
      mls.evaluate(Vec2(0.1, 2.7), Derivatives::gradients, ev);
      FAIL("no error");
    } catch (const PartitionOfUnityError& e) {
      CHECK(e.consistency_residual > 0.0);
      CHECK(e.consistency_residual < 1e-12);  // the real residual is tiny: only the tolerance tripped
      CHECK(e.rcond > 1e-6);
    }
  }
}

TEST_CASE("MLS and Shepard: invalid parameters are input errors", "[pu][mls]") {
  const Supports s = make_supports(NodeSet::regular, SupportShape::circle, 1);
  auto path_of = [](auto&& make) -> std::string {
    try {
      make();
    } catch (const InputError& e) {
      return e.path();
    }
    return "";
  };
  CHECK(path_of([&] { MovingLeastSquares(s, WeightParams{}, 4); }) == "pu.order");
  CHECK(path_of([&] { MovingLeastSquares(s, WeightParams{}, -1); }) == "pu.order");
  CHECK(path_of([&] { MovingLeastSquares(s, WeightParams{WeightKind::spline_2k, 0, 0.4}, 1); }) == "pu.weight.k");
  CHECK(path_of([&] { Shepard(s, WeightParams{WeightKind::exponential2, 1, -0.4}); }) == "pu.weight.c");
  CHECK(path_of([&] { MovingLeastSquares(s, WeightParams{}, 1, MlsTolerances{-1.0, 1e-8}); }) == "pu.mls.min_rcond");
  CHECK(path_of([&] { MovingLeastSquares(s, WeightParams{}, 1, MlsTolerances{1e-12, 0.0}); }) ==
        "pu.mls.max_consistency_residual");
  Supports rect = s;
  rect.shape = SupportShape::rectangle;
  CHECK(path_of([&] { Shepard(rect, WeightParams{WeightKind::singular, 2, 0.4}); }) == "pu.weight.kind");
  const MovingLeastSquares mls(s, WeightParams{}, 2);
  CHECK(mls.consistency_order() == 2);
  CHECK(mls.smoothness() == Derivatives::hessians);
  CHECK(mls.name() == "mls(order=2, weight=cubic_spline, support=circle)");
  CHECK(mls.support_box(3).hi.x() - mls.support_box(3).lo.x() == Approx(2 * s.radius[3]));
}
