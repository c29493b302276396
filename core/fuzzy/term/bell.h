#pragma once
// Generalised bell term (fuzzylite 6 `Bell center width slope [height]`):
// height / (1 + |(x − center) / width|^(2·slope)). Plain value; pure and thread-safe.
#include <cmath>

namespace heed::core::fuzzy {

struct Bell {
  static constexpr const char* kName = "Bell";
  static constexpr int kParameters = 3;
  double center = 0, width = 1, slope = 1, height = 1;

  double membership(double x) const {
    return height * (1.0 / (1.0 + std::pow(std::abs((x - center) / width), 2.0 * slope)));
  }
};

}  // namespace heed::core::fuzzy
