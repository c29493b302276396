#pragma once
// T-norms (conjunction, implication) and S-norms (disjunction, aggregation): every one
// fuzzylite 6 ships, with its FLL name and its formula. Comparisons with 1 and 0 use
// fuzzylite's tolerance (1e-6), so the boundary cases of the drastic, nilpotent and Hamacher
// norms fall on the same side as in fuzzylite. Pure functions.
#include <optional>
#include <span>
#include <string>

#include "core/fuzzy/tolerance.h"

namespace heed::core::fuzzy {

enum class TNorm {
  Minimum,            // min(a, b)
  AlgebraicProduct,   // a·b
  BoundedDifference,  // max(0, a + b − 1)
  DrasticProduct,     // min(a, b) if max(a, b) = 1, else 0
  EinsteinProduct,    // a·b / (2 − (a + b − a·b))
  HamacherProduct,    // a·b / (a + b − a·b), 0 when a + b = 0
  NilpotentMinimum,   // min(a, b) if a + b > 1, else 0
};
enum class SNorm {
  Maximum,           // max(a, b)
  AlgebraicSum,      // a + b − a·b
  BoundedSum,        // min(1, a + b)
  DrasticSum,        // max(a, b) if min(a, b) = 0, else 1
  EinsteinSum,       // (a + b) / (1 + a·b)
  HamacherSum,       // (a + b − 2a·b) / (1 − a·b), 1 when a·b = 1
  NilpotentMaximum,  // max(a, b) if a + b < 1, else 1
  NormalizedSum,     // (a + b) / max(1, a + b)
  UnboundedSum,      // a + b
};

namespace norm_detail {
using tol::eq;
inline double mn(double a, double b) { return a < b ? a : b; }
inline double mx(double a, double b) { return a > b ? a : b; }
}  // namespace norm_detail

inline double applyRare(TNorm n, double a, double b);
inline double applyRare(SNorm n, double a, double b);

// The two norms of nearly every rule base first (branch-predicted, inlined), the rest after.
inline double apply(TNorm n, double a, double b) {
  if (n == TNorm::Minimum) return a < b ? a : b;
  if (n == TNorm::AlgebraicProduct) return a * b;
  return applyRare(n, a, b);
}
inline double apply(SNorm n, double a, double b) {
  if (n == SNorm::Maximum) return a > b ? a : b;
  if (n == SNorm::AlgebraicSum) return a + b - a * b;
  return applyRare(n, a, b);
}

inline double applyRare(TNorm n, double a, double b) {
  using namespace norm_detail;
  switch (n) {
    case TNorm::Minimum:
      return mn(a, b);
    case TNorm::AlgebraicProduct:
      return a * b;
    case TNorm::BoundedDifference:
      return mx(0.0, a + b - 1.0);
    case TNorm::DrasticProduct:
      return eq(mx(a, b), 1.0) ? mn(a, b) : 0.0;
    case TNorm::EinsteinProduct:
      return (a * b) / (2.0 - (a + b - a * b));
    case TNorm::HamacherProduct:
      return eq(a + b, 0.0) ? 0.0 : (a * b) / (a + b - a * b);
    case TNorm::NilpotentMinimum:
      return (a + b > 1.0 && !eq(a + b, 1.0)) ? mn(a, b) : 0.0;
  }
  return mn(a, b);
}

inline double applyRare(SNorm n, double a, double b) {
  using namespace norm_detail;
  switch (n) {
    case SNorm::Maximum:
      return mx(a, b);
    case SNorm::AlgebraicSum:
      return a + b - a * b;
    case SNorm::BoundedSum:
      return mn(1.0, a + b);
    case SNorm::DrasticSum:
      return eq(mn(a, b), 0.0) ? mx(a, b) : 1.0;
    case SNorm::EinsteinSum:
      return (a + b) / (1.0 + a * b);
    case SNorm::HamacherSum:
      return eq(a * b, 1.0) ? 1.0 : (a + b - 2.0 * a * b) / (1.0 - a * b);
    case SNorm::NilpotentMaximum:
      return (a + b < 1.0 && !eq(a + b, 1.0)) ? mx(a, b) : 1.0;
    case SNorm::NormalizedSum:
      return (a + b) / mx(1.0, a + b);
    case SNorm::UnboundedSum:
      return a + b;
  }
  return mx(a, b);
}

const char* toString(TNorm n);
const char* toString(SNorm n);
std::optional<TNorm> parseTNorm(const std::string& name);
std::optional<SNorm> parseSNorm(const std::string& name);
// Every name, in FLL spelling (for messages and editors).
std::span<const TNorm> allTNorms();
std::span<const SNorm> allSNorms();
// "Minimum, AlgebraicProduct, …" for error messages.
std::string tNormNames();
std::string sNormNames();

}  // namespace heed::core::fuzzy
