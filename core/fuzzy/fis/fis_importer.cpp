#include "core/fuzzy/fis/fis_importer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

#include "core/fuzzy/fis/fis_line.h"
#include "core/fuzzy/fis/fis_membership.h"
#include "core/fuzzy/fis/fis_rules.h"
#include "core/fuzzy/fll/fll_importer.h"

namespace heed::core::fuzzy {
namespace {

using namespace fis;

// A text that is not FIS at all would otherwise give one problem per line.
constexpr size_t kMaxProblems = 200;

enum class Kind { System, Input, Output, Rules, Unknown };

Kind kindOf(const std::string& t) {
  // The prefixes fuzzylite matches: "[Input1]", "[Input 2]" … each start the next input.
  if (t.rfind("[System]", 0) == 0) return Kind::System;
  if (t.rfind("[Input", 0) == 0) return Kind::Input;
  if (t.rfind("[Output", 0) == 0) return Kind::Output;
  if (t.rfind("[Rules]", 0) == 0) return Kind::Rules;
  return Kind::Unknown;
}

struct Section {
  Kind kind = Kind::Unknown;
  Line header;
  std::vector<Line> body;
};

struct Entry {
  const Line* line = nullptr;
  std::string key, value;
  int key_column = 1, value_column = 1;
  size_t value_at = 0;  // where the value starts in line->text; it runs to the end
};

// A method's name in FIS (MATLAB's and fuzzylite's extensions) and its heed value.
template <typename T>
struct Name {
  const char* fis;
  T value;
};

using TN = TNorm;
using SN = SNorm;
using DT = DefuzzifierType;
constexpr Name<TNorm> kTNorms[] = {{"min", TN::Minimum},
                                   {"prod", TN::AlgebraicProduct},
                                   {"bounded_difference", TN::BoundedDifference},
                                   {"drastic_product", TN::DrasticProduct},
                                   {"einstein_product", TN::EinsteinProduct},
                                   {"hamacher_product", TN::HamacherProduct},
                                   {"nilpotent_minimum", TN::NilpotentMinimum}};
constexpr Name<SNorm> kSNorms[] = {
    {"max", SN::Maximum},
    {"probor", SN::AlgebraicSum},
    {"bounded_sum", SN::BoundedSum},
    {"normalized_sum", SN::NormalizedSum},
    {"drastic_sum", SN::DrasticSum},
    {"einstein_sum", SN::EinsteinSum},
    {"hamacher_sum", SN::HamacherSum},
    {"nilpotent_maximum", SN::NilpotentMaximum},
    {"sum", SN::UnboundedSum}};  // fuzzylite 6; fuzzylite 5 read "sum" as AlgebraicSum
constexpr Name<DefuzzifierType> kDefuzzifiers[] = {
    {"centroid", DT::Centroid}, {"bisector", DT::Bisector},     {"lom", DT::LargestOfMaximum},
    {"mom", DT::MeanOfMaximum}, {"som", DT::SmallestOfMaximum}, {"wtaver", DT::WeightedAverage},
    {"wtsum", DT::WeightedSum}};

template <typename T, size_t N, typename Parse>
std::optional<T> lookUp(const Name<T> (&names)[N], const std::string& s, Parse fllName) {
  for (const auto& n : names) {
    if (s == n.fis) return n.value;
  }
  return fllName(s);  // fuzzylite also takes its own class names ("Minimum" …)
}

template <typename T, size_t N>
std::string namesOf(const Name<T> (&names)[N]) {
  std::string out;
  for (const auto& n : names) out += std::string(out.empty() ? "" : ", ") + n.fis;
  return out;
}

struct Count {
  double value = 0;
  int line = 0, column = 0;
  bool seen = false;
};

class Reader {
 public:
  FisParse run(const std::string& text) {
    readSections(text);
    const Section* system = systemSection();
    EngineSpec& spec = out_.spec;
    for (const Section& s : sections_) {
      if (s.kind == Kind::Input) {
        readVariable(s, spec.inputs.emplace_back(), inputs_.emplace_back());
        continue;
      }
      if (s.kind != Kind::Output) continue;
      readVariable(s, spec.outputs.emplace_back(), outputs_.emplace_back());
    }
    for (const Section& s : sections_) {
      if (s.kind == Kind::Rules) readRules(s);
    }
    finish(system);
    std::stable_sort(out_.problems.begin(), out_.problems.end(),
                     [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
    if (suppressed_problems_ > 0) {
      out_.problems.push_back(
          {0, 0, "... and " + std::to_string(suppressed_problems_) + " more problems"});
    }
    if (suppressed_warnings_ > 0) {
      out_.warnings.push_back(
          {0, 0, "... and " + std::to_string(suppressed_warnings_) + " more warnings"});
    }
    return std::move(out_);
  }

 private:
  // The first [System] section, which is read; nullptr if there is none.
  const Section* systemSection() {
    const Section* system = nullptr;
    for (const Section& s : sections_) {
      if (s.kind != Kind::System) continue;
      if (!system) {
        system = &s;
        continue;
      }
      problem(s.header.number, 1,
              "a second [System] section (the first is on line " +
                  std::to_string(system->header.number) + "); it is ignored");
    }
    if (system)
      readSystem(*system);
    else
      problem(first_line_, 1,
              "missing [System] section: a FIS file starts with [System] (Name, "
              "Type, AndMethod, OrMethod, ImpMethod, AggMethod, DefuzzMethod)");
    return system;
  }

  void problem(int line, int column, std::string msg) {
    if (out_.problems.size() >= kMaxProblems) {
      ++suppressed_problems_;
      return;
    }
    out_.problems.push_back({line, column, std::move(msg)});
  }
  void warning(Diagnostic d) {
    if (out_.warnings.size() >= kMaxProblems) {
      ++suppressed_warnings_;
      return;
    }
    out_.warnings.push_back(std::move(d));
  }
  void problem(const Line& l, int column, std::string msg) {
    problem(l.number, column, std::move(msg));
  }

  void readSections(const std::string& text) {
    std::istringstream in(text);
    std::string raw;
    int number = 0;
    bool reported_outside = false;
    while (std::getline(in, raw)) {
      auto l = clean(raw, ++number);
      if (!l) continue;
      if (first_line_ == 0) first_line_ = number;
      if (l->text[0] == '[') {
        const Kind k = kindOf(l->text);
        if (k == Kind::Unknown) {
          problem(*l, l->column(0),
                  "unknown section " + quoted(l->text) +
                      " (sections are "
                      "[System], [Input1] …, [Output1] … and [Rules]); its lines are "
                      "ignored");
        }
        sections_.push_back({k, std::move(*l), {}});
      } else if (!sections_.empty()) {
        sections_.back().body.push_back(std::move(*l));
      } else if (!reported_outside) {  // once: a text that is not FIS would repeat it per line
        reported_outside = true;
        problem(*l, l->column(0),
                quoted(l->text) +
                    " is outside any section; a FIS file starts "
                    "with [System] (lines before the first section are ignored)");
      }
    }
    if (first_line_ == 0) first_line_ = 1;
  }

  std::optional<Entry> entry(const Line& l) {
    const size_t eq = l.text.find('=');
    if (eq == std::string::npos || eq == 0) {
      problem(l, l.column(0), "expected 'key=value', found " + quoted(l.text));
      return std::nullopt;
    }
    size_t v = eq + 1;
    while (v < l.text.size() && space(l.text[v])) ++v;
    return Entry{&l, trim(l.text.substr(0, eq)), l.text.substr(v), l.column(0), l.column(v), v};
  }

  void count(const Entry& e, Count& c) {
    double v = 0;
    if (!parseNumber(e.value, v) || v < 0 || v != std::floor(v)) {
      problem(*e.line, e.value_column,
              e.key + " must be a count (0, 1, 2 …), found " + quoted(e.value));
    } else {
      c = {v, e.line->number, e.value_column, true};
    }
  }

  void checkCount(const Count& c, const char* key, size_t actual, const char* what) {
    if (!c.seen || c.value == static_cast<double>(actual)) return;
    problem(c.line, c.column,
            std::string(key) + "=" + numberText(c.value) + ", but the file has " +
                std::to_string(actual) + " " + what);
  }

  void readSystem(const Section& s) {
    system_line_ = s.header.number;
    for (const Line& l : s.body) {
      auto e = entry(l);
      if (!e) continue;
      const std::string& k = e->key;
      if (k == "Name") {
        // fuzzylite splits at every '=' and joins the pieces without them.
        out_.spec.name = e->value;
        std::erase(out_.spec.name, '=');
      } else if (k == "Type" || k == "Version" || k == "NumMFs" || k == "NumRules") {
        // informational: heed infers the kind of engine from its terms and defuzzifiers, and
        // fuzzylite 5 wrote stale rule counts (its original/mamdani/AllTerms.fis)
      } else if (k == "NumInputs" || k == "NumOutputs") {
        count(*e, k == "NumInputs" ? num_inputs_ : num_outputs_);
      } else if (k == "AndMethod" || k == "ImpMethod") {
        method(*e, k == "AndMethod" ? conjunction_ : implication_, kTNorms, parseTNorm);
      } else if (k == "OrMethod" || k == "AggMethod") {
        method(*e, k == "OrMethod" ? disjunction_ : aggregation_, kSNorms, parseSNorm);
      } else if (k == "DefuzzMethod") {
        defuzz_line_ = l.number;
        defuzz_column_ = e->value_column;
        defuzz_reported_ = !method(*e, defuzzifier_, kDefuzzifiers, parseDefuzzifier);
      } else {
        problem(l, e->key_column,
                "unknown key '" + k +
                    "' in [System] (Name, Type, Version, "
                    "NumInputs, NumOutputs, NumRules, AndMethod, OrMethod, "
                    "ImpMethod, AggMethod, DefuzzMethod)");
      }
    }
  }

  // A norm or defuzzifier by name; '' = none. False after a problem.
  template <typename T, size_t N, typename Parse>
  bool method(const Entry& e, std::optional<T>& slot, const Name<T> (&names)[N], Parse parse) {
    slot.reset();
    if (e.value.empty()) return true;
    if (auto v = lookUp(names, e.value, parse)) {
      slot = *v;
      return true;
    }
    problem(
        *e.line, e.value_column,
        "unknown " + e.key + " " + quoted(e.value) + " (" + namesOf(names) + ", or '' for none)");
    return false;
  }

  void flag(const Entry& e, bool& b) {
    double v = 0;
    if (parseNumber(e.value, v)) {
      b = near(v, 1.0);  // fuzzylite: any other number is false
    } else {
      problem(*e.line, e.value_column,
              e.key + " must be 1 (true) or 0 (false), found " + quoted(e.value));
    }
  }

  template <typename Var>
  void readVariable(const Section& s, Var& v, RuleVariable& info) {
    v.line = s.header.number;
    info.label = s.header.text;
    bool named = false, ranged = false;
    for (const Line& l : s.body) {
      auto e = entry(l);
      if (!e) continue;
      const std::string& k = e->key;
      if (k == "Name") {
        named = true;
        if (e->value.empty()) problem(l, e->value_column, "empty Name");
        v.name = validName(e->value);
        info.label = s.header.text + " '" + v.name + "'";
      } else if (k == "Range") {
        ranged = true;  // a malformed one is reported as such, not as missing
        range(*e, v.minimum, v.maximum);
      } else if (k.rfind("MF", 0) == 0) {
        membership(*e, v.terms, info);
      } else if (k == "NumMFs") {
        // informational, like NumRules: rules refer to MFs by their place
      } else if (k == "Enabled") {
        flag(*e, v.enabled);
      } else if (!outputKey(v, *e)) {
        problem(l, e->key_column,
                "unknown key '" + k + "' in " + s.header.text + " (Name, " +
                    "Range, NumMFs, MF1 …, Enabled" + outputKeys(v) + ")");
      }
    }
    info.name = v.name;
    if (!named) problem(s.header, 1, s.header.text + " has no Name='…'");
    if (!ranged) problem(s.header, 1, info.label + " has no Range=[minimum maximum]");
  }

  static const char* outputKeys(const InputVariable&) { return ""; }
  static const char* outputKeys(const OutputVariable&) {
    return ", Default, LockPrevious, LockRange";
  }
  bool outputKey(InputVariable&, const Entry&) { return false; }
  bool outputKey(OutputVariable& v, const Entry& e) {
    if (e.key == "LockPrevious")
      flag(e, v.lock_previous);
    else if (e.key == "LockRange")
      flag(e, v.lock_range);
    else if (e.key != "Default")
      return false;
    else if (!parseNumber(e.value, v.default_value)) {
      problem(*e.line, e.value_column,
              "Default must be a number (or nan), found " + quoted(e.value));
    }
    return true;
  }

  void range(const Entry& e, double& lo, double& hi) {
    const std::string& v = e.value;
    std::vector<Word> w;
    if (v.size() >= 2 && v.front() == '[' && v.back() == ']') {
      w = words(*e.line, e.value_at + 1, e.value_at + v.size() - 1);
    }
    double a = 0, b = 0;
    if (w.size() != 2 || !parseNumber(w[0].text, a) || !parseNumber(w[1].text, b)) {
      return problem(*e.line, e.value_column, "a Range is '[minimum maximum]', found " + quoted(v));
    }
    lo = a;
    hi = b;
  }

  // MFk='name':'type',[parameters] (the quotes are already gone).
  void membership(const Entry& e, std::vector<Term>& terms, RuleVariable& info) {
    info.mfs.emplace_back();
    int k = 0;
    const char* digits = e.key.data() + 2;
    const char* end = e.key.data() + e.key.size();
    auto [p, ec] = std::from_chars(digits, end, k);
    if (ec != std::errc() || p != end || k != static_cast<int>(info.mfs.size())) {
      // Rules refer to MFs by their place, so a gap or a swap would change what they mean.
      problem(*e.line, e.key_column,
              "'" + e.key + "' is MF number " + std::to_string(info.mfs.size()) +
                  " here: MF keys are numbered MF1, MF2 … in order");
    }
    std::vector<Diagnostic> found;
    auto made = readMembership(*e.line, e.value_at, e.key + " of " + info.label, found);
    for (Diagnostic& d : found) problem(d.line, d.column, std::move(d.message));
    if (!made) return;
    made->line = e.line->number;
    info.mfs.back() = made->name;
    terms.push_back(std::move(*made));
  }

  void readRules(const Section& s) {
    // fuzzylite makes a rule block per [Rules]; General activation fires them in order either
    // way, so one block holds them all.
    if (out_.spec.blocks.empty()) out_.spec.blocks.emplace_back().line = s.header.number;
    RuleBlockSpec& block = out_.spec.blocks.front();
    for (const Line& l : s.body) {
      RuleLine r = translateRule(l, inputs_, outputs_);
      for (Diagnostic& d : r.problems) problem(d.line, d.column, std::move(d.message));
      for (Diagnostic& d : r.warnings) warning(std::move(d));
      if (r.text) block.rules.push_back({std::move(*r.text), l.number, 1});
    }
  }

  // What fuzzylite's Engine::configure does once everything is read.
  void finish(const Section* system) {
    EngineSpec& e = out_.spec;
    for (OutputVariable& o : e.outputs) {
      o.aggregation = aggregation_;
      if (defuzzifier_) o.defuzzifier.type = *defuzzifier_;
    }
    for (RuleBlockSpec& b : e.blocks) {
      b.conjunction = conjunction_;
      b.disjunction = disjunction_;
      b.implication = implication_;
      b.activation = {};  // General
    }
    if (system && !e.outputs.empty() && !defuzzifier_ && !defuzz_reported_) {
      problem(defuzz_line_ ? defuzz_line_ : system_line_, defuzz_line_ ? defuzz_column_ : 1,
              "every output needs a DefuzzMethod (" + namesOf(kDefuzzifiers) + ")");
    }
    checkCount(num_inputs_, "NumInputs", e.inputs.size(), "[Input] sections");
    checkCount(num_outputs_, "NumOutputs", e.outputs.size(), "[Output] sections");
  }

  FisParse out_;
  std::vector<Section> sections_;
  std::vector<RuleVariable> inputs_, outputs_;
  std::optional<TNorm> conjunction_, implication_;
  std::optional<SNorm> disjunction_, aggregation_;
  std::optional<DefuzzifierType> defuzzifier_;
  Count num_inputs_, num_outputs_;
  int first_line_ = 0, system_line_ = 0, defuzz_line_ = 0, defuzz_column_ = 0;
  bool defuzz_reported_ = false;
  size_t suppressed_problems_ = 0, suppressed_warnings_ = 0;
};

}  // namespace

FisParse parseFis(const std::string& text) { return Reader().run(text); }

Result<Engine> importFis(const std::string& text, const BuildOptions& options) {
  FisParse p = parseFis(text);
  if (p.problems.empty()) return Engine::build(std::move(p.spec), options);
  auto more = Engine::check(p.spec, options);
  p.problems.insert(p.problems.end(), more.begin(), more.end());
  for (Diagnostic& w : p.warnings) {
    p.problems.push_back({w.line, w.column, "warning: " + std::move(w.message)});
  }
  std::stable_sort(p.problems.begin(), p.problems.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     return (a.line == 0 ? 1 << 30 : a.line) < (b.line == 0 ? 1 << 30 : b.line);
                   });
  return makeError(joinDiagnostics(p.problems));
}

Result<Engine> importFisFile(const std::string& path, const BuildOptions& options) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  auto e = importFis(*text, options);
  if (!e) return makeError(path + ":\n" + e.message());
  return e;
}

}  // namespace heed::core::fuzzy
