#pragma once
// What an FLL file says: variables, terms, rule blocks with their rules as text. The source of
// truth that edits change and the exporter writes; Engine::build compiles and validates it.
// Plain copyable value.
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/fuzzy/norm/norm.h"
#include "core/fuzzy/variable.h"

namespace heed::core::fuzzy {

struct RuleSpec {
  std::string text;
  int line = 0;    // FLL source line (0 = not from a file)
  int column = 1;  // column where the rule text starts on that line
};

// How a rule block fires its rules (fuzzylite 6's activation methods). General: every rule in
// order, each seeing what the rules before it concluded. Proportional: degrees divided by
// their sum. Threshold: the rules whose degree compares true with the threshold. First /
// Last: the first / last `rules` rules (in order / from the end) whose degree is > 0 and
// ≥ threshold. Highest / Lowest: the `rules` rules of highest / lowest degree > 0.
struct ActivationMethod {
  enum class Kind { General, Proportional, Threshold, First, Last, Highest, Lowest };
  enum class Comparison { Less, LessOrEqual, Equal, NotEqual, GreaterOrEqual, Greater };
  Kind kind = Kind::General;
  int rules = 1;                                       // First, Last, Highest, Lowest
  double threshold = 0.0;                              // Threshold, First, Last
  Comparison comparison = Comparison::GreaterOrEqual;  // Threshold
};
const char* toString(ActivationMethod::Kind k);
const char* toString(ActivationMethod::Comparison c);  // "<", "<=", "==", "!=", ">=", ">"
// FLL text of a method: "General", "Threshold >= 0.5", "First 1 0", "Highest 2" …
std::string toFll(const ActivationMethod& a);
// Parses the value of `activation:`; the message names what is wrong.
Result<ActivationMethod> parseActivation(const std::string& text);

struct RuleBlockSpec {
  std::string name, description;
  bool enabled = true;
  std::optional<TNorm> conjunction;  // none: the rules may not use 'and'
  std::optional<SNorm> disjunction;  // none: the rules may not use 'or'
  std::optional<TNorm> implication;  // none: the block may have no rules
  ActivationMethod activation;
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
