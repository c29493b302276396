#pragma once
// Z-shaped term (fuzzylite 6 `ZShape start end [height]`): height up to start, a falling
// spline through ½ at the midpoint, 0 from end. Monotonic, so Tsukamoto can invert it.
#include <cmath>

#include "core/fuzzy/tolerance.h"

namespace heed::core::fuzzy {

struct ZShape {
  static constexpr const char* kName = "ZShape";
  static constexpr int kParameters = 2;
  double start = 0, end = 1, height = 1;

  double membership(double x) const {
    const double d = end - start;
    if (tol::le(x, start)) return height;
    if (tol::le(x, 0.5 * (start + end)))
      return height * (1.0 - 2.0 * ((x - start) / d) * ((x - start) / d));
    if (tol::lt(x, end)) return height * (2.0 * ((x - end) / d) * ((x - end) / d));
    return 0.0;
  }
  // fuzzylite 6's inverse: of the two candidate branches, the one whose membership is closer.
  double tsukamoto(double w, double, double) const {
    const double d = end - start;
    const double a = start + std::sqrt(-0.5 * (w - 1.0) * d * d);
    const double b = end + std::sqrt(0.5 * w * d * d);
    return std::abs(w - membership(a)) < std::abs(w - membership(b)) ? a : b;
  }
};

}  // namespace heed::core::fuzzy
