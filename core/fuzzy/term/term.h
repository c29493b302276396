#pragma once
// A named linguistic term of a fuzzy variable: one of the 21 term types of fuzzylite 6 with
// its parameter order (the height, where the type has one, as optional last parameter).
// Plain copyable value; membership is pure, so a const Term is safe to share between threads.
// Linear and Function terms read the engine's variables through a TermContext; the others
// ignore it.
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "core/common/result.h"
#include "core/fuzzy/term/bell.h"
#include "core/fuzzy/term/binary.h"
#include "core/fuzzy/term/concave.h"
#include "core/fuzzy/term/constant.h"
#include "core/fuzzy/term/cosine.h"
#include "core/fuzzy/term/discrete.h"
#include "core/fuzzy/term/function.h"
#include "core/fuzzy/term/gaussian.h"
#include "core/fuzzy/term/gaussian_product.h"
#include "core/fuzzy/term/linear.h"
#include "core/fuzzy/term/pi_shape.h"
#include "core/fuzzy/term/ramp.h"
#include "core/fuzzy/term/rectangle.h"
#include "core/fuzzy/term/sigmoid.h"
#include "core/fuzzy/term/sigmoid_difference.h"
#include "core/fuzzy/term/sigmoid_product.h"
#include "core/fuzzy/term/spike.h"
#include "core/fuzzy/term/sshape.h"
#include "core/fuzzy/term/term_context.h"
#include "core/fuzzy/term/trapezoid.h"
#include "core/fuzzy/term/triangle.h"
#include "core/fuzzy/term/zshape.h"

namespace heed::core::fuzzy {

// Triangle, Trapezoid, Rectangle, Ramp first: Term::membership inlines them by index.
using TermShape =
    std::variant<Triangle, Trapezoid, Rectangle, Ramp, Gaussian, Bell, Sigmoid, ZShape, SShape,
                 PiShape, Concave, Cosine, Spike, Discrete, Binary, GaussianProduct,
                 SigmoidDifference, SigmoidProduct, Constant, Linear, Function>;

// What one parameter of a term is, for editors: its FLL name and the kind of value (which
// decides the range an editor offers: positions along the variable's axis, positive widths,
// signed slopes, heights in [0, 1], free values).
struct TermParameter {
  enum class Kind { Position, Width, Slope, Height, Value };
  std::string name;
  Kind kind = Kind::Position;
};

// std::visit over more than 11 alternatives goes through a table of function pointers in
// libstdc++ (nothing inlines); this switch keeps membership as fast as with 7 types.
template <typename F>
decltype(auto) visitShape(const TermShape& s, F&& f) {
  static_assert(std::variant_size_v<TermShape> == 21, "one case per term type");
#define HEED_SHAPE_CASE(I) \
  case I:                  \
    return f(*std::get_if<I>(&s));
  switch (s.index()) {
    HEED_SHAPE_CASE(0)
    HEED_SHAPE_CASE(1) HEED_SHAPE_CASE(2) HEED_SHAPE_CASE(3) HEED_SHAPE_CASE(4) HEED_SHAPE_CASE(5)
        HEED_SHAPE_CASE(6) HEED_SHAPE_CASE(7) HEED_SHAPE_CASE(8) HEED_SHAPE_CASE(9)
            HEED_SHAPE_CASE(10) HEED_SHAPE_CASE(11) HEED_SHAPE_CASE(12) HEED_SHAPE_CASE(13)
                HEED_SHAPE_CASE(14) HEED_SHAPE_CASE(15) HEED_SHAPE_CASE(16) HEED_SHAPE_CASE(17)
                    HEED_SHAPE_CASE(18) HEED_SHAPE_CASE(19) default
        : return f(*std::get_if<20>(&s));
  }
#undef HEED_SHAPE_CASE
}

struct Term {
  std::string name;
  TermShape shape;
  int line = 0;  // source line in the FLL it came from (0 = not from a file); not exported

  // The four straight-segment shapes of typical rule bases inline at the call site; the
  // others go through one out-of-line switch.
  double membership(double x, const TermContext* ctx = nullptr) const {
    switch (shape.index()) {
      case 0:
        return std::get_if<0>(&shape)->membership(x);
      case 1:
        return std::get_if<1>(&shape)->membership(x);
      case 2:
        return std::get_if<2>(&shape)->membership(x);
      case 3:
        return std::get_if<3>(&shape)->membership(x);
      default:
        return otherMembership(x, ctx);
    }
  }
  double otherMembership(double x, const TermContext* ctx) const;
  // Tsukamoto's z for activation degree w: the inverse of a monotonic term (Ramp, Sigmoid,
  // SShape, ZShape, Concave), the membership at w for every other (fuzzylite 6's rule).
  double tsukamoto(double w, double minimum, double maximum, const TermContext* ctx) const;
  bool monotonic() const;
  const char* typeName() const;
  // Parameters as FLL writes them: the shape's own, then the height if it has one that is
  // not 1. Empty for Function (see parameterText).
  std::vector<double> parameters() const;
  // One entry per parameters() element, in the same order.
  std::vector<TermParameter> parameterInfo() const;
  // The parameters as FLL text: the numbers, or a Function's formula.
  std::string parameterText() const;
  double height() const;  // 1 for the types without a height
  // True for shapes made of straight segments (exact centroid integration applies).
  bool piecewiseLinear() const;
  // Linear and Function: the value depends on the engine's variables.
  bool readsEngine() const;
};

// Names of the supported term types, in FLL spelling.
std::span<const char* const> termTypeNames();

// Builds a term from its FLL type name and numeric parameters (the type's count, or one more
// for the height; pairs for Discrete; any count for Linear). Refuses unknown types, wrong
// counts and NaN; does not check ordering or the range (see validateTerm). A Function is
// made by makeFunctionTerm.
Result<Term> makeTerm(const std::string& name, const std::string& type,
                      std::span<const double> params);
// A Function term from its formula; error_column (1-based, within the formula) on failure.
Result<Term> makeFunctionTerm(const std::string& name, const std::string& formula,
                              int* error_column = nullptr);

// Checks that a term is usable in a variable with range [minimum, maximum]: ordered vertices
// (a ≤ b ≤ c ≤ d, Discrete's x ascending), positive widths and standard deviations, finite
// parameters, height in [0, 1]. With require_inside_range, every position along the axis (a
// vertex, a centre, a start or end) must also lie inside the range — the rule for live edits.
Status validateTerm(const Term& term, double minimum, double maximum, bool require_inside_range);

}  // namespace heed::core::fuzzy
