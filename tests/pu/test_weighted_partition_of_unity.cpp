// The shared core of Shepard and MLS (pu/weighted_partition_of_unity.hpp): values recorded
// before the core was factored out, the cell-wise neighbour search against the per-point one
// (bit for bit), and the distance hook of Fries & Matthies 2004, §6.4 (Euclidean and scaled
// distances reproduce plain PUs; a modified distance's derivatives against finite differences).
#include <catch2/catch.hpp>
#include <algorithm>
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

constexpr double h = 0.1;  // spacing of the 11 × 11 perturbed grid on the unit square

// order −1: Shepard; 0..3: MLS. Dilatations as in test_pu_properties.cpp.
std::unique_ptr<WeightedPartitionOfUnity> make_pu(int order, const WeightParams& w, SupportShape shape,
                                                  double factor = 0.0,
                                                  std::shared_ptr<const DistanceCriterion> criterion = nullptr) {
  Supports s{perturbed_grid(Box{}, 11, 11, 0.3, 42), {}, shape};
  if (factor == 0.0) {
    factor = order <= 0 ? 1.8 : (order == 3 ? 4.0 : 2.0 + 0.5 * order);
    if (shape == SupportShape::rectangle) factor *= 0.85;
  }
  s.radius = dilatation_from_spacing(s.nodes, factor, h);
  if (order < 0) return std::make_unique<Shepard>(std::move(s), w, std::move(criterion));
  return std::make_unique<MovingLeastSquares>(std::move(s), w, order, MlsTolerances{}, std::move(criterion));
}

std::vector<Vec2> random_points(int count, unsigned seed, const Box& box = Box{}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x(static_cast<std::size_t>(count));
  for (Vec2& p : x) p = box.lo + Vec2(box.width() * u(rng), box.height() * u(rng));
  return x;
}

// max |a − b| / max(1, max |a|) over one block of an evaluation (values, gradients or Hessians).
template <typename A, typename B>
double relative_difference(const A& a, const B& b) {
  if (a.size() == 0) return 0.0;
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, a.cwiseAbs().maxCoeff());
}

// d = |x − x_I| with ∇d = n and ∇²d = (I − n nᵀ)/d, n = (x − x_I)/d, divided by `c`
// (c = 1: the Euclidean distance the plain PUs use; c < 1 shrinks every support to c·ρ).
class ScaledDistance final : public DistanceCriterion {
 public:
  explicit ScaledDistance(double c) : c_(c) {}
  DistanceStatus distance(Index, const Vec2& node, const Vec2& x, Derivatives what, NodeDistance& out) const override {
    const Vec2 d = x - node;
    const double r = d.norm();
    out.value = r / c_;
    if (!wants(what, Derivatives::gradients) || r == 0.0) return DistanceStatus::modified;
    const Vec2 n = d / r;
    out.gradient = n / c_;
    out.hessian = Eigen::Vector3d(1.0 - n.x() * n.x(), -n.x() * n.y(), 1.0 - n.y() * n.y()) / (r * c_);
    return DistanceStatus::modified;
  }
  std::string name() const override { return "scaled"; }

 private:
  double c_;
};

// A smooth lengthening d = s_0 + α |x − z|² (s_0 = |x − x_I|; shaped like the transparency
// method's s_0 + ρ (s_c/s̄_c)^γ, §6.4.3) and a wall {x = 0.5, y > 0.6} that hides the nodes on
// its other side from x (the visibility criterion, §6.4.1, with the ray test reduced to sides).
class WallDistance final : public DistanceCriterion {
 public:
  static constexpr double alpha = 0.05;
  static inline const Vec2 z{0.3, 0.8};
  static bool hidden(const Vec2& node, const Vec2& x) {
    return (x.x() - 0.5) * (node.x() - 0.5) < 0.0 && x.y() > 0.6 && node.y() > 0.6;
  }
  DistanceStatus distance(Index, const Vec2& node, const Vec2& x, Derivatives what, NodeDistance& out) const override {
    if (hidden(node, x)) return DistanceStatus::invisible;
    const Vec2 d = x - node, e = x - z;
    const double r = d.norm();
    out.value = r + alpha * e.squaredNorm();
    if (!wants(what, Derivatives::gradients)) return DistanceStatus::modified;
    const Vec2 n = r > 0.0 ? Vec2(d / r) : Vec2::Zero();
    out.gradient = n + 2.0 * alpha * e;
    if (r > 0.0)
      out.hessian = Eigen::Vector3d(1.0 - n.x() * n.x(), -n.x() * n.y(), 1.0 - n.y() * n.y()) / r;
    out.hessian += Eigen::Vector3d(2.0 * alpha, 0.0, 2.0 * alpha);
    return DistanceStatus::modified;
  }
  std::string name() const override { return "wall"; }
};

