#pragma once
// T-norms (conjunction, implication) and S-norms (disjunction, aggregation) as fuzzylite 6
// names them. Pure functions.
#include <optional>
#include <string>

namespace heed::core::fuzzy {

enum class TNorm { Minimum, AlgebraicProduct };
enum class SNorm { Maximum, AlgebraicSum };

inline double apply(TNorm n, double a, double b) {
  return n == TNorm::Minimum ? (a < b ? a : b) : a * b;
}
inline double apply(SNorm n, double a, double b) {
  return n == SNorm::Maximum ? (a > b ? a : b) : a + b - a * b;
}

const char* toString(TNorm n);
const char* toString(SNorm n);
std::optional<TNorm> parseTNorm(const std::string& name);
std::optional<SNorm> parseSNorm(const std::string& name);

}  // namespace heed::core::fuzzy
