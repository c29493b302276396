#include "core/fuzzy/term/formula.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace heed::core::fuzzy {
namespace {

using Unary = double (*)(double);
using Binary = double (*)(double, double);

struct NamedUnary {
  const char* name;
  Unary f;
};
struct NamedBinary {
  const char* name;
  Binary f;
};

const std::array<NamedUnary, 23> kUnary = {{
    {"abs", [](double a) { return std::fabs(a); }},
    {"fabs", [](double a) { return std::fabs(a); }},
    {"acos", [](double a) { return std::acos(a); }},
    {"asin", [](double a) { return std::asin(a); }},
    {"atan", [](double a) { return std::atan(a); }},
    {"ceil", [](double a) { return std::ceil(a); }},
    {"cos", [](double a) { return std::cos(a); }},
    {"cosh", [](double a) { return std::cosh(a); }},
    {"exp", [](double a) { return std::exp(a); }},
    {"floor", [](double a) { return std::floor(a); }},
    {"log", [](double a) { return std::log(a); }},
    {"log10", [](double a) { return std::log10(a); }},
    {"log1p", [](double a) { return std::log1p(a); }},
    {"expm1", [](double a) { return std::expm1(a); }},
    {"round", [](double a) { return std::round(a); }},
    {"sin", [](double a) { return std::sin(a); }},
    {"sinh", [](double a) { return std::sinh(a); }},
    {"sqrt", [](double a) { return std::sqrt(a); }},
    {"tan", [](double a) { return std::tan(a); }},
    {"tanh", [](double a) { return std::tanh(a); }},
    {"acosh", [](double a) { return std::acosh(a); }},
    {"asinh", [](double a) { return std::asinh(a); }},
    {"atanh", [](double a) { return std::atanh(a); }},
}};
const std::array<NamedBinary, 6> kBinary = {{
    {"pow", [](double a, double b) { return std::pow(a, b); }},
    {"atan2", [](double a, double b) { return std::atan2(a, b); }},
    {"fmod", [](double a, double b) { return std::fmod(a, b); }},
    {"max", [](double a, double b) { return std::fmax(a, b); }},
    {"min", [](double a, double b) { return std::fmin(a, b); }},
    {"hypot", [](double a, double b) { return std::hypot(a, b); }},
}};

double neg(double a) { return -a; }
double lnot(double a) { return a == 0.0 ? 1.0 : 0.0; }
double add(double a, double b) { return a + b; }
double sub(double a, double b) { return a - b; }
double mul(double a, double b) { return a * b; }
double divide(double a, double b) { return a / b; }
double mod(double a, double b) { return std::fmod(a, b); }
double power(double a, double b) { return std::pow(a, b); }
double lt(double a, double b) { return a < b ? 1.0 : 0.0; }
double le(double a, double b) { return a <= b ? 1.0 : 0.0; }
double gt(double a, double b) { return a > b ? 1.0 : 0.0; }
double ge(double a, double b) { return a >= b ? 1.0 : 0.0; }
double eq(double a, double b) { return a == b ? 1.0 : 0.0; }
double ne(double a, double b) { return a != b ? 1.0 : 0.0; }
double land(double a, double b) { return (a != 0.0 && b != 0.0) ? 1.0 : 0.0; }
double lor(double a, double b) { return (a != 0.0 || b != 0.0) ? 1.0 : 0.0; }

}  // namespace

// Recursive descent over the text; emits the postfix program and tracks the stack depth.
class FormulaParser {
 public:
  explicit FormulaParser(const std::string& text) : s_(text) { f_.text_ = text; }

  Result<Formula> run(int* column) {
    skip();
    if (i_ >= s_.size()) return fail(column, "the formula is empty");
    if (!expression(0)) return fail(column, error_);
    skip();
    if (i_ < s_.size()) {
      error("unexpected '" + std::string(1, s_[i_]) + "'");
      return fail(column, error_);
    }
    return std::move(f_);
  }