// Leaves every node Euclidean: the PU's own formulas, only routed through the hook.
class UnmodifiedDistance final : public DistanceCriterion {
 public:
  DistanceStatus distance(Index, const Vec2&, const Vec2&, Derivatives, NodeDistance&) const override {
    return DistanceStatus::euclidean;
  }
  std::string name() const override { return "unmodified"; }
};

// A hooked and a plain PU agree to rounding, not bit for bit: the chain rule w'' ∇q∇qᵀ + w' ∇²q
// and the plain (w'/q)/ρ² I + (w'' − w'/q)/ρ² n nᵀ differ in the last bits, and d/c with radii ρ/c
// also changes MLS's basis scaling s (the mean of the unmodified ρ_i). Values and Shepard agree to
// 1e-14 (relative to max(1, max |entry|)); MLS carries the last bits through its derivative solves
// (eqs. 4.2–4.3): measured n = 1: gradients 7e-15, Hessians 2.5e-14; n = 2: 4.2e-14 and 2.1e-13.
double hook_tolerance(int order, Derivatives what) {
  if (order < 1 || what == Derivatives::values) return 1e-14;
  if (what == Derivatives::gradients) return order == 1 ? 1e-14 : 1e-13;
  return order == 1 ? 5e-14 : 5e-13;
}

const WeightParams cubic{WeightKind::cubic_spline, 1, 0.4};
const WeightParams singular{WeightKind::singular, 2, 0.4};
const WeightParams exponential3{WeightKind::exponential3, 1, 0.4};
// GENERATE over an index: GENERATE(cubic, ...) would hold references to its arguments.
const WeightParams test_weights[] = {cubic, singular, exponential3};

}  // namespace

