#pragma once
// Linear term (fuzzylite 6 `Linear c1 … cn [k]`): c1·input1 + … + cn·inputn (+ k), over the
// engine's input values — the consequent of a first-order Takagi-Sugeno rule. Extra
// coefficients beyond the inputs and k are ignored, missing ones count as 0, as in
// fuzzylite. No height. Without a context (an editor drawing it) the value is NaN.
#include <cmath>
#include <limits>
#include <vector>

#include "core/fuzzy/term/term_context.h"

namespace heed::core::fuzzy {

struct Linear {
  static constexpr const char* kName = "Linear";
  static constexpr int kParameters = -1;  // one per input, then an optional constant
  std::vector<double> coefficients;

  double membership(double, const TermContext* ctx) const {
    if (!ctx) return std::numeric_limits<double>::quiet_NaN();
    const size_t n = ctx->inputs.size();
    double r = 0.0;
    for (size_t i = 0; i < n && i < coefficients.size(); ++i) r += coefficients[i] * ctx->inputs[i];
    if (coefficients.size() > n) r += coefficients.back();
    return r;
  }
};

}  // namespace heed::core::fuzzy
