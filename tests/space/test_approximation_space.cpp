// The space's product rule ψ_ik = φ_i L_ik with its derivatives, on an analytic two-node PU and
// an analytic local basis, against central finite differences and exact values.
#include <catch2/catch.hpp>
#include <cmath>

#include "pu/moving_least_squares.hpp"
#include "space/approximation_space.hpp"

using namespace pum;

namespace {

/// φ_0 = s, φ_1 = 1 − s with s = (1 + sin x · cos y)/2: smooth, sums to one everywhere.
class TwoNodePu final : public PartitionOfUnity {
 public:
  void evaluate(const Vec2& x, Derivatives what, PuEvaluation& out) const override {
    const double s = 0.5 * (1 + std::sin(x.x()) * std::cos(x.y()));
    out.nodes = {0, 1};
    out.values.resize(2);
    out.values << s, 1 - s;
    const Vec2 g(0.5 * std::cos(x.x()) * std::cos(x.y()), -0.5 * std::sin(x.x()) * std::sin(x.y()));
    if (wants(what, Derivatives::gradients)) {
      out.gradients.resize(2, 2);
      out.gradients.row(0) = g.transpose();
      out.gradients.row(1) = -g.transpose();
    }
    if (wants(what, Derivatives::hessians)) {
      const Eigen::RowVector3d h(-0.5 * std::sin(x.x()) * std::cos(x.y()), -0.5 * std::cos(x.x()) * std::sin(x.y()),
                                 -0.5 * std::sin(x.x()) * std::cos(x.y()));
      out.hessians.resize(2, 3);
      out.hessians.row(0) = h;
      out.hessians.row(1) = -h;
    }
  }
  Index node_count() const override { return 2; }
  const Vec2& node(Index i) const override { return nodes_[static_cast<std::size_t>(i)]; }
  Box support_box(Index) const override { return Box{Vec2(-2, -2), Vec2(2, 2)}; }
  bool is_interpolating() const override { return false; }
  int consistency_order() const override { return 0; }
  std::string name() const override { return "two-node test PU"; }

 private:
  std::vector<Vec2> nodes_{Vec2(-1, 0), Vec2(1, 0.5)};
};

/// {1, ξ² η, exp(ξ)} with ξ, η = (x − x_i)/ρ_i.
class TestBasis final : public LocalBasis {
 public:
  int size() const override { return 3; }
  void evaluate(const Vec2& x, const Vec2& c, double r, Derivatives what, BasisEvaluation& out) const override {
    const double a = (x.x() - c.x()) / r, b = (x.y() - c.y()) / r, e = std::exp(a);
    out.values.resize(3);
    out.values << 1, a * a * b, e;
    out.gradients.resize(3, 2);
    out.gradients << 0, 0, 2 * a * b / r, a * a / r, e / r, 0;
    if (wants(what, Derivatives::hessians)) {
      out.hessians.resize(3, 3);
      out.hessians << 0, 0, 0, 2 * b / (r * r), 2 * a / (r * r), 0, e / (r * r), 0, 0;
    }
  }
  std::string name() const override { return "test basis"; }
};

}  // namespace

TEST_CASE("a plain space is the PU itself", "[space]") {
  const ApproximationSpace space(std::make_shared<TwoNodePu>());
  REQUIRE(space.dof_count() == 2);
  REQUIRE(space.is_plain_pu());
  ShapeEvaluation s;
  space.evaluate(Vec2(0.3, -0.2), Derivatives::hessians, s);
  CHECK(s.values.sum() == Approx(1.0).margin(1e-15));
  CHECK(s.gradients.colwise().sum().norm() < 1e-15);
  CHECK(space.node_scale(0) == 2.0);
}

