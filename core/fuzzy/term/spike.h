#pragma once
// Spike term (fuzzylite 6 `Spike center width [height]`): height · exp(−|10/width · (x − center)|).
#include <cmath>

namespace heed::core::fuzzy {

struct Spike {
  static constexpr const char* kName = "Spike";
  static constexpr int kParameters = 2;
  double center = 0, width = 1, height = 1;

  double membership(double x) const {
    return height * std::exp(-std::abs(10.0 / width * (x - center)));
  }
};

}  // namespace heed::core::fuzzy
