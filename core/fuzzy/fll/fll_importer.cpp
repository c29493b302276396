#include "core/fuzzy/fll/fll_importer.h"

#include "core/fuzzy/number_text.h"
#include "core/io/bounded_file.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace heed::core::fuzzy {
namespace {

struct Word {
  std::string text;
  int column = 1;
};

std::vector<Word> words(const std::string& s, int first_column) {
  std::vector<Word> out;
  size_t i = 0;
  while (i < s.size()) {
    if (std::isspace(static_cast<unsigned char>(s[i]))) {
      ++i;
      continue;
    }
    const size_t b = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    out.push_back({s.substr(b, i - b), first_column + static_cast<int>(b)});
  }
  return out;
}

bool parseNumber(const std::string& t, double& v) { return parseFuzzyNumber(t, v); }

enum class Section { None, Engine, Input, Output, Block };

class Reader {
 public:
  FllParse run(const std::string& text) {
    std::istringstream in(text);
    std::string raw;
    while (std::getline(in, raw)) {
      ++line_;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      const size_t hash = raw.find('#');
      if (hash != std::string::npos) raw.resize(hash);
      const size_t first = raw.find_first_not_of(" \t");
      if (first == std::string::npos) continue;
      const size_t colon = raw.find(':');
      if (colon == std::string::npos) {
        problem(static_cast<int>(first) + 1, "expected 'key: value', found '" + trim(raw) + "'");
        continue;
      }
      const std::string key = trim(raw.substr(0, colon));
      const size_t vstart = raw.find_first_not_of(" \t", colon + 1);
      value_column_ = vstart == std::string::npos ? static_cast<int>(raw.size()) + 1
                                                  : static_cast<int>(vstart) + 1;
      value_ = vstart == std::string::npos ? std::string() : trim(raw.substr(vstart));
      handle(key, static_cast<int>(first) + 1);
    }
    if (!seen_engine_ && out_.problems.empty() && out_.spec.inputs.empty() &&
        out_.spec.outputs.empty()) {
      problem(0, "no 'Engine:' found: this is not an FLL text");
    }
    return std::move(out_);
  }

 private:
  static std::string trim(const std::string& s) {
    const size_t b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return {};
    const size_t e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
  }

  void problem(int column, std::string msg) {
    out_.problems.push_back({line_, column, std::move(msg)});
  }

  void handle(const std::string& key, int key_column) {
    EngineSpec& e = out_.spec;
    if (key == "Engine") {
      seen_engine_ = true;
      section_ = Section::Engine;
      e.name = value_;
      return;
    }
    if (key == "InputVariable") {
      section_ = Section::Input;
      e.inputs.emplace_back().name = value_;
      e.inputs.back().line = line_;
      return;
    }
    if (key == "OutputVariable") {
      section_ = Section::Output;
      e.outputs.emplace_back().name = value_;
      e.outputs.back().line = line_;
      return;
    }
    if (key == "RuleBlock") {
      section_ = Section::Block;
      e.blocks.emplace_back().name = value_;
      e.blocks.back().line = line_;
      return;
    }
    switch (section_) {
      case Section::None:
        return problem(key_column, "'" + key +
                                       "' before any 'Engine:', 'InputVariable:', "
                                       "'OutputVariable:' or 'RuleBlock:'");
      case Section::Engine:
        if (key == "description") {
          e.description = value_;
          return;
        }
        return unknown(key, key_column, "Engine");
      case Section::Input:
        return inputKey(e.inputs.back(), key, key_column);
      case Section::Output:
        return outputKey(e.outputs.back(), key, key_column);
      case Section::Block:
        return blockKey(e.blocks.back(), key, key_column);
    }
  }

  bool boolean(bool& b) {
    if (value_ == "true")
      b = true;
    else if (value_ == "false")
      b = false;
    else {
      problem(value_column_, "expected true or false, found '" + value_ + "'");
      return false;
    }
    return true;
  }

  template <typename Var>
  bool common(Var& v, const std::string& key) {
    if (key == "description") {
      v.description = value_;
    } else if (key == "enabled") {
      boolean(v.enabled);
    } else if (key == "range") {
      auto w = words(value_, value_column_);
      if (w.size() != 2 || !parseNumber(w[0].text, v.minimum) ||
          !parseNumber(w[1].text, v.maximum)) {
        problem(value_column_, "a range is two numbers 'minimum maximum', found '" + value_ + "'");
      }
    } else if (key == "lock-range" || key == "lock-valueInRange") {
      boolean(v.lock_range);
    } else if (key == "term") {
      term(v.terms);
    } else {
      return false;
    }
    return true;
  }

  void term(std::vector<Term>& terms) {
    auto w = words(value_, value_column_);
    if (w.size() < 2) {
      problem(value_column_, "a term is 'name Type parameters…', found '" + value_ + "'");
      return;
    }
    Result<Term> t = makeError("");
    if (w[1].text == Function::kName) {
      // The formula is the rest of the line, spaces and all.
      const size_t at =
          w.size() > 2 ? static_cast<size_t>(w[2].column - value_column_) : value_.size();
      int col = 0;
      t = makeFunctionTerm(w[0].text, value_.substr(at), &col);
      if (!t) {
        problem(w.size() > 2 ? w[2].column + std::max(col, 1) - 1 : w[1].column, t.message());
        return;
      }
    } else {
      std::vector<double> p;
      for (size_t i = 2; i < w.size(); ++i) {
        double x = 0;
        if (!parseNumber(w[i].text, x)) {
          problem(w[i].column, "term '" + w[0].text + "': '" + w[i].text + "' is not a number");
          return;
        }
        p.push_back(x);
      }
      t = makeTerm(w[0].text, w[1].text, p);
      if (!t) {
        problem(w[1].column, t.message());
        return;
      }
    }
    t->line = line_;
    terms.push_back(std::move(*t));
  }

