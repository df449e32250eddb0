#pragma once
// Threaded loops whose results do not depend on the number of threads.
//
// Work is cut into contiguous chunks whose boundaries depend only on the item count and the
// chunk size, never on the thread count. Each chunk writes its own partial result; the caller
// merges the partial results in chunk order. So every floating-point sum is formed in the same
// order with 1, 2 or 64 threads, and result.json is bitwise reproducible across --threads.
//
// OpenMP (g++'s libgomp) rather than std::thread: the loops are plain counted loops, libgomp
// keeps a thread pool across loops (assembly calls several per solve) and dynamic scheduling of
// unequal chunks (cut cells, enriched nodes) is one clause. Without OpenMP the loops run serially.
#include <algorithm>
#include <exception>
#include <mutex>

#include "core/types.hpp"

namespace pum {

/// The number of threads the parallel loops use (≥ 1). Initially the environment variable
/// PUM_THREADS if set (validated by the driver), else every hardware thread.
int thread_count();
/// Sets the thread count (n ≥ 1; InputError("--threads") otherwise).
void set_thread_count(int n);

/// Chunks of `chunk_size` consecutive items of [0, items): chunk c is [c·size, min((c+1)·size, items)).
struct ChunkRange {
  Index begin = 0;
  Index end = 0;
};

inline Index chunk_count(Index items, Index chunk_size) {
  return items <= 0 ? 0 : (items + chunk_size - 1) / chunk_size;
}

/// Calls body(chunk, range) for every chunk, on thread_count() threads, in no particular order.
/// The first exception thrown by a body is rethrown here after all threads have stopped (the
/// others are dropped); once one is thrown, chunks not yet started are skipped.
template <class Body>
void for_each_chunk(Index items, Index chunk_size, Body&& body) {
  const Index chunks = chunk_count(items, std::max<Index>(chunk_size, 1));
  std::exception_ptr error;
  std::mutex error_mutex;
  bool failed = false;
#pragma omp parallel for schedule(dynamic, 1) num_threads(thread_count()) if (chunks > 1)
  for (Index c = 0; c < chunks; ++c) {
    {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (failed) continue;
    }
    try {
      const Index begin = c * chunk_size;
      body(c, ChunkRange{begin, std::min(items, begin + chunk_size)});
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!failed) error = std::current_exception();
      failed = true;
    }
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace pum
