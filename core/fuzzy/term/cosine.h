#pragma once
// Cosine term (fuzzylite 6 `Cosine center width [height]`): ½(1 + cos(2π(x − center)/width))
// on [center − width/2, center + width/2], else 0.
#include <cmath>
#include <numbers>

#include "core/fuzzy/tolerance.h"

namespace heed::core::fuzzy {

struct Cosine {
  static constexpr const char* kName = "Cosine";
  static constexpr int kParameters = 2;
  double center = 0, width = 1, height = 1;

  double membership(double x) const {
    if (tol::lt(x, center - 0.5 * width) || tol::gt(x, center + 0.5 * width)) return 0.0;
    return height * (0.5 * (1.0 + std::cos(2.0 / width * std::numbers::pi * (x - center))));
  }
};

}  // namespace heed::core::fuzzy
