#pragma once
// What the rule-base harnesses (FLL, FIS) do with an engine that built: evaluate it at the
// corners and the middle of its input ranges, where a bad engine would divide by zero or
// index past a table.
#include <vector>

#include "core/fuzzy/engine.h"

namespace heed::fuzz {

inline void evaluateCorners(const core::fuzzy::Engine& engine) {
  core::fuzzy::Workspace ws(engine);
  std::vector<double> in(engine.inputCount()), out(engine.outputCount());
  for (double t : {0.0, 0.5, 1.0}) {
    for (std::size_t i = 0; i < in.size(); ++i) {
      const auto& v = engine.spec().inputs[i];
      in[i] = v.minimum + t * (v.maximum - v.minimum);
    }
    engine.evaluate(in, out, ws);
  }
}

}  // namespace heed::fuzz
