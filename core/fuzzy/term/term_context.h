#pragma once
// What the terms that read the engine's variables see while an engine evaluates: the input
// values the rules use (after lock-range) and the output values as they stand (this step's
// for outputs already defuzzified, the previous step's for the rest). Linear and Function
// terms read it; every other term ignores it. A view; the engine owns the values.
#include <span>

namespace heed::core::fuzzy {

struct TermContext {
  std::span<const double> inputs;
  std::span<const double> outputs;
};

}  // namespace heed::core::fuzzy
