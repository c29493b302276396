#pragma once
// Function term (fuzzylite 6 `Function <formula>`): the formula's value, with `x` the point
// asked about and every other name an input or output variable of the engine (its value in
// the TermContext). Engine::build binds the names to the engine's variables; an unbound name
// (or no context) reads as NaN. No height.
#include <array>
#include <limits>
#include <vector>

#include "core/fuzzy/term/formula.h"
#include "core/fuzzy/term/term_context.h"

namespace heed::core::fuzzy {

struct Function {
  static constexpr const char* kName = "Function";
  static constexpr int kParameters = -1;  // a formula, not numbers
  static constexpr int kX = -1, kUnbound = -2;
  Formula formula;
  // Per formula variable: kX, an input index, inputs + an output index, or kUnbound.
  std::vector<int> bindings;

  double membership(double x, const TermContext* ctx) const {
    std::array<double, Formula::kMaxVariables> v;
    const auto& names = formula.variables();
    for (size_t i = 0; i < names.size(); ++i) {
      const int s = i < bindings.size() ? bindings[i] : (names[i] == "x" ? kX : kUnbound);
      v[i] = std::numeric_limits<double>::quiet_NaN();
      if (s == kX) {
        v[i] = x;
      } else if (s >= 0 && ctx) {
        const size_t k = static_cast<size_t>(s);
        if (k < ctx->inputs.size())
          v[i] = ctx->inputs[k];
        else if (k - ctx->inputs.size() < ctx->outputs.size())
          v[i] = ctx->outputs[k - ctx->inputs.size()];
      }
    }
    return formula.evaluate(std::span<const double>(v.data(), names.size()));
  }
};

}  // namespace heed::core::fuzzy
