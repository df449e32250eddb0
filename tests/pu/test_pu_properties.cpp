// Properties every partition of unity must have, checked through the PartitionOfUnity contract
// for Shepard, MLS n = 0..3 (every weight, both support shapes) and the FE hats:
// partition of unity and of nullity, derivatives against central differences, invariance
// under scaling the geometry by 1e-6 and 1e6, and thread-safe evaluation.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <random>
#include <thread>

#include "core/errors.hpp"
#include "pu/fe_hats.hpp"
#include "pu/moving_least_squares.hpp"
#include "pu/shepard.hpp"

using namespace pum;

namespace {

struct WeightCase {
  WeightParams params;
  const char* label;
};

// Every weight of §4.5; k and c as commonly used. spline_2k with k = 1 is only C⁰.
std::vector<WeightCase> weights() {
  return {{{WeightKind::cubic_spline, 1, 0.4}, "cubic_spline"},
          {{WeightKind::quartic_spline, 1, 0.4}, "quartic_spline"},
          {{WeightKind::spline_2k, 1, 0.4}, "spline_2k(k=1)"},
          {{WeightKind::spline_2k, 3, 0.4}, "spline_2k(k=3)"},
          {{WeightKind::singular, 2, 0.4}, "singular(k=2)"},
          {{WeightKind::exponential1, 1, 0.4}, "exponential1"},
          {{WeightKind::exponential2, 1, 0.4}, "exponential2"},
          {{WeightKind::exponential3, 1, 0.4}, "exponential3"}};
}

// order −1: Shepard; 0..3: MLS. Nodes: an 11×11 grid on the unit square perturbed by 0.3 h,
// ρ = factor · h with a factor that leaves enough well-spread neighbours everywhere, corners
// included: with ρ = 3h, n = 3 is still regular at the corners but rcond(M) drops to ~1e-7 there
// and the PU holds to ~1e-12 only.
constexpr double h = 0.1;
double dilatation_factor(int order, SupportShape shape) {
  const double f = order <= 0 ? 1.8 : (order == 3 ? 4.0 : 2.0 + 0.5 * order);
  return shape == SupportShape::circle ? f : 0.85 * f;
}

std::unique_ptr<PartitionOfUnity> make_meshfree(int order, const WeightParams& w, SupportShape shape,
                                                double scale = 1.0) {
  Supports s{perturbed_grid(Box{}, 11, 11, 0.3, 42), {}, shape};
  for (Vec2& p : s.nodes.points) p *= scale;
  s.radius = dilatation_from_spacing(s.nodes, dilatation_factor(order, shape), h * scale);
  if (order < 0) return std::make_unique<Shepard>(std::move(s), w);
  return std::make_unique<MovingLeastSquares>(std::move(s), w, order);
}

std::vector<Vec2> random_points(int count, unsigned seed, double scale = 1.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x(static_cast<std::size_t>(count));
  for (Vec2& p : x) p = scale * Vec2(u(rng), u(rng));
  return x;
}

// |Σ φ_i − 1| and, for each derivative, |Σ ∂φ_i| / Σ |∂φ_i| (dimensionless), maxima over points.
struct PuErrors {
  double unity = 0.0, gradient = 0.0, hessian = 0.0;
};

PuErrors partition_errors(const PartitionOfUnity& pu, const std::vector<Vec2>& points, Derivatives what) {
  PuErrors e;
  PuEvaluation ev;
  for (const Vec2& x : points) {
    pu.evaluate(x, what, ev);
    e.unity = std::max(e.unity, std::abs(ev.values.sum() - 1.0));
    if (wants(what, Derivatives::gradients))
      for (int c = 0; c < 2; ++c)
        e.gradient = std::max(e.gradient, std::abs(ev.gradients.col(c).sum()) / ev.gradients.col(c).cwiseAbs().sum());
    if (wants(what, Derivatives::hessians))
      for (int c = 0; c < 3; ++c) {
        const double scale = ev.hessians.col(c).cwiseAbs().sum();
        if (scale > 0.0) e.hessian = std::max(e.hessian, std::abs(ev.hessians.col(c).sum()) / scale);
      }
  }
  return e;
}

// Max over the stencil-compatible points of ‖FD − analytic‖∞ / ‖analytic‖∞ for gradients and
// Hessians (the latter from central differences of the analytic gradients). Points whose stencil
// changes the set of non-zero functions (it crosses a support or element boundary, where C⁰ or
// C⁻¹ weights have kinks or jumps) are skipped; returns how many were checked.
struct FdErrors {
  double gradient = 0.0, hessian = 0.0;
  int checked = 0;
};

FdErrors finite_difference_errors(const PartitionOfUnity& pu, const std::vector<Vec2>& points, double step,
                                  bool hessians) {
  FdErrors e;
  PuEvaluation c, xp, xm, yp, ym;
  const Derivatives what = hessians ? Derivatives::hessians : Derivatives::gradients;
  for (const Vec2& x : points) {
    pu.evaluate(x, what, c);
    pu.evaluate(x + Vec2(step, 0), Derivatives::gradients, xp);
    pu.evaluate(x - Vec2(step, 0), Derivatives::gradients, xm);
    pu.evaluate(x + Vec2(0, step), Derivatives::gradients, yp);
    pu.evaluate(x - Vec2(0, step), Derivatives::gradients, ym);
    if (xp.nodes != c.nodes || xm.nodes != c.nodes || yp.nodes != c.nodes || ym.nodes != c.nodes) continue;
    ++e.checked;
    Eigen::MatrixX2d fd(c.size(), 2);
    fd.col(0) = (xp.values - xm.values) / (2 * step);
    fd.col(1) = (yp.values - ym.values) / (2 * step);
    e.gradient = std::max(e.gradient, (fd - c.gradients).cwiseAbs().maxCoeff() / c.gradients.cwiseAbs().maxCoeff());
    if (!hessians) continue;
    Eigen::MatrixX3d fh(c.size(), 3);
    fh.col(0) = (xp.gradients.col(0) - xm.gradients.col(0)) / (2 * step);
    fh.col(1) = 0.5 * ((yp.gradients.col(0) - ym.gradients.col(0)) + (xp.gradients.col(1) - xm.gradients.col(1))) /
                (2 * step);
    fh.col(2) = (yp.gradients.col(1) - ym.gradients.col(1)) / (2 * step);
    const double scale = c.hessians.cwiseAbs().maxCoeff();
    if (scale > 0.0) e.hessian = std::max(e.hessian, (fh - c.hessians).cwiseAbs().maxCoeff() / scale);
  }
  return e;
}

void check_partition_of_unity(int order, SupportShape shape, int point_count) {
  const auto points = random_points(point_count, 1);
  for (const WeightCase& w : weights()) {
    if (w.params.kind == WeightKind::singular && shape == SupportShape::rectangle) continue;
    const auto pu = make_meshfree(order, w.params, shape);
    INFO(pu->name());
    // Derivatives exist at random points for every weight (exponential1 jumps and the C⁰
    // weights kink only on support boundaries, singular only blows up on the nodes, both null
    // sets), so the nullity identities are checked for all of them.
    const PuErrors e = partition_errors(*pu, points, Derivatives::hessians);
    CHECK(e.unity <= 1e-13);
    CHECK(e.gradient <= 1e-13);
    // Singular weight with n = 3: within ~0.01 h of a node M(x) is dominated by that node's
    // rank-one term (rcond ~ q^k), and Σ ∂²φ_i reaches 2.4e-13 of Σ|∂²φ_i|: one digit less.
    const bool singular_cubic = w.params.kind == WeightKind::singular && order == 3;
    CHECK(e.hessian <= (singular_cubic ? 1e-12 : 1e-13));
  }
}

}  // namespace

