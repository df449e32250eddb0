// The element search of FE hats on an unstructured mesh (pu/triangle_mesh_hats.hpp: rtree of
// the triangles' boxes + barycentric test) against the index arithmetic of the structured mesh
// (pu/fe_hats.hpp), both P1 on the unit square with about the same number of triangles
// (structured 100 × 100 cells: 20,000; generated size 0.0145: 23,932), values + gradients at
// 10,000 fixed uniform random points per iteration, one thread; and the cost of the mesh itself.
// Measured (2 shared cores, Release): structured 34 M points/s, unstructured 1.9 M points/s
// (≈ 0.5 µs a point: the rtree query and ~3 barycentric tests); CGAL's mesher 2,000 triangles in
// 5 ms, 24,600 in 0.1 s, 201,000 in 1.8 s (CPU).
// Run: build/bench/bench_triangle_mesh_search [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "geometry/mesh_generation.hpp"
#include "pu/fe_hats.hpp"
#include "pu/triangle_mesh_hats.hpp"

namespace {

using namespace pum;

std::vector<Vec2> points() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x(10'000);
  for (Vec2& p : x) p = Vec2(u(rng), u(rng));
  return x;
}

template <class Pu>
void evaluate(benchmark::State& state, const Pu& pu) {
  const std::vector<Vec2> x = points();
  PuEvaluation ev;
  for (auto _ : state)
    for (const Vec2& p : x) {
      pu.evaluate(p, Derivatives::gradients, ev);
      benchmark::DoNotOptimize(ev.values.data());
    }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(x.size()));
}

MeshGenerationOptions options(double size) {
  MeshGenerationOptions o;
  o.size = size;
  return o;
}

void structured(benchmark::State& state) { evaluate(state, FiniteElementHats(Box{}, 100, 100, FeElement::p1_triangle)); }

void unstructured(benchmark::State& state) {
  const TriangleMeshHats pu(generate_mesh(Domain::rectangle(Box{}), options(0.0145)));
  state.counters["triangles"] = static_cast<double>(pu.mesh().triangle_count());
  evaluate(state, pu);
}

void generate(benchmark::State& state) {
  const double size = 1.0 / static_cast<double>(state.range(0));
  Index triangles = 0;
  for (auto _ : state) {
    const TriangleMesh m = generate_mesh(Domain::rectangle(Box{}), options(size));
    triangles = m.triangle_count();
    benchmark::DoNotOptimize(triangles);
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}

}  // namespace

BENCHMARK(structured)->Unit(benchmark::kMillisecond);
BENCHMARK(unstructured)->Unit(benchmark::kMillisecond);
BENCHMARK(generate)->Arg(20)->Arg(70)->Arg(200)->Unit(benchmark::kMillisecond);
