#include "core/fuzzy/term/term.h"

#include <cmath>
#include <sstream>
#include <tuple>

#include "core/fuzzy/term/term_layout.h"

namespace heed::core::fuzzy {
namespace {

using layout::Fixed;
using layout::Layout;

template <typename... S>
constexpr std::array<const char*, sizeof...(S)> typeNames(std::variant<S...>*) {
  return {S::kName...};
}
constexpr auto kTypeNames = typeNames(static_cast<TermShape*>(nullptr));

std::string countText(const std::string& name, const char* type, const std::string& expected,
                      size_t got) {
  return "term '" + name + "': " + type + " takes " + expected + ", got " + std::to_string(got);
}

template <typename S>
Result<Term> buildFixed(const std::string& name, std::span<const double> p) {
  using L = Layout<S>;
  const size_t n = L::members.size();
  if (p.size() != n && !(L::has_height && p.size() == n + 1)) {
    const std::string expected =
        std::to_string(n) + (n == 1 ? " parameter" : " parameters") +
        (L::has_height ? " (or " + std::to_string(n + 1) + " with a height)" : std::string());
    return makeError(countText(name, S::kName, expected, p.size()));
  }
  S s;
  for (size_t i = 0; i < n; ++i) s.*L::members[i] = p[i];
  if constexpr (L::has_height) s.height = p.size() == n + 1 ? p[n] : 1.0;
  return Term{name, s, 0};
}

Result<Term> buildDiscrete(const std::string& name, std::span<const double> p) {
  if (p.size() < 2) {
    return makeError(
        countText(name, Discrete::kName, "pairs 'x y' (and an optional height)", p.size()));
  }
  Discrete d;
  const size_t pairs = p.size() / 2;
  for (size_t i = 0; i < pairs; ++i) {
    d.xs.push_back(p[2 * i]);
    d.ys.push_back(p[2 * i + 1]);
  }
  if (p.size() % 2 == 1) d.height = p.back();
  return Term{name, d, 0};
}

template <typename S>
std::vector<double> fixedParameters(const S& s) {
  std::vector<double> out;
  for (auto m : Layout<S>::members) out.push_back(s.*m);
  if constexpr (Layout<S>::has_height) {
    if (s.height != 1.0) out.push_back(s.height);
  }
  return out;
}

}  // namespace

std::span<const char* const> termTypeNames() { return kTypeNames; }

double Term::otherMembership(double x, const TermContext* ctx) const {
  return visitShape(shape, [x, ctx](const auto& s) {
    if constexpr (requires { s.membership(x, ctx); })
      return s.membership(x, ctx);
    else
      return s.membership(x);
  });
}

const char* Term::typeName() const {
  return std::visit([](const auto& s) { return std::decay_t<decltype(s)>::kName; }, shape);
}

double Term::height() const {
  return std::visit(
      [](const auto& s) {
        if constexpr (requires { s.height; })
          return s.height;
        else
          return 1.0;
      },
      shape);
}

bool Term::piecewiseLinear() const {
  return std::holds_alternative<Triangle>(shape) || std::holds_alternative<Trapezoid>(shape) ||
         std::holds_alternative<Rectangle>(shape) || std::holds_alternative<Ramp>(shape) ||
         std::holds_alternative<Discrete>(shape) || std::holds_alternative<Binary>(shape) ||
         std::holds_alternative<Constant>(shape);
}

bool Term::readsEngine() const {
  return std::holds_alternative<Linear>(shape) || std::holds_alternative<Function>(shape);
}

bool Term::monotonic() const {
  return std::visit(
      [](const auto& s) {
        return requires { s.tsukamoto(0.0, 0.0, 1.0); };
      },
      shape);
}

// Per activation of a weighted output: visitShape, not std::visit (see term.h).
double Term::tsukamoto(double w, double minimum, double maximum, const TermContext* ctx) const {
  return visitShape(shape, [&](const auto& s) {
    if constexpr (requires { s.tsukamoto(w, minimum, maximum); })
      return s.tsukamoto(w, minimum, maximum);
    else if constexpr (requires { s.membership(w, ctx); })
      return s.membership(w, ctx);
    else
      return s.membership(w);
  });
}

std::vector<double> Term::parameters() const {
  return std::visit(
      [](const auto& s) -> std::vector<double> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (Fixed<S>) {
          return fixedParameters(s);
        } else if constexpr (std::is_same_v<S, Discrete>) {
          std::vector<double> out;
          for (size_t i = 0; i < s.xs.size(); ++i) out.insert(out.end(), {s.xs[i], s.ys[i]});
          if (s.height != 1.0) out.push_back(s.height);
          return out;
        } else if constexpr (std::is_same_v<S, Linear>) {
          return s.coefficients;
        } else {
          return {};
        }
      },
      shape);
}

