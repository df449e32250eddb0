// Per-point against cell-wise neighbour search (PartitionOfUnity::candidates and the evaluate
// overload that takes them), as the assembly loop would use them: MLS n = 1, cubic spline,
// circular supports, ρ = 2.0h (the default dilatation), a 317 × 317 node grid of the unit
// square (100,489 nodes, h = 1/316), one background cell per node interval (316² cells) with
// 4 × 4 Gauss points each (1.6 M points), values + gradients. Both variants run in one program,
// so their ratio is measured under the same load; "search" times the neighbour search alone
// (NeighbourSearch::find against one find_intersecting per cell plus the per-point filter).
// Results and the command: docs/benchmarks.md, "Cell-wise neighbour search". ~1 min per run.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/errors.hpp"
#include "pu/moving_least_squares.hpp"
#include "quadrature/gauss_legendre.hpp"

using namespace pum;

namespace {

constexpr Index grid_nodes = 317;
constexpr double h = 1.0 / (grid_nodes - 1);

const MovingLeastSquares& pu() {
  static const MovingLeastSquares mls = [] {
    Supports s{regular_grid(Box{}, grid_nodes, grid_nodes), {}, SupportShape::circle};
    s.radius = dilatation_from_spacing(s.nodes, 2.0, h);
    return MovingLeastSquares(std::move(s), WeightParams{}, 1);
  }();
  return mls;
}

struct Cell {
  Box box;
  std::vector<QuadraturePoint> points;
};

const std::vector<Cell>& cells() {
  static const std::vector<Cell> all = [] {
    std::vector<Cell> c;
    const GaussRule1D rule = gauss_legendre(4);
    for (Index j = 0; j + 1 < grid_nodes; ++j)
      for (Index i = 0; i + 1 < grid_nodes; ++i) {
        Cell cell{Box{Vec2(i * h, j * h), Vec2((i + 1) * h, (j + 1) * h)}, {}};
        append_tensor_rule(cell.box, rule, cell.points);
        c.push_back(std::move(cell));
      }
    return c;
  }();
  return all;
}

// cell_wise: one candidates() per cell, then evaluate(x, what, out, candidates) per point.
void evaluate(benchmark::State& state, bool cell_wise) {
  const MovingLeastSquares& mls = pu();
  const auto& all = cells();
  PuEvaluation ev;
  std::vector<Index> candidates;
  std::int64_t points = 0, neighbours = 0, candidate_count = 0, failures = 0;
  for (auto _ : state) {
    for (const Cell& cell : all) {
      if (cell_wise) {
        mls.candidates(cell.box, candidates);
        candidate_count += static_cast<std::int64_t>(candidates.size());
      }
      for (const QuadraturePoint& q : cell.points) {
        try {
          if (cell_wise)
            mls.evaluate(q.x, Derivatives::gradients, ev, candidates);
          else
            mls.evaluate(q.x, Derivatives::gradients, ev);
          neighbours += ev.size();
        } catch (const PartitionOfUnityError&) {
          ++failures;  // none expected: every Gauss point sees ≥ 9 nodes at ρ = 2h
        }
        benchmark::DoNotOptimize(ev.values.data());
        ++points;
      }
    }
  }
  state.SetItemsProcessed(points);
  state.counters["neighbours"] = double(neighbours) / double(points);
  state.counters["candidates"] = cell_wise ? double(candidate_count) / double(state.iterations() * all.size()) : 0.0;
  state.counters["failed"] = double(failures) / double(state.iterations());
}

// The neighbour search alone, as inside evaluate().
void search(benchmark::State& state, bool cell_wise) {
  const NeighbourSearch& s = pu().search();
  const auto& all = cells();
  std::vector<Index> nodes, candidates;
  std::int64_t points = 0;
  for (auto _ : state) {
    for (const Cell& cell : all) {
      if (cell_wise) s.find_intersecting(cell.box, candidates);
      for (const QuadraturePoint& q : cell.points) {
        if (cell_wise)
          s.find(q.x, candidates, nodes);
        else
          s.find(q.x, nodes);
        benchmark::DoNotOptimize(nodes.data());
        ++points;
      }
    }
  }
  state.SetItemsProcessed(points);
}

void BM_MlsPerPointSearch(benchmark::State& state) { evaluate(state, false); }
void BM_MlsCellwiseSearch(benchmark::State& state) { evaluate(state, true); }
void BM_SearchPerPoint(benchmark::State& state) { search(state, false); }
void BM_SearchCellwise(benchmark::State& state) { search(state, true); }

}  // namespace

BENCHMARK(BM_MlsPerPointSearch)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MlsCellwiseSearch)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SearchPerPoint)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SearchCellwise)->Unit(benchmark::kMillisecond);