// Recorded with the Shepard and MLS of commit c504ff8 (before WeightedPartitionOfUnity), Release
// build, g++ 12.2: φ_0, ∂yφ_{n−1} and ∂xyφ_{n/2} with Derivatives::hessians at two random points
// per PU. Compared exactly: the refactoring moved code, not arithmetic (IEEE operations in the
// same order; no FMA contraction on the x86-64 baseline target).
TEST_CASE("Shepard and MLS reproduce the values recorded before the shared core bit for bit", "[pu][weighted]") {
  struct Recorded {
    int weight, shape, order, point;
    long n;
    double value, gradient_y, hessian_xy;
  };
  const Recorded recorded[] = {
    {0, 0, -1, 2, 7, 0x1.7b3d50789cb1ep-5, 0x1.2872a65859327p+1, -0x1.82bb18a99e9a6p+2},
    {0, 0, -1, 3, 11, 0x1.9746930c5c7bdp-5, 0x1.aeed56dfa6b21p-9, -0x1.1795c0f30bd51p+5},
    {0, 0, 0, 2, 7, 0x1.7b3d50789cb1ep-5, 0x1.2872a65859327p+1, -0x1.82bb18a99e9a8p+2},
    {0, 0, 0, 3, 11, 0x1.9746930c5c7bcp-5, 0x1.aeed56dfa6b2p-9, -0x1.1795c0f30bd5p+5},
    {0, 0, 1, 2, 13, 0x1.c52c1f338077fp-16, 0x1.0a44a66bd058bp-2, 0x1.950f8e8f507fp-4},
    {0, 0, 1, 3, 22, 0x1.5ff3cad531a22p-10, 0x1.198f7cbebbe11p-7, -0x1.c087e9d99c8bep+2},
    {0, 0, 2, 2, 17, -0x1.6f86276584a49p-8, -0x1.8dda56ce34774p-3, -0x1.34fcac88c545dp-2},
    {0, 0, 2, 3, 30, -0x1.9ff2030e5ce02p-11, -0x1.9302c11fabe42p-5, -0x1.8a622a0097938p-1},
    {0, 0, 3, 2, 24, 0x1.583c051b64fd8p-8, -0x1.85689b388f938p-2, -0x1.dc29403e44f77p+2},
    {0, 0, 3, 3, 52, -0x1.1d3f732fa2dd3p-14, -0x1.fce9547a68c38p-5, -0x1.edf59ce33a713p+1},
    {0, 1, -1, 2, 6, 0x1.9d890cb174dcfp-6, 0x1.a742c2a79e7c1p+0, 0x1.233e2a663e668p+5},
    {0, 1, -1, 3, 9, 0x1.d86d6909d963ap-6, 0x1.3de05cf793411p-12, -0x1.dbff106a25349p+5},
    {0, 1, 0, 2, 6, 0x1.9d890cb174ddp-6, 0x1.a742c2a79e7c2p+0, 0x1.233e2a663e669p+5},
    {0, 1, 0, 3, 9, 0x1.d86d6909d963bp-6, 0x1.3de05cf793412p-12, -0x1.dbff106a2534ap+5},
    {0, 1, 1, 2, 14, -0x1.15429490d1998p-17, 0x1.fbbe3e74b055dp-4, -0x1.0feebe54599ecp+2},
    {0, 1, 1, 3, 19, 0x1.9c324a2e70f79p-13, 0x1.92002036215adp-12, -0x1.7a11e37471941p+3},
    {0, 1, 2, 2, 15, -0x1.fb1836d922ae5p-9, -0x1.4a3af363d6d88p-2, -0x1.47ad84605585cp+2},
    {0, 1, 2, 3, 26, -0x1.431bf6908e64p-18, -0x1.4f1b024ed21efp-5, -0x1.ed8e358517b5dp+4},
    {0, 1, 3, 2, 24, 0x1.367f0378c2f13p-8, -0x1.28fc7e0dffb52p-5, -0x1.2dabadc280264p+1},
    {0, 1, 3, 3, 48, -0x1.4240031425b6cp-18, -0x1.1d63f9ee384b1p-8, -0x1.224c5e0091987p+2},
    {1, 0, -1, 2, 7, 0x1.34587776230bcp-6, 0x1.afbb789c1cb48p-1, -0x1.92e785beaced5p+5},
    {1, 0, -1, 3, 11, 0x1.66f6e93e4af27p-5, 0x1.33e5bd9045a1cp-2, -0x1.e63bfe2a9776cp+7},
    {1, 0, 0, 2, 7, 0x1.34587776230bcp-6, 0x1.afbb789c1cb49p-1, -0x1.92e785beaced8p+5},
    {1, 0, 0, 3, 11, 0x1.66f6e93e4af29p-5, 0x1.33e5bd9045a1dp-2, -0x1.e63bfe2a9776ep+7},
    {1, 0, 1, 2, 13, 0x1.033643ba30fa6p-9, 0x1.860043d7f75d6p-2, -0x1.ed56db04f0ac8p+4},
    {1, 0, 1, 3, 22, 0x1.c29b518791be1p-8, 0x1.14631bbbca2b4p-5, -0x1.3afb3f8fc55e9p+8},
    {1, 0, 2, 2, 17, -0x1.3f22beebffb61p-9, 0x1.0330049e24bb4p-1, 0x1.3ed5eb6208d11p+2},
    {1, 0, 2, 3, 30, -0x1.1fc822b51df99p-9, -0x1.0721a632dc8cdp-4, -0x1.d876a79978ae6p+2},
    {1, 0, 3, 2, 24, 0x1.a06386d155435p-9, -0x1.23d798c06985ap-2, -0x1.588328850181ep+4},
    {1, 0, 3, 3, 52, -0x1.c81f92d61cf93p-10, 0x1.36bcee24522b5p-5, 0x1.14e80431fcdd4p+5},
    {2, 0, -1, 2, 7, 0x1.4c962d6bd322fp-5, 0x1.017d794b20775p+1, -0x1.9d108c14452cdp+3},
    {2, 0, -1, 3, 11, 0x1.7648438aace5dp-5, 0x1.70f809400cdb6p-4, -0x1.4d3dc82386255p+5},
    {2, 0, 0, 2, 7, 0x1.4c962d6bd322fp-5, 0x1.017d794b20775p+1, -0x1.9d108c14452cbp+3},
    {2, 0, 0, 3, 11, 0x1.7648438aace5dp-5, 0x1.70f809400cdb5p-4, -0x1.4d3dc82386256p+5},
    {2, 0, 1, 2, 13, 0x1.440036ea4ae54p-14, 0x1.06a533b6485fdp-2, -0x1.992e1bc05d1a3p+1},
    {2, 0, 1, 3, 22, 0x1.3edef104e797dp-9, 0x1.4423dd10aa738p-5, -0x1.23c13835d08bep+3},
    {2, 0, 2, 2, 17, -0x1.bd9b5f5790596p-8, -0x1.971fdb155c38cp-4, 0x1.f3e9b0830b911p-1},
    {2, 0, 2, 3, 30, -0x1.43f8725f0d164p-9, -0x1.ba849531c7a7bp-4, -0x1.8d9544a12da9ep-1},
    {2, 0, 3, 2, 24, 0x1.5764572af724ep-8, -0x1.4675c8f9d2347p-2, -0x1.d9328807e1ad8p+2},
    {2, 0, 3, 3, 52, -0x1.720e78ed7d528p-11, -0x1.e01c63d2f2fc5p-5, -0x1.04797ec01ddfep+2},
    {2, 1, -1, 2, 6, 0x1.3609709fc0518p-6, 0x1.5281fb8b77ac1p+0, 0x1.49f9c9a03c0eap+5},
    {2, 1, -1, 3, 9, 0x1.89be7fa56d8c5p-6, 0x1.2102c9f7d0146p-6, -0x1.168d5961bf304p+6},
    {2, 1, 0, 2, 6, 0x1.3609709fc0518p-6, 0x1.5281fb8b77acp+0, 0x1.49f9c9a03c0eap+5},
    {2, 1, 0, 3, 9, 0x1.89be7fa56d8c5p-6, 0x1.2102c9f7d0146p-6, -0x1.168d5961bf304p+6},
    {2, 1, 1, 2, 14, -0x1.410c9408a592cp-16, 0x1.078984fb16548p-3, -0x1.4467ac47e73e8p+2},
    {2, 1, 1, 3, 19, 0x1.21b6c50467bb7p-11, 0x1.ae3f96d40e116p-9, -0x1.a37afac6fe887p+3},
    {2, 1, 2, 2, 15, -0x1.a07c1e011afp-9, -0x1.b9250d1af613cp-3, -0x1.1ec3f4c953444p+3},
    {2, 1, 2, 3, 26, -0x1.5aa993f3e34cbp-12, -0x1.5ecb8ac544ce4p-5, -0x1.dcf0e48b94274p+4},
    {2, 1, 3, 2, 24, 0x1.fd4e6a903db26p-9, -0x1.8d45fd9c395e1p-3, -0x1.33599579504edp+1},
    {2, 1, 3, 3, 48, -0x1.718a0e65c88f4p-15, -0x1.29b9508b3b3d4p-8, -0x1.63bbf85c8d6f6p+2},
    {3, 0, -1, 2, 7, 0x1.39453334a6872p-4, 0x1.723c990cb2fe5p+1, 0x1.06e9c13cf4d33p-2},
    {3, 0, -1, 3, 11, 0x1.2a9d8933279d8p-4, 0x1.106efeb473c23p-7, -0x1.feef2f1f10eb5p+1},
    {3, 0, 0, 2, 7, 0x1.39453334a6872p-4, 0x1.723c990cb2fe6p+1, 0x1.06e9c13cf4d38p-2},
    {3, 0, 0, 3, 11, 0x1.2a9d8933279d8p-4, 0x1.106efeb473c23p-7, -0x1.feef2f1f10eb8p+1},
    {3, 0, 1, 2, 13, 0x1.4379d0a433594p-12, 0x1.23c4e0fce8f0ap-1, 0x1.79e0632932558p-1},
    {3, 0, 1, 3, 22, 0x1.7817dcb83125dp-9, 0x1.8acc75bfcf33fp-6, -0x1.047034b60604p+1},
    {3, 0, 2, 2, 17, -0x1.3bd25e84a351bp-7, 0x1.53374fcda6058p-5, -0x1.125f1998bc3a4p+1},
    {3, 0, 2, 3, 30, -0x1.82fba766d8ecep-10, -0x1.7982912556644p-4, 0x1.3fdd496ac345p-3},
    {3, 0, 3, 2, 24, 0x1.c66f35158a021p-8, -0x1.24eced98f20cfp-1, -0x1.c82b2e2fd1fadp+2},
    {3, 0, 3, 3, 52, -0x1.52d468c69df31p-13, -0x1.fa0bfb64751d4p-4, -0x1.25780a23c2df6p-1},
    {3, 1, -1, 2, 6, 0x1.dedce3cd62b71p-5, 0x1.69c47fc5c8ae4p+1, 0x1.34f54033ea557p+4},
    {3, 1, -1, 3, 9, 0x1.bf5f18c7d552fp-5, 0x1.888e4e6d9acc3p-10, -0x1.65a74374c81c7p+4},
    {3, 1, 0, 2, 6, 0x1.dedce3cd62b71p-5, 0x1.69c47fc5c8ae5p+1, 0x1.34f54033ea555p+4},
    {3, 1, 0, 3, 9, 0x1.bf5f18c7d552fp-5, 0x1.888e4e6d9acc2p-10, -0x1.65a74374c81c6p+4},
    {3, 1, 1, 2, 14, -0x1.c9be1f05cca01p-15, 0x1.2c8dd547340e7p-2, -0x1.14af0c0e01b5p-2},
    {3, 1, 1, 3, 19, 0x1.498f19d7c3df3p-11, 0x1.56cfb6906fc7ap-9, -0x1.d94d556225a27p+2},
    {3, 1, 2, 2, 15, -0x1.568b788a79c5ep-7, -0x1.66f878e2ab9e2p-2, 0x1.3c7cf615f105fp+2},
    {3, 1, 2, 3, 26, -0x1.42f02dec281e1p-17, -0x1.0c1af0983f363p-3, -0x1.afb59a7317fcp+3},
    {3, 1, 3, 2, 24, 0x1.52cf3b32d23ddp-7, -0x1.52ef6c83db903p-4, -0x1.47c0bd9afdf28p-1},
    {3, 1, 3, 3, 48, -0x1.9969e2372787bp-16, -0x1.9e37a82fc6e3ap-6, -0x1.539141aff4b84p+1}};
  const WeightParams weights[] = {cubic, singular, {WeightKind::exponential2, 1, 0.4}, {WeightKind::spline_2k, 3, 0.4}};
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> points;
  for (int p = 0; p < 4; ++p) points.emplace_back(u(rng), u(rng));  // the recorder's points 0..3
  PuEvaluation ev;
  for (const Recorded& r : recorded) {
    const auto shape = r.shape == 0 ? SupportShape::circle : SupportShape::rectangle;
    const auto pu = make_pu(r.order, weights[r.weight], shape);
    INFO(pu->name() << " point " << r.point);
    pu->evaluate(points[static_cast<std::size_t>(r.point)], Derivatives::hessians, ev);
    REQUIRE(ev.size() == r.n);
    CHECK(ev.values(0) == r.value);
    CHECK(ev.gradients(ev.size() - 1, 1) == r.gradient_y);
    CHECK(ev.hessians(ev.size() / 2, 1) == r.hessian_xy);
  }
}

