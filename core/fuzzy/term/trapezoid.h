#pragma once
// Trapezoid term (fuzzylite 6 `Trapezoid a b c d [height]`): rises a→b, flat b→c, falls c→d.
// Plain value; membership is pure and thread-safe.
#include <algorithm>
#include <limits>

namespace heed::core::fuzzy {

struct Trapezoid {
  static constexpr const char* kName = "Trapezoid";
  static constexpr int kParameters = 4;
  double a = 0, b = 0, c = 0, d = 0, height = 1;

  double membership(double x) const {
    if (x < a || x > d) return 0.0;
    if (x < b) return a == -kInf ? height : height * std::min(1.0, (x - a) / (b - a));
    if (x <= c) return height;
    if (x < d) return d == kInf ? height : height * (d - x) / (d - c);
    return d == kInf ? height : 0.0;
  }
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

}  // namespace heed::core::fuzzy
