#pragma once
// Numbers as fuzzylite's text formats (FLL, FIS) write them: a whole word, a leading '+'
// allowed, "nan" and "inf" in any case. Pure; thread-safe.
#include <string>

namespace heed::core::fuzzy {

// False if the whole of t is not one number.
bool parseFuzzyNumber(std::string t, double& v);

}  // namespace heed::core::fuzzy
