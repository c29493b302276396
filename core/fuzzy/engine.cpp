#include "core/fuzzy/engine.h"

#include <algorithm>
#include <cctype>
#include <cassert>
#include <cmath>
#include <limits>
#include <set>

#include "core/fuzzy/rule/rule_parser.h"

namespace heed::core::fuzzy {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A rule triggers its consequents only when it fires above fuzzylite's macheps (1e-6), as in
// fuzzylite 6 (Rule::trigger uses Op::isGt(degree, 0)); otherwise a sigmoid tail of 1e-8
// turned into 1e-4 by a consequent's `somewhat` would activate a set fuzzylite leaves empty.
constexpr double kFiringThreshold = 1e-6;

bool validName(const std::string& n) {
  if (n.empty()) return false;
  for (char c : n) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) return false;
  }
  return true;
}

template <typename Var>
void checkVariable(const Var& v, const char* kind, const BuildOptions& o,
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
      out.push_back({t.line, 0, who + ": term name '" + t.name + "' must use letters, digits, '_' or '.'"});
    }
    if (!names.insert(t.name).second) {
      out.push_back({t.line, 0, who + ": term '" + t.name + "' is defined twice"});
    }
    if (auto s = validateTerm(t, v.minimum, v.maximum, o.require_inside_range); !s) {
      out.push_back({t.line ? t.line : v.line, 0, who + ": " + s.message()});
    }
  }
}

}  // namespace

