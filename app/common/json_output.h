#pragma once
// Machine output of the tools: nlohmann::json with members in the order they were set (so a
// report reads like its text table), printed with its numbers rounded to what was measured.
#include <iosfwd>

#include <nlohmann/json.hpp>

namespace heed::app {

using Json = nlohmann::ordered_json;

// Prints `j` and a newline. Every floating-point number is rounded to `significant` digits
// (measurements carry no more; reports stay comparable line by line), whole numbers print as
// integers, and non-finite ones as null. indent < 0: one line.
void printJson(std::ostream& os, const Json& j, int significant = 9, int indent = 2);

// `j` with its numbers rounded as printJson does.
Json roundedNumbers(const Json& j, int significant);

}  // namespace heed::app
