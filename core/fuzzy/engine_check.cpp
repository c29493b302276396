// Engine::check and Engine::build: what makes an EngineSpec buildable, and compiling it.
#include <algorithm>
#include <cctype>
#include <set>

#include "core/fuzzy/engine.h"
#include "core/fuzzy/rule/rule_parser.h"

namespace heed::core::fuzzy {
namespace {

bool validName(const std::string& n) {
  if (n.empty()) return false;
  for (char c : n) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) return false;
  }
  return true;
}

// The slot a Function's variable reads: x, an input, or inputs + an output; kUnbound if none.
int slotOf(const EngineSpec& spec, const std::string& name) {
  if (name == "x") return Function::kX;
  for (size_t i = 0; i < spec.inputs.size(); ++i) {
    if (spec.inputs[i].name == name) return static_cast<int>(i);
  }
  for (size_t i = 0; i < spec.outputs.size(); ++i) {
    if (spec.outputs[i].name == name) return static_cast<int>(spec.inputs.size() + i);
  }
  return Function::kUnbound;
}

template <typename Var>
void checkVariable(const EngineSpec& spec, const Var& v, const char* kind, const BuildOptions& o,
                   std::vector<Diagnostic>& out) {
  const std::string who = std::string(kind) + " variable '" + v.name + "'";
  if (!validName(v.name)) {
    out.push_back({v.line, 0, who + ": a name uses letters, digits, '_' or '.'"});
  }
  if (!std::isfinite(v.minimum) || !std::isfinite(v.maximum) || !(v.minimum < v.maximum)) {
    out.push_back({v.line, 0, who + ": the range must be finite with minimum < maximum"});
    return;
  }
  if (v.terms.empty()) out.push_back({v.line, 0, who + " has no terms"});
  std::set<std::string> names;
  for (const Term& t : v.terms) {
    if (!validName(t.name)) {
      out.push_back(
          {t.line, 0, who + ": term name '" + t.name + "' must use letters, digits, '_' or '.'"});
    }
    if (!names.insert(t.name).second) {
      out.push_back({t.line, 0, who + ": term '" + t.name + "' is defined twice"});
    }
    if (auto s = validateTerm(t, v.minimum, v.maximum, o.require_inside_range); !s) {
      out.push_back({t.line ? t.line : v.line, 0, who + ": " + s.message()});
    }
    if (const auto* f = std::get_if<Function>(&t.shape)) {
      for (const auto& n : f->formula.variables()) {
        if (slotOf(spec, n) == Function::kUnbound) {
          out.push_back({t.line ? t.line : v.line, 0,
                         who + ": term '" + t.name + "' reads '" + n +
                             "', which is neither x nor a variable of the engine"});
        }
      }
    }
  }
}

void checkBlocks(const EngineSpec& spec, std::vector<Diagnostic>& out, size_t& rules) {
  for (const auto& b : spec.blocks) {
    const std::string who = "rule block" + (b.name.empty() ? std::string() : " '" + b.name + "'");
    for (const auto& rs : b.rules) {
      ++rules;
      int col = 0;
      auto r = parseRule(rs.text, spec.inputs, spec.outputs, &col);
      if (!r) {
        out.push_back({rs.line, col > 0 ? rs.column + col - 1 : 0,
                       r.message() + " in rule '" + rs.text + "'"});
        continue;
      }
      if (r->uses_and && !b.conjunction) {
        out.push_back({rs.line, 0,
                       "rule '" + rs.text + "' uses 'and' but the " + who + " has no conjunction"});
      }
      if (r->uses_or && !b.disjunction) {
        out.push_back({rs.line, 0,
                       "rule '" + rs.text + "' uses 'or' but the " + who + " has no disjunction"});
      }
      for (const auto& c : r->consequents) {
        const OutputVariable& ov = spec.outputs[c.output];
        if (!ov.defuzzifier.integral()) continue;  // weighted: no implication, no aggregation
        if (!ov.aggregation) {
          out.push_back({rs.line, 0,
                         "output variable '" + ov.name + "' uses " + toString(ov.defuzzifier.type) +
                             ", which needs an aggregation (" + sNormNames() + ")"});
        }
        if (!b.implication) {
          out.push_back({rs.line, 0,
                         who + " has no implication, but its rule '" + rs.text + "' concludes '" +
                             ov.name + "', which uses " + toString(ov.defuzzifier.type) +
                             " (implication: " + tNormNames() + ")"});
        }
      }
    }
  }
}

}  // namespace

