#include "core/parallel.hpp"

#include <atomic>
#include <string>
#include <thread>

#include <Eigen/Core>

#include "core/errors.hpp"

namespace pum {

namespace {

int initial_thread_count() {
  if (const char* env = std::getenv("PUM_THREADS")) {
    try {
      const int n = std::stoi(env);
      if (n >= 1) return n;
    } catch (const std::exception&) {
    }
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

// pum threads its own loops (parallel.hpp). Eigen, compiled with -fopenmp, would also start an
// OpenMP team inside every large enough dense product, inside those loops and on one thread as
// well: with high-degree enrichment (m ~ 10³ shapes per point) the assembly spent 90% of its time
// in those teams (Shepard × P6 on 5 × 5 nodes: 6.0 s → 0.55 s without them). Set before main.
[[maybe_unused]] const bool eigen_single_threaded = [] {
  Eigen::setNbThreads(1);
  return true;
}();

std::atomic<int>& current() {
  static std::atomic<int> n{initial_thread_count()};
  return n;
}

}  // namespace

int thread_count() { return current().load(); }

void set_thread_count(int n) {
  if (n < 1) throw InputError("--threads", "expected a positive integer, got " + std::to_string(n));
  current().store(n);
}

}  // namespace pum
