#pragma once
// Concave term (fuzzylite 6 `Concave inflection end [height]`): rises towards height at end
// when inflection ≤ end, (end − i)/(2·end − i − x) below it; mirrored when inflection > end.
// Monotonic, so Tsukamoto can invert it.
#include "core/fuzzy/tolerance.h"

namespace heed::core::fuzzy {

struct Concave {
  static constexpr const char* kName = "Concave";
  static constexpr int kParameters = 2;
  double inflection = 0, end = 1, height = 1;

  double membership(double x) const {
    if (tol::le(inflection, end)) {
      if (tol::lt(x, end)) return height * (end - inflection) / (2.0 * end - inflection - x);
    } else if (tol::gt(x, end)) {
      return height * (inflection - end) / (inflection - 2.0 * end + x);
    }
    return height;
  }
  // fuzzylite 6's formula, membership of the degree included.
  double tsukamoto(double w, double, double) const {
    return (inflection - end) / membership(w) + 2.0 * end - inflection;
  }
};

}  // namespace heed::core::fuzzy
