#include "robot/sim/scenario_expr.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <vector>

namespace heed::robot::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// Bounds on what one value may ask of the parser: parentheses and powers nest at most
// kMaxNesting deep (each level is a few stack frames), and the params it refers to are
// expanded at most kMaxExpansions times in all (a param naming another ten times, eight
// deep, would otherwise be evaluated 10^8 times).
constexpr int kMaxNesting = 64;
constexpr int kMaxExpansions = 10000;

class Parser {
 public:
  Parser(const std::string& s, const std::map<std::string, std::string>& params,
         std::mt19937_64& rng, int depth, int& expansions)
      : s_(s), params_(params), rng_(rng), depth_(depth), expansions_(expansions) {}

  core::Result<double> parse() {
    double v = expr();
    skipSpace();
    if (error_.empty() && pos_ != s_.size()) fail("unexpected '" + s_.substr(pos_, 40) + "'");
    if (!error_.empty()) return core::makeError(error_);
    if (!std::isfinite(v)) return core::makeError("'" + s_ + "' is not a finite number");
    return v;
  }

 private:
  void fail(const std::string& m) {
    if (!error_.empty()) return;
    // A long value is quoted by its start: the message names it, it does not repeat it.
    const std::string shown =
        s_.size() <= 80 ? s_
                        : s_.substr(0, 60) + "... (" + std::to_string(s_.size()) + " characters)";
    error_ = "bad number '" + shown + "': " + m;
  }
  void skipSpace() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skipSpace();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  double expr() {
    double v = term();
    while (error_.empty()) {
      if (eat('+'))
        v += term();
      else if (eat('-'))
        v -= term();
      else
        break;
    }
    return v;
  }
  double term() {
    double v = power();
    while (error_.empty()) {
      if (eat('*'))
        v *= power();
      else if (eat('/')) {
        double d = power();
        if (d == 0) {
          fail("division by zero");
          return 0;
        }
        v /= d;
      } else
        break;
    }
    return v;
  }
  double power() {
    if (nesting_ >= kMaxNesting) {
      fail("nests deeper than " + std::to_string(kMaxNesting) + " levels");
      return 0;
    }
    ++nesting_;
    const double b = unary();
    const double v = eat('^') ? std::pow(b, power()) : b;
    --nesting_;
    return v;
  }
  double unary() {  // a run of signs, read in a loop (no recursion per sign)
    bool negative = false;
    for (;;) {
      if (eat('-'))
        negative = !negative;
      else if (!eat('+'))
        break;
    }
    const double v = primary();
    return negative ? -v : v;
  }
  double primary() {
    skipSpace();
    if (pos_ >= s_.size()) {
      fail("ends too early");
      return 0;
    }
    if (eat('(')) {
      double v = expr();
      if (!eat(')')) fail("missing ')'");
      return v;
    }
    const char c = s_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      double v = 0;
      const char* end = s_.data() + s_.size();
      const auto [ptr, ec] = std::from_chars(s_.data() + pos_, end, v);
      if (ec == std::errc::result_out_of_range) {
        fail("number out of range");
        return 0;
      }
      if (ec != std::errc()) {
        fail("not a number");
        return 0;
      }
      pos_ = static_cast<size_t>(ptr - s_.data());
      return v;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t start = pos_;
      while (pos_ < s_.size() &&
             (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_'))
        ++pos_;
      const std::string id = s_.substr(start, pos_ - start);
      if (eat('(')) return call(id);
      if (id == "pi") return std::numbers::pi;
      auto it = params_.find(id);
      if (it == params_.end()) {
        fail("unknown name '" + id + "' (not a declared param)");
        return 0;
      }
      if (depth_ > 8) {
        fail("params refer to each other too deeply");
        return 0;
      }
      if (++expansions_ > kMaxExpansions) {
        fail("params expand to more than " + std::to_string(kMaxExpansions) + " references");
        return 0;
      }
      Parser inner(it->second, params_, rng_, depth_ + 1, expansions_);
      auto r = inner.parse();
      if (!r) {
        fail("param '" + id + "': " + r.message());
        return 0;
      }
      return *r;
    }
    fail(std::string("unexpected '") + c + "'");
    return 0;
  }
  double call(const std::string& f) {
    std::vector<double> a;
    if (!eat(')')) {
      do {
        a.push_back(expr());
      } while (error_.empty() && eat(','));
      if (!eat(')')) {
        fail("missing ')' after arguments of " + f);
        return 0;
      }
    }
    auto need = [&](size_t n) {
      if (a.size() != n) {
        fail(f + " takes " + std::to_string(n) + " argument(s)");
        return false;
      }
      return true;
    };
    if (f == "sind") return need(1) ? std::sin(a[0] * kDeg) : 0;
    if (f == "cosd") return need(1) ? std::cos(a[0] * kDeg) : 0;
    if (f == "tand") return need(1) ? std::tan(a[0] * kDeg) : 0;
    if (f == "atan2d") return need(2) ? std::atan2(a[0], a[1]) / kDeg : 0;
    if (f == "sqrt") return need(1) ? std::sqrt(a[0]) : 0;
    if (f == "abs") return need(1) ? std::abs(a[0]) : 0;
    if (f == "floor") return need(1) ? std::floor(a[0]) : 0;
    if (f == "mod") {
      if (!need(2)) return 0;
      if (a[1] == 0) {
        fail("mod by zero");
        return 0;
      }
      return a[0] - a[1] * std::floor(a[0] / a[1]);
    }
    if (f == "min") return need(2) ? std::min(a[0], a[1]) : 0;
    if (f == "max") return need(2) ? std::max(a[0], a[1]) : 0;
    if (f == "rand") {
      if (!need(2)) return 0;
      if (!(a[0] <= a[1]) || !std::isfinite(a[1] - a[0])) {
        fail("rand(a, b) needs finite a <= b");
        return 0;
      }
      std::uniform_real_distribution<double> u(a[0], a[1]);
      return u(rng_);
    }
    fail("unknown function '" + f + "'");
    return 0;
  }

  const std::string& s_;
  const std::map<std::string, std::string>& params_;
  std::mt19937_64& rng_;
  int depth_;
  int& expansions_;  // shared by the parsers of one value
  int nesting_ = 0;
  size_t pos_ = 0;
  std::string error_;
};

}  // namespace

core::Result<double> evalExpression(const std::string& text,
                                    const std::map<std::string, std::string>& params,
                                    std::mt19937_64& rng) {
  int expansions = 0;
  Parser p(text, params, rng, 0, expansions);
  return p.parse();
}

}  // namespace heed::robot::sim
