#pragma once
// Wall-clock and thread-CPU stopwatches in milliseconds, and repeated timing of a function.
// Plain values: use each from one thread (a CpuStopwatch measures the thread that made it).
#include <chrono>
#include <functional>
#include <vector>

#include "core/common/cpu_clock.h"

namespace heed::app {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  void restart() { start_ = std::chrono::steady_clock::now(); }
  double elapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

class CpuStopwatch {
 public:
  CpuStopwatch() : start_(core::threadCpuMs()) {}
  double elapsedMs() const { return core::threadCpuMs() - start_; }

 private:
  double start_;
};

// Runs fn `warmup` times unmeasured, then `runs` times measured; returns the ms of each run.
std::vector<double> timeRuns(const std::function<void()>& fn, int runs, int warmup = 5);

}  // namespace heed::app
