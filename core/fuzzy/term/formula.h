#pragma once
// An arithmetic formula over named variables, as fuzzylite's Function term writes it:
// numbers, variables, + − * / % ^ (power, right-associative), unary − ~ ! +, comparisons
// < <= > >= == != (1 or 0), `and` / `or`, parentheses, and the functions of fuzzylite 6
// (abs fabs acos asin atan ceil cos cosh exp floor log log10 log1p expm1 round sin sinh sqrt
// tan tanh acosh asinh atanh; pow atan2 fmod max min hypot). Parsed once into a postfix
// program; evaluation is pure, allocation-free and thread-safe. Plain copyable value.
#include <span>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace heed::core::fuzzy {

class Formula {
 public:
  static constexpr int kMaxVariables = 32;
  static constexpr int kMaxDepth = 64;

  Formula() = default;
  // Refuses an empty or malformed text, unknown functions, wrong argument counts, and
  // formulas nested deeper than kMaxDepth. error_column (1-based) says where, when not null.
  static Result<Formula> parse(const std::string& text, int* error_column = nullptr);

  const std::string& text() const { return text_; }
  // The variables the formula reads, in order of first use.
  const std::vector<std::string>& variables() const { return variables_; }
  // values[i] is the value of variables()[i].
  double evaluate(std::span<const double> values) const;

  struct Step {
    enum class Kind { Number, Variable, Unary, Binary } kind = Kind::Number;
    double value = 0;
    int index = 0;
    double (*unary)(double) = nullptr;
    double (*binary)(double, double) = nullptr;
  };

 private:
  friend class FormulaParser;
  std::string text_;
  std::vector<std::string> variables_;
  std::vector<Step> program_;
};

}  // namespace heed::core::fuzzy