TEST_CASE("cell-wise search: the candidate path equals the per-point path bit for bit", "[pu][weighted][cells]") {
  const int order = GENERATE(-1, 1, 2);
  const auto shape = GENERATE(SupportShape::circle, SupportShape::rectangle);
  const WeightParams weight = test_weights[GENERATE(0, 1)];
  if (weight.kind == WeightKind::singular && shape == SupportShape::rectangle) return;
  const auto pu = make_pu(order, weight, shape);
  INFO(pu->name());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Index> candidates;
  PuEvaluation a, b;
  int compared = 0;
  for (int cell = 0; cell < 40; ++cell) {
    // Boxes from a tenth of the spacing to three spacings, some reaching past the domain.
    const Vec2 lo(-0.1 + 1.1 * u(rng), -0.1 + 1.1 * u(rng));
    const Box box{lo, lo + Vec2(h * (0.1 + 2.9 * u(rng)), h * (0.1 + 2.9 * u(rng)))};
    pu->candidates(box, candidates);
    REQUIRE(std::is_sorted(candidates.begin(), candidates.end()));
    auto points = random_points(20, 100 + cell, box);
    points.push_back(box.lo);  // the box is closed: its corners belong to it
    points.push_back(box.hi);
    for (const Vec2& x : points) {
      for (Derivatives what : {Derivatives::values, Derivatives::gradients, Derivatives::hessians}) {
        bool threw_a = false, threw_b = false;
        try {
          pu->evaluate(x, what, a);
        } catch (const PartitionOfUnityError&) {
          threw_a = true;  // outside the domain MLS may lack neighbours: then both paths throw
        }
        try {
          pu->evaluate(x, what, b, candidates);
        } catch (const PartitionOfUnityError&) {
          threw_b = true;
        }
        REQUIRE(threw_a == threw_b);
        if (threw_a) continue;
        REQUIRE(a.nodes == b.nodes);
        REQUIRE(std::includes(candidates.begin(), candidates.end(), a.nodes.begin(), a.nodes.end()));
        CHECK(a.values == b.values);
        CHECK(a.gradients == b.gradients);
        CHECK(a.hessians == b.hessians);
        ++compared;
      }
    }
  }
  CHECK(compared >= 40 * 22 * 3 * 9 / 10);
}

