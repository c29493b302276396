#include "core/fuzzy/rule/rule_parser.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <vector>

namespace heed::core::fuzzy {
namespace {

struct Token {
  std::string text;
  int column = 1;  // 1-based
};

std::vector<Token> tokenize(const std::string& s) {
  std::vector<Token> out;
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (std::isspace(c)) {
      ++i;
    } else if (c == '(' || c == ')') {
      out.push_back({std::string(1, s[i]), static_cast<int>(i) + 1});
      ++i;
    } else {
      const size_t start = i;
      while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i])) && s[i] != '(' &&
             s[i] != ')') {
        ++i;
      }
      out.push_back({s.substr(start, i - start), static_cast<int>(start) + 1});
    }
  }
  return out;
}

class Parser {
 public:
  Parser(const std::string& text, std::span<const InputVariable> in,
         std::span<const OutputVariable> out)
      : tokens_(tokenize(text)),
        end_column_(static_cast<int>(text.size()) + 1),
        in_(in),
        out_(out) {}

  Result<Rule> parse() {
    Rule rule;
    if (!accept("if")) return fail("a rule starts with 'if'");
    auto root = antecedent(rule);
    if (!root) return root.error();
    rule.root = *root;
    if (!accept("then")) {
      return fail(atEnd() ? "the rule ends before 'then'"
                          : "expected 'and', 'or' or 'then', found '" + peek().text + "'");
    }
    while (true) {
      Consequent c;
      if (auto s = consequent(c); !s) return s.error();
      rule.consequents.push_back(std::move(c));
      if (accept("and")) continue;
      break;
    }
    if (accept("with")) {
      if (atEnd()) return fail("expected a weight after 'with'");
      const Token& t = next();
      double w = 0;
      auto [p, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), w);
      if (ec != std::errc() || p != t.text.data() + t.text.size() || !std::isfinite(w) || w < 0 ||
          w > 1) {
        return failAt(t.column, "the weight '" + t.text + "' must be a number in [0, 1]");
      }
      rule.weight = w;
    }
    if (!atEnd()) return fail("unexpected '" + peek().text + "' after the rule's conclusion");
    return rule;
  }

  int errorColumn() const { return error_column_; }

 private:
  // antecedent := conjunction (or conjunction)*; conjunction := primary (and primary)*
  Result<int> antecedent(Rule& rule) { return binary(rule, "or"); }

  Result<int> binary(Rule& rule, const char* op) {
    const bool is_and = std::string(op) == "and";
    auto left = is_and ? primary(rule) : binary(rule, "and");
    if (!left) return left;
    int node = *left;
    while (!atEnd() && peek().text == op) {
      next();
      auto right = is_and ? primary(rule) : binary(rule, "and");
      if (!right) return right;
      RuleNode n;
      n.kind = is_and ? RuleNode::Kind::And : RuleNode::Kind::Or;
      n.left = node;
      n.right = *right;
      (is_and ? rule.uses_and : rule.uses_or) = true;
      rule.nodes.push_back(std::move(n));
      node = static_cast<int>(rule.nodes.size()) - 1;
    }
    return node;
  }

  Result<int> primary(Rule& rule) {
    if (atEnd()) return fail("the rule ends where a proposition ('Variable is Term') is expected");
    if (peek().text == "(") {
      // Each level recurses: a bound keeps a rule of 30,000 '(' from overflowing the stack.
      if (++depth_ > kMaxDepth) {
        return fail("parentheses nested deeper than " + std::to_string(kMaxDepth) + " levels");
      }
      next();
      auto inner = antecedent(rule);
      --depth_;
      if (!inner) return inner;
      if (!accept(")"))
        return fail(atEnd() ? "missing ')'" : "expected ')', found '" + peek().text + "'");
      return inner;
    }
    const Token& var = next();
    int vi = -1;
    bool output = false;
    for (size_t i = 0; i < in_.size(); ++i) {
      if (in_[i].name == var.text) vi = static_cast<int>(i);
    }
    for (size_t i = 0; vi < 0 && i < out_.size(); ++i) {
      // An output in an antecedent reads what the rules before have concluded (fuzzylite's
      // chained outputs).
      if (out_[i].name == var.text) {
        vi = static_cast<int>(i);
        output = true;
      }
    }
    if (vi < 0) return failAt(var.column, "unknown input variable '" + var.text + "'");
    if (!accept("is")) return fail("expected 'is' after '" + var.text + "'");
    RuleNode n;
    n.proposition.variable = vi;
    n.proposition.output = output;
    const auto& terms = output ? out_[vi].terms : in_[vi].terms;
    if (auto s = hedgesAndTerm(terms, var.text, n.proposition.hedges, n.proposition.term, true);
        !s) {
      return s.error();
    }
    rule.nodes.push_back(std::move(n));
    return static_cast<int>(rule.nodes.size()) - 1;
  }

  Status consequent(Consequent& c) {
    if (atEnd()) return fail("the rule ends where a conclusion ('Output is Term') is expected");
    const Token& var = next();
    for (size_t i = 0; i < out_.size(); ++i) {
      if (out_[i].name == var.text) c.output = static_cast<int>(i);
    }
    if (c.output < 0) {
      for (const auto& v : in_) {
        if (v.name == var.text) {
          return failAt(
              var.column,
              "'" + var.text + "' is an input variable; a conclusion names output variables");
        }
      }
      return failAt(var.column, "unknown output variable '" + var.text + "'");
    }
    if (!accept("is")) return fail("expected 'is' after '" + var.text + "'");
    return hedgesAndTerm(out_[c.output].terms, var.text, c.hedges, c.term, false);
  }

  Status hedgesAndTerm(const std::vector<Term>& terms, const std::string& var,
                       std::vector<Hedge>& hedges, int& term, bool allow_any) {
    while (!atEnd()) {
      const Token& t = peek();
      for (size_t i = 0; i < terms.size(); ++i) {
        if (terms[i].name == t.text) {
          term = static_cast<int>(i);
          next();
          return {};
        }
      }
      auto h = parseHedge(t.text);
      if (!h) {
        std::string known;
        for (const auto& x : terms) known += (known.empty() ? "" : ", ") + x.name;
        return failAt(t.column,
                      "unknown term '" + t.text + "' of '" + var + "' (terms: " + known + ")");
      }
      next();
      if (*h == Hedge::Any) {
        if (!allow_any) return failAt(t.column, "'any' cannot be used in a conclusion");
        hedges.push_back(*h);
        term = -1;
        return {};
      }
      hedges.push_back(*h);
    }
    return fail("the rule ends where a term of '" + var + "' is expected");
  }

  bool atEnd() const { return pos_ >= tokens_.size(); }
  const Token& peek() const { return tokens_[pos_]; }
  const Token& next() { return tokens_[pos_++]; }
  bool accept(const char* word) {
    if (!atEnd() && peek().text == word) {
      ++pos_;
      return true;
    }
    return false;
  }
  Error fail(const std::string& msg) { return failAt(atEnd() ? end_column_ : peek().column, msg); }
  Error failAt(int column, const std::string& msg) {
    error_column_ = column;
    return makeError(msg);
  }

  std::vector<Token> tokens_;
  size_t pos_ = 0;
  int end_column_;
  int error_column_ = 0;
  static constexpr int kMaxDepth = 64;
  int depth_ = 0;
  std::span<const InputVariable> in_;
  std::span<const OutputVariable> out_;
};

}  // namespace

Result<Rule> parseRule(const std::string& text, std::span<const InputVariable> inputs,
                       std::span<const OutputVariable> outputs, int* error_column) {
  Parser p(text, inputs, outputs);
  auto r = p.parse();
  if (!r && error_column) *error_column = p.errorColumn();
  if (r) r->text = text;
  return r;
}

}  // namespace heed::core::fuzzy
