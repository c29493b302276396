#pragma once
// The rules of a .fis file: one line of its [Rules] section,
//   i1 i2 …, o1 o2 … (weight) : connector
// as FLL rule text, as fuzzylite 6's FisImporter translates it. A code is the MF number of
// its variable (0 = the variable is not used), negative = not, and its fraction a hedge:
// .01 seldom, .05 somewhat, .2 very, .3 extremely, .4 very very, .99 any (0.99 alone =
// "is any"). Connector 1 = and, 2 = or. The weight is the last word before ':', parentheses
// dropped, rounded to 3 decimals as fuzzylite writes it into its rule text.
//
// A rule whose input codes are all 0 has no premise. fuzzylite's FIS export writes a chained
// rule (premises on output variables, which FIS cannot express) so, and its import drops it;
// heed skips it too, with a warning. Internal to the FIS importer.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/fuzzy/engine_spec.h"
#include "core/fuzzy/fis/fis_line.h"

namespace heed::core::fuzzy::fis {

// A variable as the rules refer to it.
struct RuleVariable {
  std::string name;   // its FLL name
  std::string label;  // "[Input2] 'food'", for messages
  // Per MF line, in order: the name of its term; nullopt if that MF failed (already reported).
  std::vector<std::optional<std::string>> mfs;
};

struct RuleLine {
  std::optional<std::string> text;   // the FLL rule; nullopt when the line gives none
  std::vector<Diagnostic> problems;  // what the line gets wrong
  std::vector<Diagnostic> warnings;  // why a well-formed line gives no rule
};

RuleLine translateRule(const Line& l, std::span<const RuleVariable> inputs,
                       std::span<const RuleVariable> outputs);

}  // namespace heed::core::fuzzy::fis
