#pragma once
// How each term type lays out its parameters in FLL: the members in order, their names,
// whether a height follows, and which members are positions along the variable's axis (those
// a live edit must keep inside the range). Used by term.cpp and term_validation.cpp only.
#include <array>

#include "core/fuzzy/term/term.h"

namespace heed::core::fuzzy::layout {

template <typename S>
struct Layout;  // only the fixed-count types have one; Discrete, Linear, Function are special

#define HEED_TERM_LAYOUT(S, HEIGHT, POSITIONS, NAMES, ...)                  \
  template <>                                                               \
  struct Layout<S> {                                                        \
    static constexpr std::array members = {__VA_ARGS__};                    \
    static constexpr bool has_height = HEIGHT;                              \
    static constexpr unsigned positions = POSITIONS; /* bit i: member i */  \
    static constexpr std::array<const char*, members.size()> names = NAMES; \
  };
#define HEED_NAMES(...) \
  { __VA_ARGS__ }

HEED_TERM_LAYOUT(Triangle, true, 0b111, HEED_NAMES("a", "b", "c"), &Triangle::a, &Triangle::b,
                 &Triangle::c)
HEED_TERM_LAYOUT(Trapezoid, true, 0b1111, HEED_NAMES("a", "b", "c", "d"), &Trapezoid::a,
                 &Trapezoid::b, &Trapezoid::c, &Trapezoid::d)
HEED_TERM_LAYOUT(Rectangle, true, 0b11, HEED_NAMES("start", "end"), &Rectangle::start,
                 &Rectangle::end)
HEED_TERM_LAYOUT(Ramp, true, 0b11, HEED_NAMES("start", "end"), &Ramp::start, &Ramp::end)
HEED_TERM_LAYOUT(Gaussian, true, 0b1, HEED_NAMES("mean", "standard deviation"), &Gaussian::mean,
                 &Gaussian::sigma)
HEED_TERM_LAYOUT(Bell, true, 0b1, HEED_NAMES("center", "width", "slope"), &Bell::center,
                 &Bell::width, &Bell::slope)
HEED_TERM_LAYOUT(Sigmoid, true, 0b1, HEED_NAMES("inflection", "slope"), &Sigmoid::inflection,
                 &Sigmoid::slope)
HEED_TERM_LAYOUT(ZShape, true, 0b11, HEED_NAMES("start", "end"), &ZShape::start, &ZShape::end)
HEED_TERM_LAYOUT(SShape, true, 0b11, HEED_NAMES("start", "end"), &SShape::start, &SShape::end)
HEED_TERM_LAYOUT(PiShape, true, 0b1111,
                 HEED_NAMES("bottomLeft", "topLeft", "topRight", "bottomRight"),
                 &PiShape::bottom_left, &PiShape::top_left, &PiShape::top_right,
                 &PiShape::bottom_right)
HEED_TERM_LAYOUT(Concave, true, 0b10, HEED_NAMES("inflection", "end"), &Concave::inflection,
                 &Concave::end)
HEED_TERM_LAYOUT(Cosine, true, 0b1, HEED_NAMES("center", "width"), &Cosine::center, &Cosine::width)
HEED_TERM_LAYOUT(Spike, true, 0b1, HEED_NAMES("center", "width"), &Spike::center, &Spike::width)
HEED_TERM_LAYOUT(Binary, true, 0b1, HEED_NAMES("start", "direction"), &Binary::start,
                 &Binary::direction)
HEED_TERM_LAYOUT(GaussianProduct, true, 0b101,
                 HEED_NAMES("meanA", "standardDeviationA", "meanB", "standardDeviationB"),
                 &GaussianProduct::mean_a, &GaussianProduct::sigma_a, &GaussianProduct::mean_b,
                 &GaussianProduct::sigma_b)
HEED_TERM_LAYOUT(SigmoidDifference, true, 0b1001, HEED_NAMES("left", "rising", "falling", "right"),
                 &SigmoidDifference::left, &SigmoidDifference::rising, &SigmoidDifference::falling,
                 &SigmoidDifference::right)
HEED_TERM_LAYOUT(SigmoidProduct, true, 0b1001, HEED_NAMES("left", "rising", "falling", "right"),
                 &SigmoidProduct::left, &SigmoidProduct::rising, &SigmoidProduct::falling,
                 &SigmoidProduct::right)
HEED_TERM_LAYOUT(Constant, false, 0b0, HEED_NAMES("value"), &Constant::value)

#undef HEED_NAMES
#undef HEED_TERM_LAYOUT

template <typename S>
concept Fixed = requires {
  Layout<S>::members;
};

}  // namespace heed::core::fuzzy::layout