TEST_CASE("meshfree PUs: partition of unity and of nullity at 200 random points", "[pu]") {
  const int order = GENERATE(-1, 0, 1, 2, 3);
  const auto shape = GENERATE(SupportShape::circle, SupportShape::rectangle);
  check_partition_of_unity(order, shape, 200);
}

// The 1,000 points; [slow] only because the sanitizer build is ~20× slower.
TEST_CASE("meshfree PUs: partition of unity and of nullity at 1,000 random points", "[pu][slow]") {
  const int order = GENERATE(-1, 0, 1, 2, 3);
  const auto shape = GENERATE(SupportShape::circle, SupportShape::rectangle);
  check_partition_of_unity(order, shape, 1000);
}

TEST_CASE("FE hats: partition of unity and of nullity at 1,000 random points", "[pu][fe]") {
  const auto element = GENERATE(FeElement::p1_triangle, FeElement::q1_quadrilateral);
  const FiniteElementHats pu(Box{Vec2(-1, 0.5), Vec2(2, 1.5)}, 7, 4, element);
  auto points = random_points(1000, 2);
  for (Vec2& p : points) p = Vec2(-1 + 3 * p.x(), 0.5 + p.y());
  const PuErrors e = partition_errors(pu, points, Derivatives::hessians);
  CHECK(e.unity <= 1e-13);
  CHECK(e.gradient <= 1e-13);
  CHECK(e.hessian <= 1e-13);
}

