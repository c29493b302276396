#include "app/common/stopwatch.h"

#include <algorithm>

namespace heed::app {

std::vector<double> timeRuns(const std::function<void()>& fn, int runs, int warmup) {
  for (int i = 0; i < warmup; ++i) fn();
  std::vector<double> ms;
  ms.reserve(static_cast<std::size_t>(std::max(runs, 0)));
  for (int i = 0; i < runs; ++i) {
    Stopwatch sw;
    fn();
    ms.push_back(sw.elapsedMs());
  }
  return ms;
}

}  // namespace heed::app
