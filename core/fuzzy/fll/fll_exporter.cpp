#include "core/fuzzy/fll/fll_exporter.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace heed::core::fuzzy {
namespace {

const char* boolText(bool b) { return b ? "true" : "false"; }

template <typename Var>
void writeCommon(std::ostringstream& o, const Var& v) {
  if (!v.description.empty()) o << "  description: " << v.description << "\n";
  o << "  enabled: " << boolText(v.enabled) << "\n";
  o << "  range: " << formatFllNumber(v.minimum) << " " << formatFllNumber(v.maximum) << "\n";
  o << "  lock-range: " << boolText(v.lock_range) << "\n";
}

void writeTerms(std::ostringstream& o, const std::vector<Term>& terms) {
  for (const Term& t : terms) {
    o << "  term: " << t.name << " " << t.typeName();
    if (const auto* f = std::get_if<Function>(&t.shape)) {
      o << " " << f->formula.text();
    } else {
      for (double p : t.parameters()) o << " " << formatFllNumber(p);
    }
    o << "\n";
  }
}

}  // namespace

std::string formatFllNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == 0) return "0.000";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  double back = 0;
  std::from_chars(buf, buf + std::char_traits<char>::length(buf), back);
  if (back == v) return buf;
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

std::string exportFll(const EngineSpec& spec) {
  std::ostringstream o;
  o << "Engine: " << spec.name << "\n";
  if (!spec.description.empty()) o << "  description: " << spec.description << "\n";
  for (const auto& v : spec.inputs) {
    o << "InputVariable: " << v.name << "\n";
    writeCommon(o, v);
    writeTerms(o, v.terms);
  }
  for (const auto& v : spec.outputs) {
    o << "OutputVariable: " << v.name << "\n";
    writeCommon(o, v);
    o << "  aggregation: " << (v.aggregation ? toString(*v.aggregation) : "none") << "\n";
    o << "  defuzzifier: " << toString(v.defuzzifier.type) << " ";
    if (v.defuzzifier.integral())
      o << v.defuzzifier.resolution << "\n";
    else
      o << toString(v.defuzzifier.weighted) << "\n";
    o << "  default: " << formatFllNumber(v.default_value) << "\n";
    o << "  lock-previous: " << boolText(v.lock_previous) << "\n";
    writeTerms(o, v.terms);
  }
  for (const auto& b : spec.blocks) {
    o << "RuleBlock: " << b.name << "\n";
    if (!b.description.empty()) o << "  description: " << b.description << "\n";
    o << "  enabled: " << boolText(b.enabled) << "\n";
    o << "  conjunction: " << (b.conjunction ? toString(*b.conjunction) : "none") << "\n";
    o << "  disjunction: " << (b.disjunction ? toString(*b.disjunction) : "none") << "\n";
    o << "  implication: " << (b.implication ? toString(*b.implication) : "none") << "\n";
    o << "  activation: " << toFll(b.activation) << "\n";
    for (const auto& r : b.rules) o << "  rule: " << r.text << "\n";
  }
  return o.str();
}

}  // namespace heed::core::fuzzy
