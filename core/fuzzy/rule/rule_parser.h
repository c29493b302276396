#pragma once
// Parses FLL rule text against an engine's variables:
//   if <antecedent> then <output> is [hedges] <term> [and …] [with <weight>]
//   antecedent := proposition | ( antecedent ) | antecedent and antecedent | … or …
//   proposition := <input> is [hedges] <term> | <input> is [hedges] any
// `and` binds tighter than `or`, both group left to right — as fuzzylite 6 evaluates them
// ("a and b or c" is "(a and b) or c", checked against its CLI); parentheses override.
// Stateless; thread-safe.
#include <span>
#include <string>

#include "core/common/result.h"
#include "core/fuzzy/rule/rule.h"
#include "core/fuzzy/variable.h"

namespace heed::core::fuzzy {

// On failure the message names the problem and *error_column (1-based, in `text`) where it is.
Result<Rule> parseRule(const std::string& text, std::span<const InputVariable> inputs,
                       std::span<const OutputVariable> outputs, int* error_column = nullptr);

}  // namespace heed::core::fuzzy
