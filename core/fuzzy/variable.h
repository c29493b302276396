#pragma once
// Input and output variables of a Mamdani engine, as FLL describes them. Plain values.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/fuzzy/defuzzifier/defuzzifier.h"
#include "core/fuzzy/norm/norm.h"
#include "core/fuzzy/term/term.h"

namespace heed::core::fuzzy {

struct InputVariable {
  std::string name, description;
  bool enabled = true;
  double minimum = 0, maximum = 1;
  // fuzzylite semantics: true clamps the input value into [minimum, maximum] before the
  // membership functions see it; false evaluates them at the raw value. Either way a value
  // outside the range is flagged in the trace (in_range = false). NaN: every term's degree
  // is 0 (no evidence), also flagged.
  bool lock_range = false;
  std::vector<Term> terms;
  int line = 0;  // FLL source line (0 = not from a file)
};

struct OutputVariable {
  std::string name, description;
  bool enabled = true;
  double minimum = 0, maximum = 1;
  bool lock_range = false;  // true clamps the crisp value into the range
  std::optional<SNorm> aggregation = SNorm::Maximum;
  Defuzzifier defuzzifier;
  double default_value = std::numeric_limits<double>::quiet_NaN();  // when no rule fires
  bool lock_previous = false;  // no rule fired: keep the last value (state in the Workspace)
  std::vector<Term> terms;
  int line = 0;
};

}  // namespace heed::core::fuzzy