TEST_CASE("enriched space: product rule against exact values and finite differences", "[space]") {
  const auto basis = std::make_shared<TestBasis>();
  const ApproximationSpace space(std::make_shared<TwoNodePu>(), {basis, nullptr});
  REQUIRE(space.dof_count() == 4);
  REQUIRE(space.first_dof(1) == 3);
  REQUIRE_FALSE(space.is_plain_pu());
  const Vec2 x(0.37, -0.61);
  ShapeEvaluation s, plus, minus;
  space.evaluate(x, Derivatives::hessians, s);
  PuEvaluation pu;
  space.pu().evaluate(x, Derivatives::values, pu);
  BasisEvaluation L;
  basis->evaluate(x, space.pu().node(0), space.node_scale(0), Derivatives::values, L);
  for (int k = 0; k < 3; ++k) CHECK(s.values[k] == Approx(pu.values[0] * L.values[k]).epsilon(1e-14));
  CHECK(s.values[3] == Approx(pu.values[1]).epsilon(1e-14));
  const double h = 1e-5;
  for (int d = 0; d < 2; ++d) {
    const Vec2 e = h * Vec2::Unit(d);
    space.evaluate(x + e, Derivatives::gradients, plus);
    space.evaluate(x - e, Derivatives::gradients, minus);
    for (Index a = 0; a < 4; ++a) {
      CHECK(s.gradients(a, d) == Approx((plus.values[a] - minus.values[a]) / (2 * h)).epsilon(1e-6).margin(1e-9));
      // Hessian columns: xx (0), xy (1), yy (2); d/dx of ∂_x is xx, d/dy of ∂_x is xy, d/dy of ∂_y is yy.
      const double fd_dx = (plus.gradients(a, 0) - minus.gradients(a, 0)) / (2 * h);
      const double fd_dy = (plus.gradients(a, 1) - minus.gradients(a, 1)) / (2 * h);
      if (d == 0) CHECK(s.hessians(a, 0) == Approx(fd_dx).epsilon(1e-6).margin(1e-8));
      if (d == 1) {
        CHECK(s.hessians(a, 1) == Approx(fd_dx).epsilon(1e-6).margin(1e-8));
        CHECK(s.hessians(a, 2) == Approx(fd_dy).epsilon(1e-6).margin(1e-8));
      }
    }
  }
  const Eigen::Vector4d c(0.3, -1.0, 2.0, 0.5);
  CHECK(space.value(c, s) == Approx(s.values.dot(c)).epsilon(1e-15));
}

TEST_CASE("the cell-wise evaluate gives the per-point shape functions bit for bit", "[space][cells]") {
  Supports supports{perturbed_grid(Box{}, 11, 11, 0.3, 5), {}, SupportShape::circle};
  supports.radius = dilatation_from_spacing(supports.nodes, 2.5, 0.1);
  const auto pu = std::make_shared<const MovingLeastSquares>(std::move(supports), WeightParams{}, 1);
  std::vector<std::shared_ptr<const LocalBasis>> bases(static_cast<std::size_t>(pu->node_count()));
  for (std::size_t i = 0; i < bases.size(); i += 3) bases[i] = std::make_shared<TestBasis>();
  const bool enriched = GENERATE(false, true);
  const ApproximationSpace space = enriched ? ApproximationSpace(pu, bases) : ApproximationSpace(pu);
  std::vector<Index> candidates;
  ShapeEvaluation a, b;
  for (int cell = 0; cell < 25; ++cell) {
    const Box box{Vec2(0.2 * (cell % 5), 0.2 * (cell / 5)), Vec2(0.2 * (cell % 5 + 1), 0.2 * (cell / 5 + 1))};
    space.pu().candidates(box, candidates);
    REQUIRE(!candidates.empty());
    for (int p = 0; p < 16; ++p) {
      const Vec2 x = box.lo + Vec2(box.width() * ((p % 4) + 0.5) / 4, box.height() * ((p / 4) + 0.5) / 4);
      space.evaluate(x, Derivatives::hessians, a);
      space.evaluate(x, Derivatives::hessians, b, candidates);
      REQUIRE(a.dofs == b.dofs);
      CHECK(a.values == b.values);
      CHECK(a.gradients == b.gradients);
      CHECK(a.hessians == b.hessians);
    }
  }
}
