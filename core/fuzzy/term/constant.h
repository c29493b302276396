#pragma once
// Constant term (fuzzylite 6 `Constant value`): the value everywhere — the consequent of a
// zero-order Takagi-Sugeno rule. No height.
namespace heed::core::fuzzy {

struct Constant {
  static constexpr const char* kName = "Constant";
  static constexpr int kParameters = 1;
  double value = 0;

  double membership(double) const { return value; }
};

}  // namespace heed::core::fuzzy
