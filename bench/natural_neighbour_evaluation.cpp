// Evaluation throughput (points/s) of the natural-neighbour PUs (Sibson, Laplace) against MLS
// n = 1 and FE hats, all on 101 × 101 nodes of the unit square; values + gradients unless the
// name says values. 10,000 fixed uniform random points per iteration, one thread.
// Run: build/bench/bench_natural_neighbour_evaluation [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "geometry/supports.hpp"
#include "pu/fe_hats.hpp"
#include "pu/moving_least_squares.hpp"
#include "pu/natural_neighbour.hpp"

namespace {

using namespace pum;

constexpr Index grid_nodes = 101;  // per direction
constexpr double spacing = 1.0 / (grid_nodes - 1);

const NodeCloud& nodes() {
  static const NodeCloud cloud = perturbed_grid(Box{}, grid_nodes, grid_nodes, 0.4, 1);
  return cloud;
}

const std::vector<Vec2>& points() {
  static const std::vector<Vec2> p = [] {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vec2> v;
    for (int n = 0; n < 10000; ++n) v.emplace_back(u(rng), u(rng));
    return v;
  }();
  return p;
}

void run(benchmark::State& state, const PartitionOfUnity& pu, Derivatives what) {
  PuEvaluation e;
  double checksum = 0.0;
  int64_t neighbours = 0;
  for (auto _ : state) {
    for (const Vec2& x : points()) {
      pu.evaluate(x, what, e);
      checksum += e.values[0];
      neighbours += e.size();
    }
  }
  benchmark::DoNotOptimize(checksum);
  const int64_t evaluations = state.iterations() * static_cast<int64_t>(points().size());
  state.SetItemsProcessed(evaluations);
  state.counters["neighbours/point"] =
      static_cast<double>(neighbours) / static_cast<double>(evaluations);
}

void sibson(benchmark::State& state) {
  static const NaturalNeighbour pu(nodes(), NaturalNeighbourKind::sibson);
  run(state, pu, Derivatives::gradients);
}
void laplace(benchmark::State& state) {
  static const NaturalNeighbour pu(nodes(), NaturalNeighbourKind::laplace);
  run(state, pu, Derivatives::gradients);
}
void sibson_values(benchmark::State& state) {
  static const NaturalNeighbour pu(nodes(), NaturalNeighbourKind::sibson);
  run(state, pu, Derivatives::values);
}
void laplace_values(benchmark::State& state) {
  static const NaturalNeighbour pu(nodes(), NaturalNeighbourKind::laplace);
  run(state, pu, Derivatives::values);
}
// MLS n = 1, cubic spline on circles of radius ρ = 2.5 h (same perturbed nodes).
void mls_order1(benchmark::State& state) {
  static const MovingLeastSquares pu(
      Supports{nodes(), dilatation_from_spacing(nodes(), 2.5, spacing), SupportShape::circle},
      WeightParams{}, 1);
  run(state, pu, Derivatives::gradients);
}
// FE hats on the regular 100 × 100-cell mesh (same node count).
void fe_p1(benchmark::State& state) {
  static const FiniteElementHats pu(Box{}, grid_nodes - 1, grid_nodes - 1, FeElement::p1_triangle);
  run(state, pu, Derivatives::gradients);
}
void fe_q1(benchmark::State& state) {
  static const FiniteElementHats pu(Box{}, grid_nodes - 1, grid_nodes - 1,
                                    FeElement::q1_quadrilateral);
  run(state, pu, Derivatives::gradients);
}
// Setup cost: Delaunay triangulation (with hierarchy) and support boxes of the 10,201 nodes.
void natural_neighbour_construction(benchmark::State& state) {
  for (auto _ : state) {
    NaturalNeighbour pu(nodes(), NaturalNeighbourKind::sibson);
    benchmark::DoNotOptimize(pu.support_box(0));
  }
  state.SetItemsProcessed(state.iterations() * nodes().size());
}

}  // namespace

BENCHMARK(sibson)->Unit(benchmark::kMillisecond);
BENCHMARK(laplace)->Unit(benchmark::kMillisecond);
BENCHMARK(sibson_values)->Unit(benchmark::kMillisecond);
BENCHMARK(laplace_values)->Unit(benchmark::kMillisecond);
BENCHMARK(mls_order1)->Unit(benchmark::kMillisecond);
BENCHMARK(fe_p1)->Unit(benchmark::kMillisecond);
BENCHMARK(fe_q1)->Unit(benchmark::kMillisecond);
BENCHMARK(natural_neighbour_construction)->Unit(benchmark::kMillisecond);
