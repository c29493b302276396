// Engine::evaluate: fuzzify, fire the rule blocks by their activation methods, defuzzify —
// in fuzzylite 6's order, so chained outputs, lock-previous and Function terms agree with it.
#include "core/fuzzy/engine.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "core/fuzzy/tolerance.h"

namespace heed::core::fuzzy {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A rule triggers its consequents only when it fires above fuzzylite's macheps (1e-6), as in
// fuzzylite 6 (Rule::trigger uses Op::isGt(degree, 0)); otherwise a sigmoid tail of 1e-8
// turned into 1e-4 by a consequent's `somewhat` would activate a set fuzzylite leaves empty.
constexpr double kFiringThreshold = 1e-6;

bool fires(double d) { return d > kFiringThreshold; }

bool compare(ActivationMethod::Comparison c, double a, double t) {
  using C = ActivationMethod::Comparison;
  switch (c) {
    case C::Less:
      return tol::lt(a, t);
    case C::LessOrEqual:
      return tol::le(a, t);
    case C::Equal:
      return tol::eq(a, t);
    case C::NotEqual:
      return !tol::eq(a, t);
    case C::GreaterOrEqual:
      return tol::ge(a, t);
    case C::Greater:
      return tol::gt(a, t);
  }
  return false;
}

}  // namespace

void Workspace::prepare(const Engine& e) {
  input_value_.assign(e.spec_.inputs.size(), kNaN);
  output_value_.assign(e.spec_.outputs.size(), kNaN);
  previous_value_.assign(e.spec_.outputs.size(), kNaN);
  term_degree_.assign(e.output_terms_, 0.0);
  order_.clear();
  order_.reserve(e.most_rules_);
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
    most = std::max(most, n);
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
    case RuleNode::Kind::Proposition:
      break;
  }
  const Proposition& p = n.proposition;
  if (p.disabled) return 0.0;  // as fuzzylite: before any hedge
  double d = p.slot < 0 ? 1.0 : (p.output ? ws.term_degree_[p.slot] : ws.input_degree_[p.slot]);
  for (auto h = p.hedges.rbegin(); h != p.hedges.rend(); ++h) d = apply(*h, d);
  return d;
}

void Engine::trigger(const Rule& r, double firing, const RuleBlockSpec& b, Workspace& ws) const {
  if (!fires(firing)) return;
  for (const Consequent& c : r.consequents) {
    const OutputVariable& out = spec_.outputs[c.output];
    if (!out.enabled) continue;
    double d = firing;
    for (auto h = c.hedges.rbegin(); h != c.hedges.rend(); ++h) d = apply(*h, d);
    const size_t k = static_cast<size_t>(c.slot);
    if (chained_) {  // what a later antecedent on this output reads
      ws.term_degree_[k] =
          out.aggregation ? apply(*out.aggregation, ws.term_degree_[k], d) : ws.term_degree_[k] + d;
    }
    const TNorm impl = b.implication.value_or(TNorm::AlgebraicProduct);
    if (out.defuzzifier.integral() && out.aggregation == SNorm::Maximum &&
        (impl == TNorm::Minimum || impl == TNorm::AlgebraicProduct)) {
      // max_r impl(T, w_r) = impl(T, max_r w_r) for both implications: merge per term.
      auto& m = impl == TNorm::Minimum ? ws.term_max_min_ : ws.term_max_prod_;
      m[k] = std::max(m[k], d);
    } else {
      ws.per_output_[c.output].push_back({&out.terms[c.term], d, impl});
    }
  }
}

