#pragma once
// Rectangle term (fuzzylite 6 `Rectangle start end [height]`): height on [start, end], else 0.
// Plain value; membership is pure and thread-safe.
namespace heed::core::fuzzy {

struct Rectangle {
  static constexpr const char* kName = "Rectangle";
  static constexpr int kParameters = 2;
  double start = 0, end = 0, height = 1;

  double membership(double x) const { return (x >= start && x <= end) ? height : 0.0; }
};

}  // namespace heed::core::fuzzy
