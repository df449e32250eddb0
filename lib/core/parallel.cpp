#include "core/parallel.hpp"

#include <atomic>
#include <string>
#include <thread>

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
