#pragma once
// Parses FLL rule text against an engine's variables:
//   if <antecedent> then <output> is [hedges] <term> [and …] [with <weight>]
//   antecedent := proposition | ( antecedent ) | antecedent and|or antecedent
//   proposition := <input> is [hedges] <term> | <input> is [hedges] any
// `and` and `or` have equal precedence and group left to right, as in fuzzylite 6
// ("a or b and c" is "(a or b) and c"); use parentheses to say otherwise.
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