  void inputKey(InputVariable& v, const std::string& key, int column) {
    if (!common(v, key)) unknown(key, column, "InputVariable '" + v.name + "'");
  }

  void unknown(const std::string& key, int column, const std::string& where) {
    problem(column, "unknown key '" + key + "' in " + where);
  }

  void outputKey(OutputVariable& v, const std::string& key, int column) {
    if (common(v, key)) return;
    if (key == "aggregation" || key == "accumulation") {
      if (value_ == "none") {
        v.aggregation.reset();
      } else if (auto s = parseSNorm(value_)) {
        v.aggregation = *s;
      } else {
        problem(value_column_,
                "unsupported aggregation '" + value_ + "' (" + sNormNames() + " or none)");
      }
    } else if (key == "defuzzifier") {
      defuzzifier(v.defuzzifier);
    } else if (key == "default") {
      if (!parseNumber(value_, v.default_value)) {
        problem(value_column_, "the default value '" + value_ + "' is not a number (nan allowed)");
      }
    } else if (key == "lock-previous" || key == "lock-previousValue") {
      boolean(v.lock_previous);
    } else {
      unknown(key, column, "OutputVariable '" + v.name + "'");
    }
  }

  void defuzzifier(Defuzzifier& d) {
    auto w = words(value_, value_column_);
    auto type = w.empty() ? std::nullopt : parseDefuzzifier(w[0].text);
    if (!type || w.size() > 2) {
      problem(value_column_,
              "unsupported defuzzifier '" + value_ + "' (" + defuzzifierNames() + ")");
      return;
    }
    d.type = *type;
    if (w.size() < 2) return;
    if (!d.integral()) {
      auto t = parseWeightedType(w[1].text);
      if (!t) {
        problem(w[1].column, "the weighted defuzzifier's type '" + w[1].text +
                                 "' is not Automatic, TakagiSugeno or Tsukamoto");
      } else {
        d.weighted = *t;
      }
      return;
    }
    double r = 0;
    if (!parseNumber(w[1].text, r) || r < 1 || r != std::floor(r) || r > 1e7) {
      problem(w[1].column, "the resolution '" + w[1].text + "' must be a positive integer");
    } else {
      d.resolution = static_cast<int>(r);
    }
  }

  void blockKey(RuleBlockSpec& b, const std::string& key, int column) {
    auto tnorm = [&](std::optional<TNorm>& slot) {
      if (value_ == "none")
        slot.reset();
      else if (auto n = parseTNorm(value_))
        slot = *n;
      else
        problem(value_column_,
                "unsupported " + key + " '" + value_ + "' (" + tNormNames() + " or none)");
    };
    if (key == "description") {
      b.description = value_;
    } else if (key == "enabled") {
      boolean(b.enabled);
    } else if (key == "conjunction") {
      tnorm(b.conjunction);
    } else if (key == "implication") {
      tnorm(b.implication);
    } else if (key == "disjunction") {
      if (value_ == "none")
        b.disjunction.reset();
      else if (auto n = parseSNorm(value_))
        b.disjunction = *n;
      else
        problem(value_column_,
                "unsupported disjunction '" + value_ + "' (" + sNormNames() + " or none)");
    } else if (key == "activation") {
      if (auto n = parseTNorm(value_)) {
        b.implication = *n;  // fuzzylite 5 called the implication "activation"
      } else if (auto a = parseActivation(value_)) {
        b.activation = *a;
      } else {
        problem(value_column_, a.message());
      }
    } else if (key == "rule") {
      if (value_.empty())
        problem(value_column_, "empty rule");
      else
        b.rules.push_back({value_, line_, value_column_});
    } else {
      unknown(key, column, "RuleBlock");
    }
  }

  FllParse out_;
  Section section_ = Section::None;
  bool seen_engine_ = false;
  int line_ = 0;
  std::string value_;
  int value_column_ = 1;
};

}  // namespace

FllParse parseFll(const std::string& text) { return Reader().run(text); }

std::vector<Diagnostic> checkFll(const std::string& text, const BuildOptions& options) {
  FllParse p = parseFll(text);
  auto more = Engine::check(p.spec, options);
  p.problems.insert(p.problems.end(), more.begin(), more.end());
  std::stable_sort(p.problems.begin(), p.problems.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     return (a.line == 0 ? 1 << 30 : a.line) < (b.line == 0 ? 1 << 30 : b.line);
                   });
  return p.problems;
}

Result<Engine> importFll(const std::string& text, const BuildOptions& options) {
  FllParse p = parseFll(text);
  if (!p.problems.empty()) {
    auto more = Engine::check(p.spec, options);
    p.problems.insert(p.problems.end(), more.begin(), more.end());
    std::stable_sort(p.problems.begin(), p.problems.end(),
                     [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
    return makeError(joinDiagnostics(p.problems));
  }
  return Engine::build(std::move(p.spec), options);
}

Result<std::string> readTextFile(const std::string& path) {
  // An FLL rule base is kilobytes; 16 MB leaves room for generated ones.
  return readBoundedFile(path, 16u << 20, "FLL file");
}

Result<Engine> importFllFile(const std::string& path, const BuildOptions& options) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  auto e = importFll(*text, options);
  if (!e) return makeError(path + ":\n" + e.message());
  return e;
}

}  // namespace heed::core::fuzzy