TEST_CASE("cell-wise search: a point outside the candidates' box is the caller's error", "[pu][weighted][cells]") {
  // Documented, not detected (PartitionOfUnity::evaluate with candidates): the result is the PU
  // of the candidates that contain x. Near the box it lacks some nodes; far away it has none.
  const auto pu = make_pu(-1, cubic, SupportShape::circle);
  std::vector<Index> candidates;
  pu->candidates(Box{Vec2(0.2, 0.2), Vec2(0.3, 0.3)}, candidates);
  PuEvaluation a, b;
  const Vec2 near(0.35, 0.25);
  pu->evaluate(near, Derivatives::values, a);
  pu->evaluate(near, Derivatives::values, b, candidates);
  CHECK(b.size() < a.size());
  CHECK(std::includes(a.nodes.begin(), a.nodes.end(), b.nodes.begin(), b.nodes.end()));
  CHECK(std::abs(b.values.sum() - 1.0) < 1e-14);  // a partition of unity, but of the wrong nodes
  CHECK_THROWS_AS(pu->evaluate(Vec2(0.9, 0.9), Derivatives::values, b, candidates), PartitionOfUnityError);
}

TEST_CASE("cell-wise search: PUs without it return no candidates and evaluate per point", "[pu][cells]") {
  const FiniteElementHats pu(Box{}, 4, 4, FeElement::q1_quadrilateral);
  std::vector<Index> candidates{1, 2};
  pu.candidates(Box{Vec2(0.1, 0.1), Vec2(0.2, 0.2)}, candidates);
  CHECK(candidates.empty());
  PuEvaluation a, b;
  pu.evaluate(Vec2(0.15, 0.12), Derivatives::gradients, a);
  pu.evaluate(Vec2(0.15, 0.12), Derivatives::gradients, b, candidates);
  CHECK(a.nodes == b.nodes);
  CHECK(a.values == b.values);
  CHECK(a.gradients == b.gradients);
}

