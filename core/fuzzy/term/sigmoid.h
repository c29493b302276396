#pragma once
// Sigmoid term (fuzzylite 6 `Sigmoid inflection slope [height]`):
// height / (1 + exp(−slope · (x − inflection))). Plain value; pure and thread-safe.
#include <cmath>

#include "core/fuzzy/tolerance.h"

namespace heed::core::fuzzy {

struct Sigmoid {
  static constexpr const char* kName = "Sigmoid";
  static constexpr int kParameters = 2;
  double inflection = 0, slope = 1, height = 1;

  double membership(double x) const {
    return height * (1.0 / (1.0 + std::exp(-slope * (x - inflection))));
  }
  // Tsukamoto's inverse (fuzzylite 6): the range's end the sigmoid saturates towards at
  // degrees 1 and 0, else inflection − ln(1/w − 1)/slope.
  double tsukamoto(double w, double minimum, double maximum) const {
    if (tol::eq(w, 1.0)) return tol::ge(slope, 0.0) ? maximum : minimum;
    if (tol::eq(w, 0.0)) return tol::ge(slope, 0.0) ? minimum : maximum;
    return inflection + std::log(1.0 / w - 1.0) / -slope;
  }
};

}  // namespace heed::core::fuzzy
