#include "widgets/spec_diff.h"

#include <QString>

#include "core/fuzzy/fll/fll_exporter.h"

namespace heed::widgets {

namespace fz = core::fuzzy;

int variableCount(const fz::EngineSpec& spec) {
  return static_cast<int>(spec.inputs.size() + spec.outputs.size());
}

bool isOutput(const fz::EngineSpec& spec, int v) {
  return v >= static_cast<int>(spec.inputs.size());
}

namespace {
size_t outIndex(const fz::EngineSpec& spec, int v) { return size_t(v) - spec.inputs.size(); }
std::string formulaOf(const fz::Term& t) {
  const auto* f = std::get_if<fz::Function>(&t.shape);
  return f ? f->formula.text() : std::string();
}
}  // namespace

const std::string& variableName(const fz::EngineSpec& spec, int v) {
  return isOutput(spec, v) ? spec.outputs[outIndex(spec, v)].name : spec.inputs[size_t(v)].name;
}

double variableMinimum(const fz::EngineSpec& spec, int v) {
  return isOutput(spec, v) ? spec.outputs[outIndex(spec, v)].minimum
                           : spec.inputs[size_t(v)].minimum;
}

double variableMaximum(const fz::EngineSpec& spec, int v) {
  return isOutput(spec, v) ? spec.outputs[outIndex(spec, v)].maximum
                           : spec.inputs[size_t(v)].maximum;
}

const std::vector<fz::Term>& termsOf(const fz::EngineSpec& spec, int v) {
  return isOutput(spec, v) ? spec.outputs[outIndex(spec, v)].terms : spec.inputs[size_t(v)].terms;
}

std::vector<fz::Term>& termsOf(fz::EngineSpec& spec, int v) {
  return isOutput(spec, v) ? spec.outputs[outIndex(spec, v)].terms : spec.inputs[size_t(v)].terms;
}

bool sameStructure(const fz::EngineSpec& a, const fz::EngineSpec& b) {
  if (a.name != b.name || a.inputs.size() != b.inputs.size() ||
      a.outputs.size() != b.outputs.size() || a.blocks.size() != b.blocks.size())
    return false;
  for (int v = 0; v < variableCount(a); ++v) {
    if (variableName(a, v) != variableName(b, v) ||
        variableMinimum(a, v) != variableMinimum(b, v) ||
        variableMaximum(a, v) != variableMaximum(b, v))
      return false;
    const auto &ta = termsOf(a, v), &tb = termsOf(b, v);
    if (ta.size() != tb.size()) return false;
    for (size_t i = 0; i < ta.size(); ++i)
      if (ta[i].name != tb[i].name || std::string(ta[i].typeName()) != tb[i].typeName())
        return false;
  }
  for (size_t k = 0; k < a.blocks.size(); ++k) {
    const auto &ra = a.blocks[k].rules, &rb = b.blocks[k].rules;
    if (ra.size() != rb.size()) return false;
    for (size_t i = 0; i < ra.size(); ++i)
      if (ra[i].text != rb[i].text) return false;
  }
  // Everything else (norms, defuzzifier, flags) compared through the exported text, with
  // the term parameters of `b` put into `a` so that only they may differ.
  fz::EngineSpec a2 = a;
  for (int v = 0; v < variableCount(a); ++v) termsOf(a2, v) = termsOf(b, v);
  return fz::exportFll(a2) == fz::exportFll(b);
}

std::vector<TermChange> changedTerms(const fz::EngineSpec& from, const fz::EngineSpec& to) {
  std::vector<TermChange> out;
  for (int v = 0; v < variableCount(to) && v < variableCount(from); ++v) {
    const auto &tf = termsOf(from, v), &tt = termsOf(to, v);
    for (size_t i = 0; i < tt.size() && i < tf.size(); ++i) {
      const std::string formula = formulaOf(tt[i]);
      if (tf[i].parameters() != tt[i].parameters() || formulaOf(tf[i]) != formula)
        out.push_back({variableName(to, v), tt[i].name, tt[i].parameters(), formula});
    }
  }
  return out;
}

bool sameSpec(const fz::EngineSpec& a, const fz::EngineSpec& b) {
  return fz::exportFll(a) == fz::exportFll(b);
}

std::vector<QString> parameterNames(const fz::Term& term) {
  std::vector<QString> names;
  for (const auto& p : term.parameterInfo()) names.push_back(QString::fromStdString(p.name));
  return names;
}

}  // namespace heed::widgets