TEST_CASE("distance hook: the Euclidean distance reproduces the plain PU", "[pu][weighted][distance]") {
  const int order = GENERATE(-1, 1, 2);
  const WeightParams weight = test_weights[GENERATE(0, 1, 2)];
  const auto plain = make_pu(order, weight, SupportShape::circle);
  const auto hooked = make_pu(order, weight, SupportShape::circle, 0.0, std::make_shared<ScaledDistance>(1.0));
  INFO(hooked->name());
  CHECK(hooked->name().find("distance=scaled") != std::string::npos);
  double dv = 0.0, dg = 0.0, dh = 0.0;
  PuEvaluation a, b;
  auto points = random_points(300, 21);
  // On a node |x − x_I| has no Hessian, so a modified distance cannot give the limit there
  // (DistanceCriterion: return `euclidean` near x_I); the singular weight's Kronecker delta is
  // found from d alone.
  if (weight.kind == WeightKind::singular) points.push_back(plain->node(60));
  for (const Vec2& x : points) {
    plain->evaluate(x, Derivatives::hessians, a);
    hooked->evaluate(x, Derivatives::hessians, b);
    REQUIRE(a.nodes == b.nodes);
    dv = std::max(dv, relative_difference(a.values, b.values));
    dg = std::max(dg, relative_difference(a.gradients, b.gradients));
    dh = std::max(dh, relative_difference(a.hessians, b.hessians));
  }
  CHECK(dv <= 1e-14);
  CHECK(dg <= hook_tolerance(order, Derivatives::gradients));
  CHECK(dh <= hook_tolerance(order, Derivatives::hessians));
}

