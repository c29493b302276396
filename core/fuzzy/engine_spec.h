#pragma once
// What an FLL file says: variables, terms, rule blocks with their rules as text. The source of
// truth that edits change and the exporter writes; Engine::build compiles and validates it.
// Plain copyable value.
#include <optional>
#include <string>
#include <vector>

#include "core/fuzzy/norm/norm.h"
#include "core/fuzzy/variable.h"

namespace heed::core::fuzzy {

struct RuleSpec {
  std::string text;
  int line = 0;    // FLL source line (0 = not from a file)
  int column = 1;  // column where the rule text starts on that line
};

struct RuleBlockSpec {
  std::string name, description;
  bool enabled = true;
  std::optional<TNorm> conjunction;    // none: the rules may not use 'and'
  std::optional<SNorm> disjunction;    // none: the rules may not use 'or'
  std::optional<TNorm> implication;    // none: the block may have no rules
  std::string activation = "General";  // the only activation method supported
  std::vector<RuleSpec> rules;
  int line = 0;
};

struct EngineSpec {
  std::string name, description;
  std::vector<InputVariable> inputs;
  std::vector<OutputVariable> outputs;
  std::vector<RuleBlockSpec> blocks;

  const InputVariable* input(const std::string& n) const;
  const OutputVariable* output(const std::string& n) const;
};

// A problem found in an FLL text or an engine: where (1-based line and column; 0 = unknown)
// and what.
struct Diagnostic {
  int line = 0, column = 0;
  std::string message;
  std::string toString() const;  // "line 12, column 5: …"
};

// One diagnostic per line.
std::string joinDiagnostics(const std::vector<Diagnostic>& problems);

}  // namespace heed::core::fuzzy