std::vector<Diagnostic> Engine::check(const EngineSpec& spec, const BuildOptions& o) {
  std::vector<Diagnostic> out;
  std::set<std::string> names;
  for (const auto& v : spec.inputs) {
    checkVariable(spec, v, "input", o, out);
    if (!names.insert(v.name).second)
      out.push_back({v.line, 0, "variable '" + v.name + "' is defined twice"});
  }
  for (const auto& v : spec.outputs) {
    checkVariable(spec, v, "output", o, out);
    if (!names.insert(v.name).second)
      out.push_back({v.line, 0, "variable '" + v.name + "' is defined twice"});
    if (v.defuzzifier.integral() && v.defuzzifier.resolution <= 0) {
      out.push_back(
          {v.line, 0,
           "output variable '" + v.name + "': the defuzzifier's resolution must be positive"});
    }
  }
  if (spec.outputs.empty()) out.push_back({0, 0, "the engine has no output variable"});
  size_t rules = 0;
  checkBlocks(spec, out, rules);
  if (rules == 0) out.push_back({0, 0, "the engine has no rules"});
  // An output no rule concludes is allowed, as in fuzzylite: its value is its default (or,
  // with lock-previous, its last value) — fuzzylite's own FIS exports of chained engines
  // have such outputs.
  std::stable_sort(out.begin(), out.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
  return out;
}

void Engine::bindFunctions(EngineSpec& spec) {
  auto bind = [&](std::vector<Term>& terms) {
    for (Term& t : terms) {
      if (auto* f = std::get_if<Function>(&t.shape)) {
        f->bindings.clear();
        for (const auto& n : f->formula.variables()) f->bindings.push_back(slotOf(spec, n));
      }
    }
  };
  for (auto& v : spec.inputs) bind(v.terms);
  for (auto& v : spec.outputs) bind(v.terms);
}

Result<Engine> Engine::build(EngineSpec spec, const BuildOptions& o) {
  if (o.trace_samples < 2) return makeError("trace_samples must be at least 2");
  const auto problems = check(spec, o);
  if (!problems.empty()) {
    return makeError(joinDiagnostics(problems));
  }
  Engine e;
  e.options_ = o;
  bindFunctions(spec);
  for (const auto& v : spec.inputs) {
    e.input_offset_.push_back(e.input_terms_);
    e.input_terms_ += v.terms.size();
  }
  for (const auto& v : spec.outputs) {
    e.output_offset_.push_back(e.output_terms_);
    e.output_terms_ += v.terms.size();
  }
  for (const auto& b : spec.blocks) {
    Block block;
    for (const auto& rs : b.rules) {
      Rule r = parseRule(rs.text, spec.inputs, spec.outputs).value();  // checked above
      r.line = rs.line;
      e.consequents_ += r.consequents.size();
      for (RuleNode& n : r.nodes) {
        if (n.kind != RuleNode::Kind::Proposition) continue;
        Proposition& p = n.proposition;
        e.chained_ = e.chained_ || p.output;
        p.disabled =
            p.output ? !spec.outputs[p.variable].enabled : !spec.inputs[p.variable].enabled;
        const size_t base = p.output ? e.output_offset_[p.variable] : e.input_offset_[p.variable];
        p.slot = p.term >= 0 ? static_cast<int>(base) + p.term : -1;
      }
      for (Consequent& c : r.consequents) {
        c.slot = static_cast<int>(e.output_offset_[c.output]) + c.term;
      }
      block.rules.push_back(std::move(r));
      ++e.rules_;
    }
    e.most_rules_ = std::max(e.most_rules_, block.rules.size());
    e.blocks_.push_back(std::move(block));
  }
  e.spec_ = std::move(spec);
  return e;
}

int Engine::inputIndex(const std::string& n) const {
  for (size_t i = 0; i < spec_.inputs.size(); ++i) {
    if (spec_.inputs[i].name == n) return static_cast<int>(i);
  }
  return -1;
}

int Engine::outputIndex(const std::string& n) const {
  for (size_t i = 0; i < spec_.outputs.size(); ++i) {
    if (spec_.outputs[i].name == n) return static_cast<int>(i);
  }
  return -1;
}

size_t Engine::ruleCount() const { return rules_; }

}  // namespace heed::core::fuzzy
