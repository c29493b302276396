#include "core/fuzzy/norm/norm.h"

namespace heed::core::fuzzy {

const char* toString(TNorm n) { return n == TNorm::Minimum ? "Minimum" : "AlgebraicProduct"; }
const char* toString(SNorm n) { return n == SNorm::Maximum ? "Maximum" : "AlgebraicSum"; }

std::optional<TNorm> parseTNorm(const std::string& name) {
  if (name == "Minimum") return TNorm::Minimum;
  if (name == "AlgebraicProduct") return TNorm::AlgebraicProduct;
  return std::nullopt;
}

std::optional<SNorm> parseSNorm(const std::string& name) {
  if (name == "Maximum") return SNorm::Maximum;
  if (name == "AlgebraicSum") return SNorm::AlgebraicSum;
  return std::nullopt;
}

}  // namespace heed::core::fuzzy
