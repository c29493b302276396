#pragma once
// Sigmoid term (fuzzylite 6 `Sigmoid inflection slope [height]`):
// height / (1 + exp(−slope · (x − inflection))). Plain value; pure and thread-safe.
#include <cmath>

namespace heed::core::fuzzy {

struct Sigmoid {
  static constexpr const char* kName = "Sigmoid";
  static constexpr int kParameters = 2;
  double inflection = 0, slope = 1, height = 1;

  double membership(double x) const {
    return height * (1.0 / (1.0 + std::exp(-slope * (x - inflection))));
  }
};

}  // namespace heed::core::fuzzy
