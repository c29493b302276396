#pragma once
// A named linguistic term of a fuzzy variable: one of the supported shapes (fuzzylite 6
// parameter orders, height as optional last parameter). Plain copyable value; membership is
// pure, so a const Term is safe to share between threads.
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "core/common/result.h"
#include "core/fuzzy/term/bell.h"
#include "core/fuzzy/term/gaussian.h"
#include "core/fuzzy/term/ramp.h"
#include "core/fuzzy/term/rectangle.h"
#include "core/fuzzy/term/sigmoid.h"
#include "core/fuzzy/term/trapezoid.h"
#include "core/fuzzy/term/triangle.h"

namespace heed::core::fuzzy {

using TermShape = std::variant<Triangle, Trapezoid, Rectangle, Ramp, Gaussian, Bell, Sigmoid>;

struct Term {
  std::string name;
  TermShape shape;
  int line = 0;  // source line in the FLL it came from (0 = not from a file); not exported

  double membership(double x) const {
    return std::visit([x](const auto& s) { return s.membership(x); }, shape);
  }
  const char* typeName() const;
  // Parameters as FLL writes them: the shape's own, then the height if it is not 1.
  std::vector<double> parameters() const;
  double height() const;
  // True for shapes made of straight segments (exact centroid integration applies).
  bool piecewiseLinear() const;
};

// Names of the supported term types, in FLL spelling.
std::span<const char* const> termTypeNames();

// Builds a term from its FLL type name and parameters (shape's count, or one more for the
// height). Refuses unknown types, wrong counts and non-finite values; does not check ordering
// or the range (see validateTerm).
Result<Term> makeTerm(const std::string& name, const std::string& type,
                      std::span<const double> params);

// Checks that a term is usable in a variable with range [minimum, maximum]: ordered vertices
// (a ≤ b ≤ c ≤ d), positive widths and standard deviations, height in [0, 1]. With
// require_inside_range, every vertex (Triangle, Trapezoid, Rectangle, Ramp) or centre
// (Gaussian, Bell, Sigmoid) must also lie inside the range — the rule for live edits.
Status validateTerm(const Term& term, double minimum, double maximum, bool require_inside_range);

}  // namespace heed::core::fuzzy
