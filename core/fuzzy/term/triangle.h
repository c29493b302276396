#pragma once
// Triangle term (fuzzylite 6 `Triangle a b c [height]`): 0 at a, height at b, 0 at c.
// Plain value; membership is pure and thread-safe.
#include <limits>

namespace heed::core::fuzzy {

struct Triangle {
  static constexpr const char* kName = "Triangle";
  static constexpr int kParameters = 3;
  double a = 0, b = 0, c = 0, height = 1;

  double membership(double x) const {
    if (x < a || x > c) return 0.0;
    if (x == b) return height;
    if (x < b) return a == -kInf ? height : height * (x - a) / (b - a);
    return c == kInf ? height : height * (c - x) / (c - b);
  }
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

}  // namespace heed::core::fuzzy
