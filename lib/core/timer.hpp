#pragma once
// Wall-clock timing of pipeline stages; every run reports its cost next to its error.
#include <chrono>
#include <map>
#include <string>

namespace pum {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

/// Accumulated seconds per named stage ("setup", "pu_eval", "assembly", "solve", "post").
class StageTimings {
 public:
  void add(const std::string& stage, double seconds) { seconds_[stage] += seconds; }
  double get(const std::string& stage) const {
    auto it = seconds_.find(stage);
    return it == seconds_.end() ? 0.0 : it->second;
  }
  const std::map<std::string, double>& all() const { return seconds_; }

 private:
  std::map<std::string, double> seconds_;
};

/// Adds the lifetime of the scope to one stage.
class ScopedStage {
 public:
  ScopedStage(StageTimings& timings, std::string stage) : timings_(timings), stage_(std::move(stage)) {}
  ~ScopedStage() { timings_.add(stage_, watch_.seconds()); }
  ScopedStage(const ScopedStage&) = delete;
  ScopedStage& operator=(const ScopedStage&) = delete;

 private:
  StageTimings& timings_;
  std::string stage_;
  Stopwatch watch_;
};

}  // namespace pum