void Engine::fireBlock(size_t bi, size_t first, Workspace& ws, FuzzyTrace* trace) const {
  using Kind = ActivationMethod::Kind;
  const RuleBlockSpec& b = spec_.blocks[bi];
  const auto& rules = blocks_[bi].rules;
  const ActivationMethod& a = b.activation;
  double* firing = ws.rule_firing_.data() + first;
  const size_t n = rules.size();
  for (size_t k = 0; k < n; ++k) {
    const Rule& r = rules[k];
    firing[k] = b.enabled ? r.weight * antecedent(r, r.root, b, ws) : 0.0;
    // General fires each rule before the next is evaluated (a later rule may read an output
    // an earlier one concluded); the other methods choose among all degrees first.
    if (b.enabled && a.kind == Kind::General && fires(firing[k])) trigger(r, firing[k], b, ws);
  }
  if (b.enabled) {
    switch (a.kind) {
      case Kind::General:
        break;
      case Kind::Proportional: {
        double sum = 0;
        for (size_t k = 0; k < n; ++k) sum += firing[k];
        for (size_t k = 0; k < n; ++k) {
          firing[k] = sum > 0 ? firing[k] / sum : 0.0;
          trigger(rules[k], firing[k], b, ws);
        }
        break;
      }
      case Kind::Threshold:
        for (size_t k = 0; k < n; ++k) {
          if (compare(a.comparison, firing[k], a.threshold)) trigger(rules[k], firing[k], b, ws);
        }
        break;
      case Kind::First:
      case Kind::Last: {
        int done = 0;
        for (size_t i = 0; i < n && done < a.rules; ++i) {
          const size_t k = a.kind == Kind::First ? i : n - 1 - i;
          if (tol::gt(firing[k], 0.0) && tol::ge(firing[k], a.threshold)) {
            trigger(rules[k], firing[k], b, ws);
            ++done;
          }
        }
        break;
      }
      case Kind::Highest:
      case Kind::Lowest: {
        ws.order_.clear();
        for (size_t k = 0; k < n; ++k) {
          if (tol::gt(firing[k], 0.0)) ws.order_.emplace_back(firing[k], static_cast<int>(k));
        }
        const bool high = a.kind == Kind::Highest;
        std::stable_sort(ws.order_.begin(), ws.order_.end(), [high](const auto& x, const auto& y) {
          return high ? x.first > y.first : x.first < y.first;
        });
        const size_t take = std::min(ws.order_.size(), static_cast<size_t>(a.rules));
        for (size_t i = 0; i < take; ++i) {
          trigger(rules[ws.order_[i].second], ws.order_[i].first, b, ws);
        }
        break;
      }
    }
  }
  if (trace) {
    for (size_t k = 0; k < n; ++k) {
      trace->rules[first + k].text = rules[k].text;  // in place (a temporary would reallocate)
      trace->rules[first + k].firing = firing[k];
    }
  }
}

void Engine::fuzzify(std::span<const double> inputs, Workspace& ws, FuzzyTrace* trace) const {
  for (size_t i = 0; i < spec_.inputs.size(); ++i) {
    const InputVariable& v = spec_.inputs[i];
    const double raw = inputs[i];
    const bool nan = std::isnan(raw);
    ws.input_value_[i] = (!nan && v.lock_range) ? std::clamp(raw, v.minimum, v.maximum) : raw;
  }
  const TermContext ctx{ws.input_value_, ws.output_value_};
  for (size_t i = 0; i < spec_.inputs.size(); ++i) {
    const InputVariable& v = spec_.inputs[i];
    const double raw = inputs[i];
    const double x = ws.input_value_[i];
    const bool nan = std::isnan(raw);
    double* deg = ws.input_degree_.data() + input_offset_[i];
    for (size_t t = 0; t < v.terms.size(); ++t) {
      deg[t] = (nan || !v.enabled) ? 0.0 : v.terms[t].membership(x, &ctx);
    }
    if (trace) {
      InputTrace& it = trace->inputs[i];
      it.variable = v.name;
      it.value = raw;
      it.in_range = !nan && raw >= v.minimum && raw <= v.maximum;
      it.used = x;
      it.terms.resize(v.terms.size());
      for (size_t t = 0; t < v.terms.size(); ++t) {
        it.terms[t].term = v.terms[t].name;  // assigned in place: keeps the string's buffer
        it.terms[t].degree = deg[t];
      }
    }
  }
}

