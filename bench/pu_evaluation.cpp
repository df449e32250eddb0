// Throughput of partition-of-unity evaluation (values + gradients), points per second, for
// Shepard, MLS n = 1, 2, 3 and FE hats on a 101 × 101 node grid of the unit square
// (h = 0.01), ρ/h = 2 and 3, cubic-spline weight, circular supports. Evaluation points: 10,000
// Halton points of the square; neighbour search included. Results: docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/errors.hpp"
#include "pu/fe_hats.hpp"
#include "pu/moving_least_squares.hpp"
#include "pu/shepard.hpp"

using namespace pum;

namespace {

constexpr Index grid_nodes = 101;
constexpr double h = 1.0 / (grid_nodes - 1);

const std::vector<Vec2>& evaluation_points() {
  static const std::vector<Vec2> points = halton_points(Box{}, 10000).points;
  return points;
}

Supports grid_supports(double rho_over_h) {
  Supports s{regular_grid(Box{}, grid_nodes, grid_nodes), {}, SupportShape::circle};
  s.radius = dilatation_from_spacing(s.nodes, rho_over_h, h);
  return s;
}

void run(benchmark::State& state, const PartitionOfUnity& pu) {
  const auto& points = evaluation_points();
  PuEvaluation ev;
  std::int64_t failures = 0, neighbours = 0;
  for (auto _ : state) {
    for (const Vec2& x : points) {
      try {
        pu.evaluate(x, Derivatives::gradients, ev);
        neighbours += ev.size();
      } catch (const PartitionOfUnityError&) {
        ++failures;  // counted, not hidden: MLS n = 3 at ρ/h = 2 lacks neighbours near corners
      }
      benchmark::DoNotOptimize(ev.values.data());
    }
  }
  const auto evaluations = static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(points.size());
  state.SetItemsProcessed(evaluations);
  state.counters["neighbours"] = double(neighbours) / double(std::max<std::int64_t>(evaluations - failures, 1));
  state.counters["failed"] = double(failures) / double(state.iterations());
}

void BM_Shepard(benchmark::State& state) {
  const Shepard pu(grid_supports(double(state.range(0))), WeightParams{});
  run(state, pu);
}

void BM_MovingLeastSquares(benchmark::State& state) {
  const MovingLeastSquares pu(grid_supports(double(state.range(1))), WeightParams{}, int(state.range(0)));
  run(state, pu);
}

void BM_FiniteElementHats(benchmark::State& state) {
  const FiniteElementHats pu(Box{}, grid_nodes - 1, grid_nodes - 1, FeElement(state.range(0)));
  run(state, pu);
}

}  // namespace

BENCHMARK(BM_Shepard)->ArgName("rho_over_h")->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MovingLeastSquares)
    ->ArgNames({"order", "rho_over_h"})
    ->ArgsProduct({{1, 2, 3}, {2, 3}})
    ->Unit(benchmark::kMillisecond);
// 0: P1 triangles, 1: Q1 quadrilaterals (FeElement order); ρ/h does not apply.
BENCHMARK(BM_FiniteElementHats)->ArgName("element")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
