#pragma once
// What one fuzzy evaluation did, for explanation in the console: membership degrees of each
// input, firing strength of each rule, clipped consequents, the aggregated output set
// sampled on a fixed grid, and the crisp value. Plain values.
// Engine::evaluate refills a trace in place (names and rule text assigned into the existing
// strings, vectors resized, never cleared): handing it the same trace again allocates nothing
// once that trace has held one evaluation of the same engine.
#include <string>
#include <vector>

namespace heed::core::fuzzy {

struct TermDegree {
  std::string term;
  double degree = 0;
};

struct InputTrace {
  std::string variable;
  double value = 0;
  bool in_range = true;  // false: value was NaN or outside the range (clamped, flagged)
  double used = 0;       // value the terms saw: clamped into the range when lock-range is on
  std::vector<TermDegree> terms;
};

struct RuleTrace {
  std::string text;   // the rule as written in FLL
  double firing = 0;  // activation degree after weight
};

struct OutputTrace {
  std::string variable;
  double minimum = 0, maximum = 1;  // output range
  double crisp = 0;                 // defuzzified value (NaN → the variable's default)
  std::vector<TermDegree> clipped;  // per term: the highest degree it was activated to
  std::vector<float> aggregated;    // aggregated set sampled uniformly over [minimum, maximum]
};

struct FuzzyTrace {
  std::vector<InputTrace> inputs;
  std::vector<RuleTrace> rules;
  std::vector<OutputTrace> outputs;
};

}  // namespace heed::core::fuzzy
