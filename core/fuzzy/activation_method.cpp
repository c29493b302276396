// ActivationMethod: names, FLL text and parsing (see engine_spec.h).
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/fuzzy/engine_spec.h"

namespace heed::core::fuzzy {
namespace {

using Kind = ActivationMethod::Kind;
using Comparison = ActivationMethod::Comparison;

constexpr Kind kKinds[] = {Kind::General, Kind::Proportional, Kind::Threshold, Kind::First,
                           Kind::Last,    Kind::Highest,      Kind::Lowest};
constexpr Comparison kComparisons[] = {Comparison::Less,           Comparison::LessOrEqual,
                                       Comparison::Equal,          Comparison::NotEqual,
                                       Comparison::GreaterOrEqual, Comparison::Greater};

bool number(const std::string& t, double& v) {
  auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  return ec == std::errc() && p == t.data() + t.size() && std::isfinite(v);
}

std::string text(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

}  // namespace

const char* toString(Kind k) {
  switch (k) {
    case Kind::General:
      return "General";
    case Kind::Proportional:
      return "Proportional";
    case Kind::Threshold:
      return "Threshold";
    case Kind::First:
      return "First";
    case Kind::Last:
      return "Last";
    case Kind::Highest:
      return "Highest";
    case Kind::Lowest:
      return "Lowest";
  }
  return "?";
}

const char* toString(Comparison c) {
  switch (c) {
    case Comparison::Less:
      return "<";
    case Comparison::LessOrEqual:
      return "<=";
    case Comparison::Equal:
      return "==";
    case Comparison::NotEqual:
      return "!=";
    case Comparison::GreaterOrEqual:
      return ">=";
    case Comparison::Greater:
      return ">";
  }
  return "?";
}

std::string toFll(const ActivationMethod& a) {
  std::string s = toString(a.kind);
  switch (a.kind) {
    case Kind::Threshold:
      return s + " " + toString(a.comparison) + " " + text(a.threshold);
    case Kind::First:
    case Kind::Last:
      return s + " " + std::to_string(a.rules) + " " + text(a.threshold);
    case Kind::Highest:
    case Kind::Lowest:
      return s + " " + std::to_string(a.rules);
    default:
      return s;
  }
}

Result<ActivationMethod> parseActivation(const std::string& value) {
  std::istringstream in(value);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  ActivationMethod a;
  if (w.empty() || w[0] == "none") return a;
  bool known = false;
  for (Kind k : kKinds) {
    if (w[0] == toString(k)) {
      a.kind = k;
      known = true;
    }
  }
  if (!known) {
    return makeError("unknown activation '" + w[0] +
                     "' (General, Proportional, Threshold, First, Last, Highest or Lowest)");
  }
  const std::string who = std::string("activation ") + toString(a.kind);
  auto rulesAt = [&](size_t i) -> Status {
    double r = 0;
    if (!number(w[i], r) || r < 1 || r != std::floor(r) || r > 1e6) {
      return makeError(who + ": the number of rules '" + w[i] + "' must be a positive integer");
    }
    a.rules = static_cast<int>(r);
    return {};
  };
  auto thresholdAt = [&](size_t i) -> Status {
    if (!number(w[i], a.threshold))
      return makeError(who + ": the threshold '" + w[i] + "' is not a number");
    return {};
  };
  switch (a.kind) {
    case Kind::General:
    case Kind::Proportional:
      if (w.size() > 1) return makeError(who + " takes no parameters");
      return a;
    case Kind::Threshold: {
      if (w.size() != 1 && w.size() != 3) {
        return makeError(who + " takes a comparison and a threshold ('>= 0.5')");
      }
      if (w.size() == 1) return a;
      bool ok = false;
      for (Comparison c : kComparisons) {
        if (w[1] == toString(c)) {
          a.comparison = c;
          ok = true;
        }
      }
      if (!ok) return makeError(who + ": unknown comparison '" + w[1] + "' (<, <=, ==, !=, >=, >)");
      if (auto s = thresholdAt(2); !s) return s.error();
      return a;
    }
    case Kind::First:
    case Kind::Last:
      if (w.size() > 3) return makeError(who + " takes a number of rules and a threshold");
      if (w.size() > 1) {
        if (auto s = rulesAt(1); !s) return s.error();
      }
      if (w.size() > 2) {
        if (auto s = thresholdAt(2); !s) return s.error();
      }
      return a;
    case Kind::Highest:
    case Kind::Lowest:
      if (w.size() > 2) return makeError(who + " takes a number of rules");
      if (w.size() > 1) {
        if (auto s = rulesAt(1); !s) return s.error();
      }
      return a;
  }
  return a;
}

}  // namespace heed::core::fuzzy