TEST_CASE("distance hook: nodes left Euclidean give the plain PU bit for bit", "[pu][weighted][distance]") {
  const int order = GENERATE(-1, 1, 2);
  const WeightParams weight = test_weights[GENERATE(0, 1, 2)];
  const auto plain = make_pu(order, weight, SupportShape::circle);
  const auto hooked = make_pu(order, weight, SupportShape::circle, 0.0, std::make_shared<UnmodifiedDistance>());
  INFO(hooked->name());
  PuEvaluation a, b;
  auto points = random_points(200, 24);
  points.push_back(plain->node(60));
  for (const Vec2& x : points) {
    plain->evaluate(x, Derivatives::hessians, a);
    hooked->evaluate(x, Derivatives::hessians, b);
    REQUIRE(a.nodes == b.nodes);
    CHECK(a.values == b.values);
    CHECK(a.gradients == b.gradients);
    CHECK(a.hessians == b.hessians);
  }
}

TEST_CASE("distance hook: d/c reproduces the plain PU with radii c·ρ", "[pu][weighted][distance]") {
  const int order = GENERATE(-1, 1, 2);
  const WeightParams weight = test_weights[GENERATE(0, 1)];
  const double c = 0.8, factor = 3.0;  // effective ρ = 3h, enough for n = 2 everywhere
  const auto plain = make_pu(order, weight, SupportShape::circle, factor);
  const auto hooked =
      make_pu(order, weight, SupportShape::circle, factor / c, std::make_shared<ScaledDistance>(c));
  INFO(hooked->name());
  double dv = 0.0, dg = 0.0, dh = 0.0;
  PuEvaluation a, b;
  for (const Vec2& x : random_points(300, 22)) {
    plain->evaluate(x, Derivatives::hessians, a);
    hooked->evaluate(x, Derivatives::hessians, b);
    REQUIRE(a.nodes == b.nodes);  // the hook dropped the nodes with c·ρ ≤ |x − x_i| < ρ
    dv = std::max(dv, relative_difference(a.values, b.values));
    dg = std::max(dg, relative_difference(a.gradients, b.gradients));
    dh = std::max(dh, relative_difference(a.hessians, b.hessians));
  }
  CHECK(dv <= 1e-14);
  CHECK(dg <= hook_tolerance(order, Derivatives::gradients));
  CHECK(dh <= hook_tolerance(order, Derivatives::hessians));
}

