#include "core/fuzzy/fis/fis_rules.h"

#include <cmath>
#include <cstdio>
#include <tuple>

namespace heed::core::fuzzy::fis {
namespace {

// The hedge codes fuzzylite reads in the fraction of a rule code.
struct HedgeCode {
  double fraction;
  const char* words;
};
constexpr HedgeCode kHedges[] = {{0.01, "seldom"},   {0.05, "somewhat"}, {0.2, "very"},
                                 {0.3, "extremely"}, {0.4, "very very"}, {0.99, "any"}};
constexpr const char* kHedgeList =
    ".01 seldom, .05 somewhat, .2 very, .3 extremely, .4 very very, .99 any";

// fuzzylite writes a rule's weight into its rule text with Op::str (fixed, 3 decimals, 0
// within 1e-3); heed writes the same text so that both engines use the same weight.
std::string weightText(double w) {
  if (std::abs(w) < 1e-3) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", w);
  return buf;
}

// The words of a rule line, as fuzzylite splits it.
struct Parts {
  std::vector<Word> ins, outs;  // the codes before and after ','
  Word weight;                  // the last word before ':', parentheses dropped
  std::vector<Word> connector;  // the words after ':'
  size_t comma = 0, colon = 0;
};

class RuleTranslator {
 public:
  RuleTranslator(const Line& l, std::span<const RuleVariable> inputs,
                 std::span<const RuleVariable> outputs)
      : l_(l), inputs_(inputs), outputs_(outputs) {}

  RuleLine run() {
    if (auto parts = split()) translate(*parts);
    return std::move(out_);
  }

 private:
  void problem(int column, std::string msg) {
    out_.problems.push_back({l_.number, column, std::move(msg)});
  }

  std::optional<Parts> split() {
    const std::string& t = l_.text;
    Parts p;
    p.comma = t.find(',');
    p.colon = p.comma == std::string::npos ? p.comma : t.find(':', p.comma + 1);
    if (p.colon == std::string::npos) {
      problem(l_.column(0),
              "a rule is 'input codes, output codes (weight) : connector', found " + quoted(t));
      return std::nullopt;
    }
    size_t extra = t.find_first_of(",:", p.comma + 1);
    if (extra == p.colon) extra = t.find_first_of(",:", p.colon + 1);
    if (extra != std::string::npos) {
      problem(l_.column(extra),
              "a rule has one ',' (after the input codes) and one ':' (before the connector)");
      return std::nullopt;
    }
    p.ins = words(l_, 0, p.comma);
    p.outs = words(l_, p.comma + 1, p.colon);
    p.weight = {"", l_.column(p.colon)};
    if (!p.outs.empty()) {
      p.weight = p.outs.back();
      p.outs.pop_back();
      std::erase(p.weight.text, '(');
      std::erase(p.weight.text, ')');
    }
    p.connector = words(l_, p.colon + 1, t.size());
    return p;
  }

  bool counts(const Parts& p) {
    bool ok = true;
    for (auto [n, file, what] : {std::tuple{p.ins.size(), inputs_.size(), "input"},
                                 std::tuple{p.outs.size(), outputs_.size(), "output"}}) {
      if (n == file) continue;
      problem(l_.column(0), "the rule has " + std::to_string(n) + " " + what + " codes " +
                                (what[0] == 'i' ? "before" : "after") + " ',', but the file has " +
                                std::to_string(file) + " " + what + "s");
      ok = false;
    }
    return ok;
  }

  // " and ", " or ", or "" after a problem.
  std::string connector(const Parts& p) {
    const auto& c = p.connector;
    const std::string op = c.size() != 1      ? ""
                           : c[0].text == "1" ? " and "
                           : c[0].text == "2" ? " or "
                                              : "";
    if (op.empty()) {
      problem(c.empty() ? l_.column(p.colon + 1) : c[0].column,
              "the connector after ':' is 1 (and) or 2 (or), found " +
                  quoted(trim(l_.text.substr(p.colon + 1))));
    }
    return op;
  }

  std::optional<double> weight(const Word& w) {
    double v = 1;
    if (parseNumber(w.text, v) && v >= 0 && v <= 1) return v;
    problem(w.column, "the rule weight " + quoted(w.text) +
                          " must be a number in [0, 1] (in parentheses before ':')");
    return std::nullopt;
  }

