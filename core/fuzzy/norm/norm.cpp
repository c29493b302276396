#include "core/fuzzy/norm/norm.h"

#include <array>

namespace heed::core::fuzzy {
namespace {

constexpr std::array kTNorms = {TNorm::Minimum,           TNorm::AlgebraicProduct,
                                TNorm::BoundedDifference, TNorm::DrasticProduct,
                                TNorm::EinsteinProduct,   TNorm::HamacherProduct,
                                TNorm::NilpotentMinimum};
constexpr std::array kSNorms = {SNorm::Maximum,          SNorm::AlgebraicSum,  SNorm::BoundedSum,
                                SNorm::DrasticSum,       SNorm::EinsteinSum,   SNorm::HamacherSum,
                                SNorm::NilpotentMaximum, SNorm::NormalizedSum, SNorm::UnboundedSum};

template <typename N, size_t K>
std::optional<N> parse(const std::array<N, K>& all, const std::string& name) {
  for (N n : all) {
    if (name == toString(n)) return n;
  }
  return std::nullopt;
}

template <typename N, size_t K>
std::string names(const std::array<N, K>& all) {
  std::string s;
  for (N n : all) s += std::string(s.empty() ? "" : ", ") + toString(n);
  return s;
}

}  // namespace

const char* toString(TNorm n) {
  switch (n) {
    case TNorm::Minimum:
      return "Minimum";
    case TNorm::AlgebraicProduct:
      return "AlgebraicProduct";
    case TNorm::BoundedDifference:
      return "BoundedDifference";
    case TNorm::DrasticProduct:
      return "DrasticProduct";
    case TNorm::EinsteinProduct:
      return "EinsteinProduct";
    case TNorm::HamacherProduct:
      return "HamacherProduct";
    case TNorm::NilpotentMinimum:
      return "NilpotentMinimum";
  }
  return "?";
}

const char* toString(SNorm n) {
  switch (n) {
    case SNorm::Maximum:
      return "Maximum";
    case SNorm::AlgebraicSum:
      return "AlgebraicSum";
    case SNorm::BoundedSum:
      return "BoundedSum";
    case SNorm::DrasticSum:
      return "DrasticSum";
    case SNorm::EinsteinSum:
      return "EinsteinSum";
    case SNorm::HamacherSum:
      return "HamacherSum";
    case SNorm::NilpotentMaximum:
      return "NilpotentMaximum";
    case SNorm::NormalizedSum:
      return "NormalizedSum";
    case SNorm::UnboundedSum:
      return "UnboundedSum";
  }
  return "?";
}

std::optional<TNorm> parseTNorm(const std::string& name) { return parse(kTNorms, name); }
std::optional<SNorm> parseSNorm(const std::string& name) { return parse(kSNorms, name); }
std::span<const TNorm> allTNorms() { return kTNorms; }
std::span<const SNorm> allSNorms() { return kSNorms; }
std::string tNormNames() { return names(kTNorms); }
std::string sNormNames() { return names(kSNorms); }

}  // namespace heed::core::fuzzy