std::vector<Diagnostic> Engine::check(const EngineSpec& spec, const BuildOptions& o) {
  std::vector<Diagnostic> out;
  std::set<std::string> names;
  for (const auto& v : spec.inputs) {
    checkVariable(v, "input", o, out);
    if (!names.insert(v.name).second) out.push_back({v.line, 0, "variable '" + v.name + "' is defined twice"});
  }
  for (const auto& v : spec.outputs) {
    checkVariable(v, "output", o, out);
    if (!names.insert(v.name).second) out.push_back({v.line, 0, "variable '" + v.name + "' is defined twice"});
    const std::string who = "output variable '" + v.name + "'";
    if (v.defuzzifier.resolution <= 0) {
      out.push_back({v.line, 0, who + ": the defuzzifier's resolution must be positive"});
    }
    if (v.lock_previous) {
      out.push_back({v.line, 0, who + ": lock-previous: true is not supported (evaluation is stateless)"});
    }
  }
  if (spec.outputs.empty()) out.push_back({0, 0, "the engine has no output variable"});
  std::vector<bool> concluded(spec.outputs.size(), false);
  size_t rules = 0;
  for (const auto& b : spec.blocks) {
    const std::string who = "rule block" + (b.name.empty() ? std::string() : " '" + b.name + "'");
    if (b.activation != "General") {
      out.push_back({b.line, 0, who + ": activation '" + b.activation +
                                    "' is not supported (only General)"});
    }
    if (!b.rules.empty() && !b.implication) {
      out.push_back({b.line, 0, who + " has rules but no implication (Minimum or AlgebraicProduct)"});
    }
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
        out.push_back({rs.line, 0, "rule '" + rs.text + "' uses 'and' but the " + who +
                                       " has no conjunction"});
      }
      if (r->uses_or && !b.disjunction) {
        out.push_back({rs.line, 0, "rule '" + rs.text + "' uses 'or' but the " + who +
                                       " has no disjunction"});
      }
      for (const auto& c : r->consequents) {
        concluded[c.output] = true;
        if (!spec.outputs[c.output].aggregation) {
          out.push_back({rs.line, 0, "output variable '" + spec.outputs[c.output].name +
                                         "' has no aggregation (Maximum or AlgebraicSum)"});
        }
      }
    }
  }
  if (rules == 0) out.push_back({0, 0, "the engine has no rules"});
  for (size_t i = 0; i < spec.outputs.size(); ++i) {
    if (!concluded[i] && rules > 0) {
      out.push_back({spec.outputs[i].line, 0,
                     "output variable '" + spec.outputs[i].name + "' is not concluded by any rule"});
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
  return out;
}

Result<Engine> Engine::build(EngineSpec spec, const BuildOptions& o) {
  if (o.trace_samples < 2) return makeError("trace_samples must be at least 2");
  const auto problems = check(spec, o);
  if (!problems.empty()) {
    return makeError(joinDiagnostics(problems));
  }
  Engine e;
  e.options_ = o;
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
      block.rules.push_back(std::move(r));
      ++e.rules_;
    }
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

void Workspace::prepare(const Engine& e) {
  input_degree_.assign(e.input_terms_, 0.0);
  term_max_min_.assign(e.output_terms_, 0.0);
  term_max_prod_.assign(e.output_terms_, 0.0);
  rule_firing_.assign(e.rules_, 0.0);
  per_output_.resize(e.spec_.outputs.size());
  size_t most = 0;
  for (size_t o = 0; o < per_output_.size(); ++o) {
    const size_t n = e.consequents_ + 2 * e.spec_.outputs[o].terms.size();
    per_output_[o].clear();
    per_output_[o].reserve(n);
    most = std::max(most, 2 * e.spec_.outputs[o].terms.size());
  }
  scratch_.reserve(most);
}

double Engine::antecedent(const Rule& r, int node, const RuleBlockSpec& b,
                          const Workspace& ws) const {
  const RuleNode& n = r.nodes[node];
  switch (n.kind) {
    case RuleNode::Kind::And:
      return apply(*b.conjunction, antecedent(r, n.left, b, ws), antecedent(r, n.right, b, ws));
    case RuleNode::Kind::Or:
      return apply(*b.disjunction, antecedent(r, n.left, b, ws), antecedent(r, n.right, b, ws));
    case RuleNode::Kind::Proposition: break;
  }
  const Proposition& p = n.proposition;
  double d = p.term >= 0 ? ws.input_degree_[input_offset_[p.variable] + p.term] : 1.0;
  for (auto h = p.hedges.rbegin(); h != p.hedges.rend(); ++h) d = apply(*h, d);
  return d;
}

void Engine::evaluate(std::span<const double> inputs, std::span<double> outputs, Workspace& ws,
                      FuzzyTrace* trace) const {
  assert(inputs.size() == spec_.inputs.size() && outputs.size() == spec_.outputs.size());
  bool fits = ws.input_degree_.size() == input_terms_ && ws.term_max_min_.size() == output_terms_ &&
              ws.rule_firing_.size() == rules_ && ws.per_output_.size() == spec_.outputs.size();
  for (size_t o = 0; fits && o < ws.per_output_.size(); ++o) {
    fits = ws.per_output_[o].capacity() >= consequents_ + 2 * spec_.outputs[o].terms.size();
  }
  if (!fits) ws.prepare(*this);
  if (trace) {
    trace->inputs.resize(spec_.inputs.size());
    trace->outputs.resize(spec_.outputs.size());
    trace->rules.resize(rules_);
  }

  // 1. Fuzzify.
  for (size_t i = 0; i < spec_.inputs.size(); ++i) {
    const InputVariable& v = spec_.inputs[i];
    const double raw = inputs[i];
    const bool nan = std::isnan(raw);
    const bool in_range = !nan && raw >= v.minimum && raw <= v.maximum;
    const double x = (!nan && v.lock_range) ? std::clamp(raw, v.minimum, v.maximum) : raw;
    double* deg = ws.input_degree_.data() + input_offset_[i];
    for (size_t t = 0; t < v.terms.size(); ++t) {
      deg[t] = (nan || !v.enabled) ? 0.0 : v.terms[t].membership(x);
    }
    if (trace) {
      InputTrace& it = trace->inputs[i];
      it.variable = v.name;
      it.value = raw;
      it.in_range = in_range;
      it.used = x;
      it.terms.resize(v.terms.size());
      for (size_t t = 0; t < v.terms.size(); ++t) {
        it.terms[t].term = v.terms[t].name;  // assigned in place: keeps the string's buffer
        it.terms[t].degree = deg[t];
      }
    }
  }

  // 2. Fire the rules and collect the activated consequents.
  std::fill(ws.term_max_min_.begin(), ws.term_max_min_.end(), 0.0);
  std::fill(ws.term_max_prod_.begin(), ws.term_max_prod_.end(), 0.0);
  for (auto& acts : ws.per_output_) acts.clear();
  size_t ri = 0;
  for (size_t bi = 0; bi < blocks_.size(); ++bi) {
    const RuleBlockSpec& b = spec_.blocks[bi];
    for (const Rule& r : blocks_[bi].rules) {
      const double firing = b.enabled ? r.weight * antecedent(r, r.root, b, ws) : 0.0;
      ws.rule_firing_[ri] = firing;
      if (trace) {
        trace->rules[ri].text = r.text;  // in place (a temporary would reallocate the text)
        trace->rules[ri].firing = firing;
      }
      ++ri;
      if (!(firing > kFiringThreshold)) continue;
      for (const Consequent& c : r.consequents) {
        const OutputVariable& out = spec_.outputs[c.output];
        if (!out.enabled) continue;
        double d = firing;
        for (auto h = c.hedges.rbegin(); h != c.hedges.rend(); ++h) d = apply(*h, d);
        if (*out.aggregation == SNorm::Maximum) {
          // max_r impl(T, w_r) = impl(T, max_r w_r) for both implications: merge per term.
          auto& m = *b.implication == TNorm::Minimum ? ws.term_max_min_ : ws.term_max_prod_;
          double& slot = m[output_offset_[c.output] + c.term];
          slot = std::max(slot, d);
        } else {
          ws.per_output_[c.output].push_back({&out.terms[c.term], d, *b.implication});
        }
      }
    }
  }

  // 3. Aggregate and defuzzify.
  for (size_t o = 0; o < spec_.outputs.size(); ++o) {
    const OutputVariable& out = spec_.outputs[o];
    auto& acts = ws.per_output_[o];
    if (out.aggregation == SNorm::Maximum) {
      for (size_t t = 0; t < out.terms.size(); ++t) {
        const size_t k = output_offset_[o] + t;
        if (ws.term_max_min_[k] > 0) acts.push_back({&out.terms[t], ws.term_max_min_[k], TNorm::Minimum});
        if (ws.term_max_prod_[k] > 0) acts.push_back({&out.terms[t], ws.term_max_prod_[k], TNorm::AlgebraicProduct});
      }
    }
    double value = kNaN;
    if (out.enabled && !acts.empty()) {
      const SNorm agg = out.aggregation.value_or(SNorm::Maximum);
      if (out.defuzzifier.type == DefuzzifierType::Centroid && options_.exact_centroid &&
          exactCentroidApplies(acts, agg)) {
        value = exactCentroid(acts, out.minimum, out.maximum, ws.scratch_);
      } else {
        value = sampledDefuzzify(out.defuzzifier, acts, agg, out.minimum, out.maximum);
      }
    }
    // No rule fired, or the activated set has no area inside the range: the default.
    if (out.enabled && std::isnan(value)) value = out.default_value;
    if (out.lock_range && !std::isnan(value)) value = std::clamp(value, out.minimum, out.maximum);
    outputs[o] = value;
    if (trace) {
      OutputTrace& ot = trace->outputs[o];
      ot.variable = out.name;
      ot.minimum = out.minimum;
      ot.maximum = out.maximum;
      ot.crisp = value;
      ot.clipped.resize(out.terms.size());
      for (size_t t = 0; t < out.terms.size(); ++t) {
        ot.clipped[t].term = out.terms[t].name;
        ot.clipped[t].degree = 0.0;
      }
      for (const Activation& a : acts) {
        const size_t t = static_cast<size_t>(a.term - out.terms.data());
        ot.clipped[t].degree = std::max(ot.clipped[t].degree, a.degree);
      }
      const int n = options_.trace_samples;
      ot.aggregated.resize(n);
      const SNorm agg = out.aggregation.value_or(SNorm::Maximum);
      for (int i = 0; i < n; ++i) {
        const double x = out.minimum + (out.maximum - out.minimum) * i / (n - 1);
        ot.aggregated[i] = static_cast<float>(aggregatedMembership(acts, agg, x));
      }
    }
  }
}

}  // namespace heed::core::fuzzy
