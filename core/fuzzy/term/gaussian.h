#pragma once
// Gaussian term (fuzzylite 6 `Gaussian mean standardDeviation [height]`):
// height · exp(−(x − mean)² / (2σ²)). Plain value; membership is pure and thread-safe.
#include <cmath>

namespace heed::core::fuzzy {

struct Gaussian {
  static constexpr const char* kName = "Gaussian";
  static constexpr int kParameters = 2;
  double mean = 0, sigma = 1, height = 1;

  double membership(double x) const {
    const double u = x - mean;
    return height * std::exp(-(u * u) / (2.0 * sigma * sigma));
  }
};

}  // namespace heed::core::fuzzy
