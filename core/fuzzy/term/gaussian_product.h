#pragma once
// Gaussian product term (fuzzylite 6 `GaussianProduct meanA sdA meanB sdB [height]`): a left
// Gaussian flank below meanA, a right one above meanB, 1 between.
#include <cmath>

namespace heed::core::fuzzy {

struct GaussianProduct {
  static constexpr const char* kName = "GaussianProduct";
  static constexpr int kParameters = 4;
  double mean_a = 0, sigma_a = 1, mean_b = 0, sigma_b = 1, height = 1;

  double membership(double x) const {
    double a = 1.0, b = 1.0;
    if (x < mean_a) a = std::exp(-(x - mean_a) * (x - mean_a) / (2.0 * sigma_a * sigma_a));
    if (x > mean_b) b = std::exp(-(x - mean_b) * (x - mean_b) / (2.0 * sigma_b * sigma_b));
    return height * a * b;
  }
};

}  // namespace heed::core::fuzzy
