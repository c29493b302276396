#pragma once
// The draggable vertices of a piecewise-linear fuzzy term (Triangle, Trapezoid, Rectangle,
// Ramp, Discrete) and how moving one changes the term's parameters: a vertex stays between its
// neighbours (a ≤ b ≤ c ≤ d; a Ramp keeps its direction) and inside the variable's range, as
// the robot's live-edit rule requires. Pure functions; any thread.
#include <vector>

#include "core/fuzzy/term/term.h"

namespace heed::widgets {

struct TermVertex {
  double x = 0;       // position on the variable's axis
  double degree = 0;  // membership there (0 or the term's height)
  int parameter = 0;  // index into Term::parameters()
};

// Empty for the other shapes (edited by their parameters).
std::vector<TermVertex> termVertices(const core::fuzzy::Term& term);

// The term's parameters after moving vertex `vertex` to `x`, clamped to its neighbours and to
// [minimum, maximum]. Unchanged parameters for an unknown vertex.
std::vector<double> moveVertex(const core::fuzzy::Term& term, int vertex, double x, double minimum,
                               double maximum);

// The term with other parameters (same type); the term itself if they do not make one.
core::fuzzy::Term withParameters(const core::fuzzy::Term& term, const std::vector<double>& params);

}  // namespace heed::widgets
