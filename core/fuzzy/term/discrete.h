#pragma once
// Discrete term (fuzzylite 6 `Discrete x1 y1 x2 y2 … [height]`): straight lines between the
// points (sorted by x), the first y before the first point and the last y after the last.
#include <algorithm>
#include <vector>

#include "core/fuzzy/tolerance.h"

namespace heed::core::fuzzy {

struct Discrete {
  static constexpr const char* kName = "Discrete";
  static constexpr int kParameters = -1;  // pairs
  std::vector<double> xs, ys;
  double height = 1;

  double membership(double x) const {
    if (xs.empty()) return 0.0;
    if (tol::le(x, xs.front())) return height * ys.front();
    if (tol::ge(x, xs.back())) return height * ys.back();
    const size_t u = static_cast<size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin());
    const size_t l = u - 1;
    return height * (ys[l] + (ys[u] - ys[l]) * (x - xs[l]) / (xs[u] - xs[l]));
  }
};

}  // namespace heed::core::fuzzy
