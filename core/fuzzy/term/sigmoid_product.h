#pragma once
// Product of two sigmoids (fuzzylite 6 `SigmoidProduct left rising falling right [height]`):
// height / ((1 + e^(−rising(x − left))) · (1 + e^(−falling(x − right)))).
#include <cmath>

namespace heed::core::fuzzy {

struct SigmoidProduct {
  static constexpr const char* kName = "SigmoidProduct";
  static constexpr int kParameters = 4;
  double left = 0, rising = 1, falling = -1, right = 1, height = 1;

  double membership(double x) const {
    const double a = 1.0 + std::exp(-rising * (x - left));
    const double b = 1.0 + std::exp(-falling * (x - right));
    return height / (a * b);
  }
};

}  // namespace heed::core::fuzzy
