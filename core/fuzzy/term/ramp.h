#pragma once
// Ramp term (fuzzylite 6 `Ramp start end [height]`): 0 at start, height at end; rising when
// start < end, falling when start > end, 0 everywhere when start == end (as fuzzylite).
// Plain value; membership is pure and thread-safe.
namespace heed::core::fuzzy {

struct Ramp {
  static constexpr const char* kName = "Ramp";
  static constexpr int kParameters = 2;
  double start = 0, end = 0, height = 1;

  double membership(double x) const {
    if (start == end) return 0.0;
    if (start < end) {
      if (x <= start) return 0.0;
      if (x >= end) return height;
      return height * (x - start) / (end - start);
    }
    if (x >= start) return 0.0;
    if (x <= end) return height;
    return height * (start - x) / (start - end);
  }
  // Tsukamoto's inverse as fuzzylite 6 takes it: the degree scaled from [0, 1] onto
  // [start, end] (the height is not undone).
  double tsukamoto(double w, double, double) const { return start + w * (end - start); }
};

}  // namespace heed::core::fuzzy