  void translate(const Parts& p) {
    const bool counted = counts(p);
    const std::string op = connector(p);
    const auto w = weight(p.weight);
    std::string premise, conclusion;
    if (!counted || op.empty() || !w || !propositions(p.ins, inputs_, false, op, premise) ||
        !propositions(p.outs, outputs_, true, " and ", conclusion)) {
      return;
    }
    if (premise.empty()) {
      out_.warnings.push_back(
          {l_.number, l_.column(0),
           "the rule has no premise (every input code is 0): fuzzylite writes a chained rule, "
           "one with premises on output variables, this way because FIS cannot express it; the "
           "rule is skipped, as fuzzylite skips it (load the .fll twin for the chained engine)"});
      return;
    }
    if (conclusion.empty()) {
      return problem(l_.column(p.comma + 1), "the rule concludes nothing: every output code is 0");
    }
    out_.text = "if " + premise + " then " + conclusion;
    if (!near(*w, 1.0)) *out_.text += " with " + weightText(*w);
  }

  // Joins the propositions of the non-zero codes with `op`; false after a problem.
  bool propositions(const std::vector<Word>& codes, std::span<const RuleVariable> vars,
                    bool conclusion, const std::string& op, std::string& out) {
    bool ok = true;
    for (size_t i = 0; i < codes.size(); ++i) {
      double code = 0;
      if (!parseNumber(codes[i].text, code) || !std::isfinite(code)) {
        problem(codes[i].column, "the rule code " + quoted(codes[i].text) + " is not a number");
        ok = false;
        continue;
      }
      if (near(code, 0.0)) continue;  // this variable is not used
      auto p = proposition(codes[i], code, vars[i], conclusion);
      if (p) out += (out.empty() ? "" : op) + *p;
      ok = ok && p.has_value();
    }
    return ok;
  }

  // fuzzylite's code: |code| = the MF number plus a hedge fraction; negative = "not".
  std::optional<std::string> proposition(const Word& w, double code, const RuleVariable& v,
                                         bool conclusion) {
    const double magnitude = std::abs(code);
    const size_t mfs = v.mfs.size();
    if (magnitude >= static_cast<double>(mfs) + 1) {
      problem(w.column, "the code " + w.text + " refers to MF " +
                            numberText(std::floor(magnitude)) + " of " + v.label + ", which has " +
                            std::to_string(mfs) + " MFs");
      return std::nullopt;
    }
    const size_t mf = static_cast<size_t>(magnitude);  // 1-based; 0 = no MF
    const auto read = hedgeOf(w, std::fmod(magnitude, 1.0));
    if (!read) return std::nullopt;
    const HedgeCode* hedge = *read;
    const bool any = hedge && hedge->fraction == 0.99;
    if (any != (mf == 0) || (any && conclusion)) {
      const char* why = any && conclusion ? ": 'any' (.99) cannot be concluded"
                        : any             ? ": 'any' (.99) takes no MF; write 0.99"
                                          : " names no MF (the integer part is the MF number)";
      problem(w.column, "the code " + w.text + why);
      return std::nullopt;
    }
    std::string text = v.name + " is " + (code < 0 ? "not " : "") + (hedge ? hedge->words : "");
    if (any) return text;
    const auto& term = v.mfs[mf - 1];
    if (!term) return std::nullopt;  // that MF was already reported
    return text + (hedge ? " " : "") + *term;
  }

  // The hedge of a code's fraction: nullptr for none, nullopt after a problem.
  std::optional<const HedgeCode*> hedgeOf(const Word& w, double fraction) {
    for (const auto& h : kHedges) {
      if (near(fraction, h.fraction)) return &h;
    }
    if (near(fraction, 0.0)) return nullptr;
    problem(w.column, "the code " + w.text + " has no hedge for its fraction (" + kHedgeList + ")");
    return std::nullopt;
  }

  const Line& l_;
  std::span<const RuleVariable> inputs_, outputs_;
  RuleLine out_;
};

}  // namespace

RuleLine translateRule(const Line& l, std::span<const RuleVariable> inputs,
                       std::span<const RuleVariable> outputs) {
  return RuleTranslator(l, inputs, outputs).run();
}

}  // namespace heed::core::fuzzy::fis