TEST_CASE("meshfree PUs: gradients and Hessians agree with central differences", "[pu]") {
  const int order = GENERATE(-1, 0, 1, 2, 3);
  const auto shape = GENERATE(SupportShape::circle, SupportShape::rectangle);
  const auto points = random_points(200, 3);
  for (const WeightCase& w : weights()) {
    if (w.params.kind == WeightKind::singular && shape == SupportShape::rectangle) continue;
    const auto pu = make_meshfree(order, w.params, shape);
    INFO(pu->name());
    const FdErrors e = finite_difference_errors(*pu, points, 1e-6, true);
    CHECK(e.checked >= 100);
    CHECK(e.gradient <= 1e-6);
    CHECK(e.hessian <= 1e-6);
  }
}

TEST_CASE("FE hats: gradients agree with central differences inside the elements", "[pu][fe]") {
  const auto element = GENERATE(FeElement::p1_triangle, FeElement::q1_quadrilateral);
  const FiniteElementHats pu(Box{}, 6, 5, element);
  const FdErrors e = finite_difference_errors(pu, random_points(300, 4), 1e-6, element == FeElement::q1_quadrilateral);
  CHECK(e.checked >= 250);
  CHECK(e.gradient <= 1e-6);
  CHECK(e.hessian <= 1e-6);
}

TEST_CASE("meshfree PUs: scaling nodes and dilatations by 1e-6 and 1e6 leaves φ unchanged", "[pu]") {
  const int order = GENERATE(-1, 1, 2, 3);
  const auto shape = GENERATE(SupportShape::circle, SupportShape::rectangle);
  const double scale = GENERATE(1e-6, 1e6);
  const auto points = random_points(200, 5);
  for (const WeightCase& w : weights()) {
    if (w.params.kind == WeightKind::singular && shape == SupportShape::rectangle) continue;
    const auto pu = make_meshfree(order, w.params, shape), scaled = make_meshfree(order, w.params, shape, scale);
    INFO(pu->name() << " scale " << scale);
    PuEvaluation a, b;
    double dphi = 0.0, dgrad = 0.0;
    for (const Vec2& x : points) {
      pu->evaluate(x, Derivatives::gradients, a);
      scaled->evaluate(scale * x, Derivatives::gradients, b);
      REQUIRE(a.nodes == b.nodes);
      dphi = std::max(dphi, (a.values - b.values).cwiseAbs().maxCoeff());
      dgrad = std::max(dgrad, (a.gradients - scale * b.gradients).cwiseAbs().maxCoeff() / a.gradients.cwiseAbs().maxCoeff());
    }
    CHECK(dphi < 1e-10);
    CHECK(dgrad < 1e-9);
  }
}

TEST_CASE("PU evaluation is thread-safe", "[pu]") {
  const auto pu = make_meshfree(2, WeightParams{}, SupportShape::circle);
  const auto shepard = make_meshfree(-1, WeightParams{}, SupportShape::rectangle);
  const auto points = random_points(2000, 6);
  auto run = [&](const PartitionOfUnity& p, std::vector<double>& sums) {
    PuEvaluation ev;
    for (const Vec2& x : points) {
      p.evaluate(x, Derivatives::hessians, ev);
      sums.push_back(ev.values.dot(ev.values) + ev.gradients.squaredNorm() + ev.hessians.squaredNorm());
    }
  };
  std::vector<double> serial, serial2, par1, par2, par3;
  run(*pu, serial);
  run(*shepard, serial2);
  std::thread t1([&] { run(*pu, par1); }), t2([&] { run(*pu, par2); }), t3([&] { run(*shepard, par3); });
  t1.join();
  t2.join();
  t3.join();
  CHECK(par1 == serial);
  CHECK(par2 == serial);
  CHECK(par3 == serial2);
}
