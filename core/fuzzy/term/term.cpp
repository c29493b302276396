#include "core/fuzzy/term/term.h"

#include <array>
#include <cmath>
#include <sstream>

namespace heed::core::fuzzy {
namespace {

constexpr std::array<const char*, 7> kTypeNames = {Triangle::kName, Trapezoid::kName,
                                                   Rectangle::kName, Ramp::kName,
                                                   Gaussian::kName, Bell::kName,
                                                   Sigmoid::kName};

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

template <typename Shape>
Result<Term> build(const std::string& name, std::span<const double> p) {
  const size_t n = Shape::kParameters;
  if (p.size() != n && p.size() != n + 1) {
    return makeError("term '" + name + "': " + Shape::kName + " takes " + std::to_string(n) +
                     " parameters (or " + std::to_string(n + 1) + " with a height), got " +
                     std::to_string(p.size()));
  }
  for (size_t i = 0; i < p.size(); ++i) {
    // fuzzylite allows ±inf for open-ended Triangle/Trapezoid vertices; NaN never.
    if (std::isnan(p[i])) {
      return makeError("term '" + name + "': parameter " + std::to_string(i + 1) + " is NaN");
    }
  }
  Shape s;
  const double h = p.size() == n + 1 ? p[n] : 1.0;
  if constexpr (std::is_same_v<Shape, Triangle>) s = {p[0], p[1], p[2], h};
  if constexpr (std::is_same_v<Shape, Trapezoid>) s = {p[0], p[1], p[2], p[3], h};
  if constexpr (std::is_same_v<Shape, Rectangle>) s = {p[0], p[1], h};
  if constexpr (std::is_same_v<Shape, Ramp>) s = {p[0], p[1], h};
  if constexpr (std::is_same_v<Shape, Gaussian>) s = {p[0], p[1], h};
  if constexpr (std::is_same_v<Shape, Bell>) s = {p[0], p[1], p[2], h};
  if constexpr (std::is_same_v<Shape, Sigmoid>) s = {p[0], p[1], h};
  return Term{name, s, 0};
}

}  // namespace

std::span<const char* const> termTypeNames() { return kTypeNames; }

const char* Term::typeName() const {
  return std::visit([](const auto& s) { return std::decay_t<decltype(s)>::kName; }, shape);
}

double Term::height() const {
  return std::visit([](const auto& s) { return s.height; }, shape);
}

bool Term::piecewiseLinear() const {
  return std::holds_alternative<Triangle>(shape) || std::holds_alternative<Trapezoid>(shape) ||
         std::holds_alternative<Rectangle>(shape) || std::holds_alternative<Ramp>(shape);
}

std::vector<double> Term::parameters() const {
  std::vector<double> p = std::visit(
      [](const auto& s) -> std::vector<double> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Triangle>) return {s.a, s.b, s.c};
        if constexpr (std::is_same_v<S, Trapezoid>) return {s.a, s.b, s.c, s.d};
        if constexpr (std::is_same_v<S, Rectangle>) return {s.start, s.end};
        if constexpr (std::is_same_v<S, Ramp>) return {s.start, s.end};
        if constexpr (std::is_same_v<S, Gaussian>) return {s.mean, s.sigma};
        if constexpr (std::is_same_v<S, Bell>) return {s.center, s.width, s.slope};
        if constexpr (std::is_same_v<S, Sigmoid>) return {s.inflection, s.slope};
      },
      shape);
  if (height() != 1.0) p.push_back(height());
  return p;
}

Result<Term> makeTerm(const std::string& name, const std::string& type,
                      std::span<const double> params) {
  if (type == Triangle::kName) return build<Triangle>(name, params);
  if (type == Trapezoid::kName) return build<Trapezoid>(name, params);
  if (type == Rectangle::kName) return build<Rectangle>(name, params);
  if (type == Ramp::kName) return build<Ramp>(name, params);
  if (type == Gaussian::kName) return build<Gaussian>(name, params);
  if (type == Bell::kName) return build<Bell>(name, params);
  if (type == Sigmoid::kName) return build<Sigmoid>(name, params);
  std::string known;
  for (const char* t : kTypeNames) known += std::string(known.empty() ? "" : ", ") + t;
  return makeError("term '" + name + "': unsupported term type '" + type + "' (supported: " +
                   known + ")");
}

Status validateTerm(const Term& term, double minimum, double maximum, bool inside) {
  const std::string who = "term '" + term.name + "' (" + term.typeName() + ")";
  const double h = term.height();
  if (!std::isfinite(h) || h < 0.0 || h > 1.0) {
    return makeError(who + ": height " + num(h) + " must be in [0, 1]");
  }
  std::vector<double> v;  // vertices that must be ordered and (for edits) inside the range
  std::vector<const char*> names;
  std::string problem;
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Triangle>) {
          v = {s.a, s.b, s.c};
          names = {"a", "b", "c"};
        } else if constexpr (std::is_same_v<S, Trapezoid>) {
          v = {s.a, s.b, s.c, s.d};
          names = {"a", "b", "c", "d"};
        } else if constexpr (std::is_same_v<S, Rectangle>) {
          v = {s.start, s.end};
          names = {"start", "end"};
        } else if constexpr (std::is_same_v<S, Ramp>) {
          v = {std::min(s.start, s.end), std::max(s.start, s.end)};  // either direction
          names = {"start", "end"};
          if (!std::isfinite(s.start) || !std::isfinite(s.end)) problem = "start and end must be finite";
        } else if constexpr (std::is_same_v<S, Gaussian>) {
          v = {s.mean};
          names = {"mean"};
          if (!(std::isfinite(s.sigma) && s.sigma > 0)) problem = "standard deviation must be > 0";
        } else if constexpr (std::is_same_v<S, Bell>) {
          v = {s.center};
          names = {"center"};
          if (!(std::isfinite(s.width) && s.width != 0)) problem = "width must be non-zero";
          if (!std::isfinite(s.slope)) problem = "slope must be finite";
        } else if constexpr (std::is_same_v<S, Sigmoid>) {
          v = {s.inflection};
          names = {"inflection"};
          if (!std::isfinite(s.slope)) problem = "slope must be finite";
        }
      },
      term.shape);
  if (!problem.empty()) return makeError(who + ": " + problem);
  const bool open_ended = std::holds_alternative<Triangle>(term.shape) ||
                          std::holds_alternative<Trapezoid>(term.shape);
  for (size_t i = 0; i < v.size(); ++i) {
    const bool edge = i == 0 || i + 1 == v.size();
    if (!std::isfinite(v[i]) && !(open_ended && edge && !inside)) {
      return makeError(who + ": " + names[i] + " = " + num(v[i]) + " is not finite");
    }
    if (i > 0 && v[i] < v[i - 1]) {
      return makeError(who + ": " + names[i] + " = " + num(v[i]) + " is less than " +
                       names[i - 1] + " = " + num(v[i - 1]) + " (need " + names[0] +
                       (v.size() > 2 ? " ≤ … ≤ " : " ≤ ") + names[v.size() - 1] + ")");
    }
  }
  if (std::holds_alternative<Rectangle>(term.shape) && v[0] > v[1]) {
    return makeError(who + ": start is greater than end");
  }
  if (inside) {
    for (size_t i = 0; i < v.size(); ++i) {
      if (v[i] < minimum || v[i] > maximum) {
        return makeError(who + ": " + names[i] + " = " + num(v[i]) + " lies outside the range [" +
                         num(minimum) + ", " + num(maximum) + "]");
      }
    }
  }
  return {};
}

}  // namespace heed::core::fuzzy