double Engine::defuzzify(size_t o, Workspace& ws, bool trace) const {
  ws.scratch_.record = false;  // set below when an exact integration keeps its pieces
  const OutputVariable& out = spec_.outputs[o];
  auto& acts = ws.per_output_[o];
  for (size_t t = 0; t < out.terms.size(); ++t) {
    const size_t k = output_offset_[o] + t;
    if (ws.term_max_min_[k] > 0)
      acts.push_back({&out.terms[t], ws.term_max_min_[k], TNorm::Minimum});
    if (ws.term_max_prod_[k] > 0)
      acts.push_back({&out.terms[t], ws.term_max_prod_[k], TNorm::AlgebraicProduct});
  }
  if (!out.enabled) return kNaN;
  if (std::isfinite(ws.output_value_[o])) ws.previous_value_[o] = ws.output_value_[o];
  const TermContext ctx{ws.input_value_, ws.output_value_};
  double value = kNaN;
  if (acts.empty()) {
    // No rule fired: the previous value under lock-previous, else the default.
    value = out.lock_previous && !std::isnan(ws.previous_value_[o]) ? ws.previous_value_[o]
                                                                    : out.default_value;
  } else {
    if (!out.defuzzifier.integral()) {
      value = weightedDefuzzify(out.defuzzifier, acts, out.minimum, out.maximum, &ctx);
    } else {
      const SNorm agg = out.aggregation.value_or(SNorm::Maximum);
      const DefuzzifierType type = out.defuzzifier.type;
      const bool exact = options_.exact_integration && exactCentroidApplies(acts, agg) &&
                         (type == DefuzzifierType::Centroid || type == DefuzzifierType::Bisector);
      ws.scratch_.record = trace && exact;
      if (exact && type == DefuzzifierType::Centroid) {
        value = exactCentroid(acts, out.minimum, out.maximum, ws.scratch_);
      } else if (exact && type == DefuzzifierType::Bisector) {
        value = exactBisector(acts, out.minimum, out.maximum, ws.scratch_);
      } else {
        value = sampledDefuzzify(out.defuzzifier, acts, agg, out.minimum, out.maximum, &ctx);
      }
    }
    // The activated set has no area inside the range (or weights summing to 0): the default.
    if (std::isnan(value)) value = out.default_value;
  }
  if (out.lock_range && !std::isnan(value)) value = std::clamp(value, out.minimum, out.maximum);
  ws.output_value_[o] = value;
  return value;
}

void Engine::traceOutput(size_t o, double value, const Workspace& ws, FuzzyTrace& trace) const {
  const OutputVariable& out = spec_.outputs[o];
  const auto& acts = ws.per_output_[o];
  OutputTrace& ot = trace.outputs[o];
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
  ot.aggregated.resize(static_cast<size_t>(options_.trace_samples));
  if (!out.defuzzifier.integral()) {
    // A weighted output has no fuzzy set to draw: its activations are points (z, w).
    std::fill(ot.aggregated.begin(), ot.aggregated.end(), 0.0f);
    return;
  }
  const TermContext ctx{ws.input_value_, ws.output_value_};
  sampleAggregated(acts, out.aggregation.value_or(SNorm::Maximum), out.minimum, out.maximum,
                   ot.aggregated, &ctx, ws.scratch_.record ? &ws.scratch_ : nullptr);
}

void Engine::evaluate(std::span<const double> inputs, std::span<double> outputs, Workspace& ws,
                      FuzzyTrace* trace) const {
  assert(inputs.size() == spec_.inputs.size() && outputs.size() == spec_.outputs.size());
  bool fits = ws.input_degree_.size() == input_terms_ && ws.term_max_min_.size() == output_terms_ &&
              ws.rule_firing_.size() == rules_ && ws.per_output_.size() == spec_.outputs.size() &&
              ws.input_value_.size() == spec_.inputs.size() && ws.order_.capacity() >= most_rules_;
  for (size_t o = 0; fits && o < ws.per_output_.size(); ++o) {
    fits = ws.per_output_[o].capacity() >= consequents_ + 2 * spec_.outputs[o].terms.size();
  }
  if (!fits) ws.prepare(*this);
  if (trace) {
    trace->inputs.resize(spec_.inputs.size());
    trace->outputs.resize(spec_.outputs.size());
    trace->rules.resize(rules_);
  }
  fuzzify(inputs, ws, trace);
  std::fill(ws.term_max_min_.begin(), ws.term_max_min_.end(), 0.0);
  std::fill(ws.term_max_prod_.begin(), ws.term_max_prod_.end(), 0.0);
  if (chained_) std::fill(ws.term_degree_.begin(), ws.term_degree_.end(), 0.0);
  for (auto& acts : ws.per_output_) acts.clear();
  size_t first = 0;
  for (size_t bi = 0; bi < blocks_.size(); ++bi) {
    fireBlock(bi, first, ws, trace);
    first += blocks_[bi].rules.size();
  }
  for (size_t o = 0; o < spec_.outputs.size(); ++o) {
    outputs[o] = defuzzify(o, ws, trace != nullptr);
    if (trace) traceOutput(o, outputs[o], ws, *trace);
  }
}

}  // namespace heed::core::fuzzy