std::vector<TermParameter> Term::parameterInfo() const {
  using K = TermParameter::Kind;
  std::vector<TermParameter> out;
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (Fixed<S>) {
          using L = Layout<S>;
          for (size_t i = 0; i < L::members.size(); ++i) {
            const std::string n = L::names[i];
            K k = K::Value;
            if (L::positions & (1u << i))
              k = K::Position;
            else if (n.find("idth") != std::string::npos || n.find("tandard") != std::string::npos)
              k = K::Width;
            else if (n == "slope" || n == "rising" || n == "falling")
              k = K::Slope;
            else if (n == "direction" || n == "inflection")
              k = K::Position;
            out.push_back({n, k});
          }
        } else if constexpr (std::is_same_v<S, Discrete>) {
          for (size_t i = 0; i < s.xs.size(); ++i) {
            out.push_back({"x" + std::to_string(i + 1), K::Position});
            out.push_back({"y" + std::to_string(i + 1), K::Height});
          }
        } else if constexpr (std::is_same_v<S, Linear>) {
          for (size_t i = 0; i < s.coefficients.size(); ++i) {
            out.push_back({"c" + std::to_string(i + 1), K::Value});
          }
        }
      },
      shape);
  if (out.size() < parameters().size()) out.push_back({"height", K::Height});
  return out;
}

std::string Term::parameterText() const {
  if (const auto* f = std::get_if<Function>(&shape)) return f->formula.text();
  std::ostringstream o;
  o.precision(17);
  bool first = true;
  for (double p : parameters()) {
    o << (first ? "" : " ") << p;
    first = false;
  }
  return o.str();
}

Result<Term> makeTerm(const std::string& name, const std::string& type,
                      std::span<const double> params) {
  for (size_t i = 0; i < params.size(); ++i) {
    // fuzzylite allows ±inf for open-ended Triangle/Trapezoid vertices; NaN never.
    if (std::isnan(params[i])) {
      return makeError("term '" + name + "': parameter " + std::to_string(i + 1) + " is NaN");
    }
  }
  if (type == Discrete::kName) return buildDiscrete(name, params);
  if (type == Linear::kName) return Term{name, Linear{{params.begin(), params.end()}}, 0};
  if (type == Function::kName) {
    return makeError("term '" + name + "': a Function takes a formula, not numbers");
  }
  Result<Term> made = makeError("");
  bool known = false;
  auto tryType = [&]<typename S>(S*) {
    if constexpr (Fixed<S>) {
      if (!known && type == S::kName) {
        known = true;
        made = buildFixed<S>(name, params);
      }
    }
  };
  std::apply([&](auto... shapes) { (tryType(shapes), ...); },
             []<typename... S>(std::variant<S...>*) {
               return std::tuple<S*...>{};
             }(static_cast<TermShape*>(nullptr)));
  if (known) return made;
  std::string names;
  for (const char* t : kTypeNames) names += std::string(names.empty() ? "" : ", ") + t;
  return makeError("term '" + name + "': unsupported term type '" + type +
                   "' (supported: " + names + ")");
}

Result<Term> makeFunctionTerm(const std::string& name, const std::string& formula,
                              int* error_column) {
  auto f = Formula::parse(formula, error_column);
  if (!f) return makeError("term '" + name + "': " + f.message());
  Function fn;
  fn.formula = std::move(*f);
  return Term{name, std::move(fn), 0};
}

}  // namespace heed::core::fuzzy
