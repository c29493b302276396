#pragma once
// Helpers over a fuzzy EngineSpec for the membership editor: its variables addressed by one
// index (inputs first, then outputs), and what changed between two specs — term parameters
// only (sent as SetTerm edits) or more (sent as a whole system). Pure; any thread.
#include <string>
#include <vector>

#include <QString>

#include "core/fuzzy/engine_spec.h"

namespace heed::widgets {

int variableCount(const core::fuzzy::EngineSpec& spec);
bool isOutput(const core::fuzzy::EngineSpec& spec, int variable);
const std::string& variableName(const core::fuzzy::EngineSpec& spec, int variable);
double variableMinimum(const core::fuzzy::EngineSpec& spec, int variable);
double variableMaximum(const core::fuzzy::EngineSpec& spec, int variable);
const std::vector<core::fuzzy::Term>& termsOf(const core::fuzzy::EngineSpec& spec, int variable);
std::vector<core::fuzzy::Term>& termsOf(core::fuzzy::EngineSpec& spec, int variable);

struct TermChange {
  std::string variable, term;
  std::vector<double> parameters;  // the new ones, as Term::parameters() orders them
  std::string formula;             // a Function's new formula (it has no parameters)
};

// Same variables (names, ranges, flags), same terms (names, types), same rules: only term
// parameters may differ.
bool sameStructure(const core::fuzzy::EngineSpec& a, const core::fuzzy::EngineSpec& b);
// The terms whose parameters differ from `from` to `to` (call only when sameStructure).
std::vector<TermChange> changedTerms(const core::fuzzy::EngineSpec& from,
                                     const core::fuzzy::EngineSpec& to);
bool sameSpec(const core::fuzzy::EngineSpec& a, const core::fuzzy::EngineSpec& b);

// The names of a term type's parameters ("a", "b", … / "mean", "sd" …), height last.
std::vector<QString> parameterNames(const core::fuzzy::Term& term);

}  // namespace heed::widgets
