#pragma once
// Binary term (fuzzylite 6 `Binary start direction [height]`): height from start towards
// direction (x ≥ start when direction > start, x ≤ start when direction < start), else 0.
#include "core/fuzzy/tolerance.h"

namespace heed::core::fuzzy {

struct Binary {
  static constexpr const char* kName = "Binary";
  static constexpr int kParameters = 2;
  double start = 0, direction = 1, height = 1;

  double membership(double x) const {
    if (direction > start && tol::ge(x, start)) return height;
    if (direction < start && tol::le(x, start)) return height;
    return 0.0;
  }
};

}  // namespace heed::core::fuzzy
