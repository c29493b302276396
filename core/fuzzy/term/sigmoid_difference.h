#pragma once
// Difference of two sigmoids (fuzzylite 6 `SigmoidDifference left rising falling right
// [height]`): height · |s(rising, left) − s(falling, right)|, s(k, c) = 1/(1 + e^(−k(x − c))).
#include <cmath>

namespace heed::core::fuzzy {

struct SigmoidDifference {
  static constexpr const char* kName = "SigmoidDifference";
  static constexpr int kParameters = 4;
  double left = 0, rising = 1, falling = 1, right = 1, height = 1;

  double membership(double x) const {
    const double a = 1.0 / (1.0 + std::exp(-rising * (x - left)));
    const double b = 1.0 / (1.0 + std::exp(-falling * (x - right)));
    return height * std::abs(a - b);
  }
};

}  // namespace heed::core::fuzzy
