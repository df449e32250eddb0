// Cost of the linear-dependency detector (space/linear_dependency.hpp) on FE P1 hats × {1, ξ, η}
// (exactly 3 dependencies) and × Legendre P_p, with the greedy fixed column order and with
// COLAMD (greedy_limit = 0), one thread. The counters report functions and dependent functions.
// Run: build/bench/bench_linear_dependency [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <memory>

#include "enrichment/node_selection.hpp"
#include "enrichment/polynomial_basis.hpp"
#include "pu/fe_hats.hpp"
#include "pu/fe_quadrature.hpp"
#include "space/linear_dependency.hpp"

namespace {

using namespace pum;

/// cells per side, polynomial degree p, greedy (fixed order) or COLAMD.
void detect(benchmark::State& state) {
  const Index cells = state.range(0);
  const int degree = static_cast<int>(state.range(1));
  const bool greedy = state.range(2) != 0;
  const auto pu = std::make_shared<FiniteElementHats>(Box{}, cells, cells, FeElement::p1_triangle);
  std::vector<Index> all(static_cast<std::size_t>(pu->node_count()));
  for (Index i = 0; i < pu->node_count(); ++i) all[static_cast<std::size_t>(i)] = i;
  const auto basis = std::make_shared<PolynomialBasis>(degree, PolynomialFamily::legendre, true);
  const ApproximationSpace space(pu, assign_basis(pu->node_count(), all, basis));
  const auto quadrature = element_quadrature(*pu, 2 * (degree + 1));
  DependencyOptions options;
  options.greedy_limit = greedy ? space.dof_count() : 0;
  Index dependent = 0;
  for (auto _ : state) {
    const DependencyReport r = detect_linear_dependencies(space, quadrature, options);
    dependent = static_cast<Index>(r.dependent.size());
    benchmark::DoNotOptimize(dependent);
  }
  state.counters["functions"] = static_cast<double>(space.dof_count());
  state.counters["dependent"] = static_cast<double>(dependent);
}

}  // namespace

BENCHMARK(detect)
    ->ArgNames({"cells", "p", "greedy"})
    ->Args({8, 1, 1})
    ->Args({8, 1, 0})
    ->Args({16, 1, 1})
    ->Args({16, 1, 0})
    ->Args({32, 1, 0})
    ->Args({64, 1, 0})
    ->Args({4, 4, 1})
    ->Args({4, 4, 0})
    ->Args({4, 8, 1})
    ->Args({4, 8, 0})
    ->Unit(benchmark::kMillisecond);