 private:
  Error fail(int* column, const std::string& msg) {
    if (column) *column = static_cast<int>(error_at_ < 0 ? i_ : static_cast<size_t>(error_at_)) + 1;
    return makeError("formula '" + s_ + "': " + msg);
  }
  bool error(const std::string& msg) {
    if (error_.empty()) {
      error_ = msg;
      error_at_ = static_cast<long>(i_);
    }
    return false;
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool word(const char* w) {  // a keyword operator not followed by an identifier character
    skip();
    const size_t n = std::strlen(w);
    if (s_.compare(i_, n, w) != 0) return false;
    if (i_ + n < s_.size() &&
        (std::isalnum(static_cast<unsigned char>(s_[i_ + n])) || s_[i_ + n] == '_'))
      return false;
    i_ += n;
    return true;
  }
  bool symbol(const char* w) {
    skip();
    const size_t n = std::strlen(w);
    if (s_.compare(i_, n, w) != 0) return false;
    i_ += n;
    return true;
  }
  void push(Formula::Step st) {
    if (st.kind == Formula::Step::Kind::Number || st.kind == Formula::Step::Kind::Variable)
      ++depth_;
    else if (st.kind == Formula::Step::Kind::Binary)
      --depth_;
    max_depth_ = std::max(max_depth_, depth_);
    f_.program_.push_back(st);
  }
  void unaryStep(Unary u) { push({Formula::Step::Kind::Unary, 0, 0, u, nullptr}); }
  void binaryStep(Binary b) { push({Formula::Step::Kind::Binary, 0, 0, nullptr, b}); }
  bool deep() {
    if (++nesting_ > Formula::kMaxDepth || max_depth_ > Formula::kMaxDepth) {
      return error("nested deeper than " + std::to_string(Formula::kMaxDepth) + " levels");
    }
    return true;
  }

  // Precedence levels: 0 or, 1 and, 2 comparison, 3 + −, 4 * / %.
  bool expression(int level) {
    if (!deep()) return false;
    bool ok = level == 4 ? unary() : expression(level + 1);
    while (ok) {
      Binary op = nullptr;
      if (level == 0 && word("or"))
        op = lor;
      else if (level == 1 && word("and"))
        op = land;
      else if (level == 2) {
        if (symbol("<="))
          op = le;
        else if (symbol(">="))
          op = ge;
        else if (symbol("=="))
          op = eq;
        else if (symbol("!="))
          op = ne;
        else if (symbol("<"))
          op = lt;
        else if (symbol(">"))
          op = gt;
      } else if (level == 3) {
        if (symbol("+"))
          op = add;
        else if (symbol("-"))
          op = sub;
      } else if (level == 4) {
        if (symbol("*"))
          op = mul;
        else if (symbol("/"))
          op = divide;
        else if (symbol("%"))
          op = mod;
      }
      if (!op) break;
      ok = level == 4 ? unary() : expression(level + 1);
      if (ok) binaryStep(op);
    }
    --nesting_;
    return ok;
  }

  bool unary() {
    if (!deep()) return false;
    bool ok;
    if (symbol("-") || symbol("~")) {
      ok = unary();
      if (ok) unaryStep(neg);
    } else if (symbol("!")) {
      ok = unary();
      if (ok) unaryStep(lnot);
    } else if (symbol("+")) {
      ok = unary();
    } else {
      ok = primary();
      if (ok && symbol("^")) {
        ok = unary();  // right-associative: a^b^c = a^(b^c); -a^b = -(a^b)
        if (ok) binaryStep(power);
      }
    }
    --nesting_;
    return ok;
  }

  bool primary() {
    skip();
    if (i_ >= s_.size()) return error("the formula ends where a value is expected");
    const char c = s_[i_];
    if (c == '(') {
      ++i_;
      if (!expression(0)) return false;
      if (!symbol(")")) return error("missing ')'");
      return true;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return identifier();
    return error("unexpected '" + std::string(1, c) + "'");
  }

  bool number() {
    double v = 0;
    const char* b = s_.data() + i_;
    auto [p, ec] = std::from_chars(b, s_.data() + s_.size(), v);
    if (ec != std::errc()) return error("malformed number");
    i_ += static_cast<size_t>(p - b);
    push({Formula::Step::Kind::Number, v, 0, nullptr, nullptr});
    return true;
  }

  bool identifier() {
    const size_t start = i_;
    while (i_ < s_.size() &&
           (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' || s_[i_] == '.'))
      ++i_;
    const std::string name = s_.substr(start, i_ - start);
    if (symbol("(")) return call(name, start);
    if (name == "nan" || name == "inf") {
      push({Formula::Step::Kind::Number,
            name == "nan" ? std::numeric_limits<double>::quiet_NaN()
                          : std::numeric_limits<double>::infinity(),
            0, nullptr, nullptr});
      return true;
    }
    int index = -1;
    for (size_t k = 0; k < f_.variables_.size(); ++k) {
      if (f_.variables_[k] == name) index = static_cast<int>(k);
    }
    if (index < 0) {
      if (static_cast<int>(f_.variables_.size()) >= Formula::kMaxVariables) {
        return error("more than " + std::to_string(Formula::kMaxVariables) + " variables");
      }
      f_.variables_.push_back(name);
      index = static_cast<int>(f_.variables_.size()) - 1;
    }
    push({Formula::Step::Kind::Variable, 0, index, nullptr, nullptr});
    return true;
  }

  bool call(const std::string& name, size_t start) {
    int args = 0;
    skip();
    if (!symbol(")")) {
      do {
        if (!expression(0)) return false;
        ++args;
      } while (symbol(","));
      if (!symbol(")")) return error("missing ')' after the arguments of '" + name + "'");
    }
    for (const auto& u : kUnary) {
      if (name == u.name) {
        if (args != 1)
          return errorAt(start, "'" + name + "' takes 1 argument, got " + std::to_string(args));
        unaryStep(u.f);
        return true;
      }
    }
    for (const auto& b : kBinary) {
      if (name == b.name) {
        if (args != 2)
          return errorAt(start, "'" + name + "' takes 2 arguments, got " + std::to_string(args));
        binaryStep(b.f);
        return true;
      }
    }
    return errorAt(start, "unknown function '" + name + "'");
  }
  bool errorAt(size_t at, const std::string& msg) {
    i_ = at;
    error_at_ = -1;
    error_.clear();
    return error(msg);
  }

  const std::string& s_;
  size_t i_ = 0;
  Formula f_;
  std::string error_;
  long error_at_ = -1;
  int depth_ = 0, max_depth_ = 0, nesting_ = 0;
};

Result<Formula> Formula::parse(const std::string& text, int* error_column) {
  return FormulaParser(text).run(error_column);
}

double Formula::evaluate(std::span<const double> values) const {
  std::array<double, kMaxDepth + 2> stack;
  int top = 0;
  for (const Step& st : program_) {
    switch (st.kind) {
      case Step::Kind::Number:
        stack[top++] = st.value;
        break;
      case Step::Kind::Variable:
        stack[top++] = static_cast<size_t>(st.index) < values.size()
                           ? values[st.index]
                           : std::numeric_limits<double>::quiet_NaN();
        break;
      case Step::Kind::Unary:
        stack[top - 1] = st.unary(stack[top - 1]);
        break;
      case Step::Kind::Binary:
        stack[top - 2] = st.binary(stack[top - 2], stack[top - 1]);
        --top;
        break;
    }
  }
  return top == 1 ? stack[0] : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace heed::core::fuzzy
