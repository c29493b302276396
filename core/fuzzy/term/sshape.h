#pragma once
// S-shaped term (fuzzylite 6 `SShape start end [height]`): 0 up to start, a rising spline
// through ½ at the midpoint, height from end. Monotonic, so Tsukamoto can invert it.
#include <cmath>

#include "core/fuzzy/tolerance.h"

namespace heed::core::fuzzy {

struct SShape {
  static constexpr const char* kName = "SShape";
  static constexpr int kParameters = 2;
  double start = 0, end = 1, height = 1;

  double membership(double x) const {
    const double d = end - start;
    if (tol::le(x, start)) return 0.0;
    if (tol::le(x, 0.5 * (start + end)))
      return height * (2.0 * ((x - start) / d) * ((x - start) / d));
    if (tol::lt(x, end)) return height * (1.0 - 2.0 * ((x - end) / d) * ((x - end) / d));
    return height;
  }
  // fuzzylite 6's inverse: of the two candidate branches, the one whose membership is closer.
  double tsukamoto(double w, double, double) const {
    const double d = end - start;
    const double a = start + std::sqrt(0.5 * w * d * d);
    const double b = end + std::sqrt(-0.5 * (w - 1.0) * d * d);
    return std::abs(w - membership(a)) < std::abs(w - membership(b)) ? a : b;
  }
};

}  // namespace heed::core::fuzzy
