// validateTerm: what makes a term usable, type by type (see term.h).
#include <cmath>
#include <sstream>

#include "core/fuzzy/term/term.h"
#include "core/fuzzy/term/term_layout.h"

namespace heed::core::fuzzy {
namespace {

using layout::Fixed;
using layout::Layout;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

struct Axis {  // the named positions along the variable's axis, in the order they must keep
  std::vector<double> v;
  std::vector<std::string> names;
  bool ordered = false;     // v[0] ≤ v[1] ≤ … required
  bool open_ended = false;  // ±inf allowed at the ends (Triangle, Trapezoid; files only)
};

// Type-specific requirements beyond finiteness; empty = fine.
template <typename S>
std::string shapeProblem(const S& s) {
  if constexpr (std::is_same_v<S, Gaussian>) {
    if (!(s.sigma > 0)) return "standard deviation must be > 0";
  } else if constexpr (std::is_same_v<S, GaussianProduct>) {
    if (!(s.sigma_a > 0) || !(s.sigma_b > 0)) return "standard deviations must be > 0";
  } else if constexpr (std::is_same_v<S, Bell>) {
    if (s.width == 0) return "width must be non-zero";
  } else if constexpr (std::is_same_v<S, Cosine> || std::is_same_v<S, Spike>) {
    if (!(s.width > 0)) return "width must be > 0";
  } else if constexpr (std::is_same_v<S, Discrete>) {
    if (s.xs.empty()) return "needs at least one point 'x y'";
  }
  return {};
}

template <typename S>
Axis axisOf(const S& s) {
  Axis a;
  if constexpr (Fixed<S>) {
    using L = Layout<S>;
    for (size_t i = 0; i < L::members.size(); ++i) {
      if (L::positions & (1u << i)) {
        a.v.push_back(s.*L::members[i]);
        a.names.push_back(L::names[i]);
      }
    }
    a.ordered = std::is_same_v<S, Triangle> || std::is_same_v<S, Trapezoid> ||
                std::is_same_v<S, Rectangle> || std::is_same_v<S, PiShape> ||
                std::is_same_v<S, ZShape> || std::is_same_v<S, SShape>;
    a.open_ended = std::is_same_v<S, Triangle> || std::is_same_v<S, Trapezoid>;
    if constexpr (std::is_same_v<S, Ramp>) {  // either direction
      a.v = {std::min(s.start, s.end), std::max(s.start, s.end)};
    }
  } else if constexpr (std::is_same_v<S, Discrete>) {
    for (size_t i = 0; i < s.xs.size(); ++i) {
      a.v.push_back(s.xs[i]);
      a.names.push_back("x" + std::to_string(i + 1));
    }
    a.ordered = true;
  }
  return a;
}

// Every parameter that is not a position must be finite (NaN is refused when made).
template <typename S>
std::string nonFinite(const S& s) {
  std::vector<std::pair<std::string, double>> values;
  if constexpr (Fixed<S>) {
    using L = Layout<S>;
    for (size_t i = 0; i < L::members.size(); ++i) {
      if (!(L::positions & (1u << i))) values.emplace_back(L::names[i], s.*L::members[i]);
    }
  } else if constexpr (std::is_same_v<S, Discrete>) {
    for (size_t i = 0; i < s.ys.size(); ++i)
      values.emplace_back("y" + std::to_string(i + 1), s.ys[i]);
  } else if constexpr (std::is_same_v<S, Linear>) {
    for (size_t i = 0; i < s.coefficients.size(); ++i) {
      values.emplace_back("coefficient " + std::to_string(i + 1), s.coefficients[i]);
    }
  }
  for (const auto& [n, v] : values) {
    if (!std::isfinite(v)) return n + " must be finite";
  }
  return {};
}

}  // namespace

Status validateTerm(const Term& term, double minimum, double maximum, bool inside) {
  const std::string who = "term '" + term.name + "' (" + term.typeName() + ")";
  const double h = term.height();
  if (!std::isfinite(h) || h < 0.0 || h > 1.0) {
    return makeError(who + ": height " + num(h) + " must be in [0, 1]");
  }
  std::string problem;
  Axis a;
  std::visit(
      [&](const auto& s) {
        problem = shapeProblem(s);
        if (problem.empty()) problem = nonFinite(s);
        a = axisOf(s);
      },
      term.shape);
  if (!problem.empty()) return makeError(who + ": " + problem);
  for (size_t i = 0; i < a.v.size(); ++i) {
    const bool edge = i == 0 || i + 1 == a.v.size();
    if (!std::isfinite(a.v[i]) && !(a.open_ended && edge && !inside)) {
      return makeError(who + ": " + a.names[i] + " = " + num(a.v[i]) + " is not finite");
    }
    if (a.ordered && i > 0 && a.v[i] < a.v[i - 1]) {
      return makeError(who + ": " + a.names[i] + " = " + num(a.v[i]) + " is less than " +
                       a.names[i - 1] + " = " + num(a.v[i - 1]) + " (need " + a.names[0] +
                       (a.v.size() > 2 ? " ≤ … ≤ " : " ≤ ") + a.names[a.v.size() - 1] + ")");
    }
  }
  if (inside) {
    for (size_t i = 0; i < a.v.size(); ++i) {
      if (a.v[i] < minimum || a.v[i] > maximum) {
        return makeError(who + ": " + a.names[i] + " = " + num(a.v[i]) +
                         " lies outside the range [" + num(minimum) + ", " + num(maximum) + "]");
      }
    }
  }
  return {};
}

}  // namespace heed::core::fuzzy