TEST_CASE("distance hook: a modified distance gives a PU with derivatives matching central differences",
          "[pu][weighted][distance]") {
  const int order = GENERATE(-1, 1, 2);
  const WeightParams weight = test_weights[GENERATE(0, 1)];
  const auto pu = make_pu(order, weight, SupportShape::circle, 3.0, std::make_shared<WallDistance>());
  INFO(pu->name());
  const double step = 1e-6;
  PuEvaluation c, xp, xm, yp, ym;
  double unity = 0.0, eg = 0.0, eh = 0.0;
  int checked = 0, hidden_side = 0;
  for (const Vec2& x : random_points(300, 23)) {
    pu->evaluate(x, Derivatives::hessians, c);
    unity = std::max(unity, std::abs(c.values.sum() - 1.0));
    for (const Index i : c.nodes) CHECK(!WallDistance::hidden(pu->node(i), x));
    hidden_side += x.y() > 0.6;
    pu->evaluate(x + Vec2(step, 0), Derivatives::gradients, xp);
    pu->evaluate(x - Vec2(step, 0), Derivatives::gradients, xm);
    pu->evaluate(x + Vec2(0, step), Derivatives::gradients, yp);
    pu->evaluate(x - Vec2(0, step), Derivatives::gradients, ym);
    if (xp.nodes != c.nodes || xm.nodes != c.nodes || yp.nodes != c.nodes || ym.nodes != c.nodes) continue;
    ++checked;
    Eigen::MatrixX2d fd(c.size(), 2);
    fd.col(0) = (xp.values - xm.values) / (2 * step);
    fd.col(1) = (yp.values - ym.values) / (2 * step);
    eg = std::max(eg, (fd - c.gradients).cwiseAbs().maxCoeff() / c.gradients.cwiseAbs().maxCoeff());
    Eigen::MatrixX3d fh(c.size(), 3);
    fh.col(0) = (xp.gradients.col(0) - xm.gradients.col(0)) / (2 * step);
    fh.col(1) = 0.5 * ((yp.gradients.col(0) - ym.gradients.col(0)) + (xp.gradients.col(1) - xm.gradients.col(1))) /
                (2 * step);
    fh.col(2) = (yp.gradients.col(1) - ym.gradients.col(1)) / (2 * step);
    eh = std::max(eh, (fh - c.hessians).cwiseAbs().maxCoeff() / c.hessians.cwiseAbs().maxCoeff());
  }
  CHECK(hidden_side > 50);
  CHECK(checked >= 250);
  CHECK(unity <= 1e-13);
  CHECK(eg <= 1e-6);
  CHECK(eh <= 1e-6);
}

TEST_CASE("distance hook: circular supports only", "[pu][weighted][distance]") {
  Supports s{perturbed_grid(Box{}, 11, 11, 0.3, 42), {}, SupportShape::rectangle};
  s.radius = dilatation_from_spacing(s.nodes, 2.0, h);
  const auto hook = std::make_shared<ScaledDistance>(1.0);
  try {
    const Shepard pu(s, cubic, hook);
    FAIL("expected InputError");
  } catch (const InputError& e) {
    CHECK(e.path() == "pu.support");
  }
  CHECK_THROWS_AS(MovingLeastSquares(s, cubic, 1, MlsTolerances{}, hook), InputError);
}

TEST_CASE("cell-wise and hooked evaluation are thread-safe", "[pu][weighted][cells][distance]") {
  const auto pu = make_pu(2, singular, SupportShape::circle, 3.0, std::make_shared<WallDistance>());
  std::vector<Index> candidates;
  const Box box{Vec2(0.4, 0.55), Vec2(0.6, 0.75)};  // across the wall
  pu->candidates(box, candidates);
  const auto points = random_points(2000, 25, box);
  auto run = [&](std::vector<double>& sums) {
    PuEvaluation ev;
    for (const Vec2& x : points) {
      pu->evaluate(x, Derivatives::hessians, ev, candidates);
      sums.push_back(ev.values.dot(ev.values) + ev.gradients.squaredNorm() + ev.hessians.squaredNorm());
    }
  };
  std::vector<double> serial, par1, par2;
  run(serial);
  std::thread t1([&] { run(par1); }), t2([&] { run(par2); });
  t1.join();
  t2.join();
  CHECK(par1 == serial);
  CHECK(par2 == serial);
}
