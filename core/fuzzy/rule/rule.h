#pragma once
// A compiled Mamdani rule "if <antecedent> then <consequents> [with weight]": the antecedent
// as a small expression tree over term indices, the consequents as (output, term, hedges).
// Plain value; evaluation is pure.
#include <string>
#include <vector>

#include "core/fuzzy/rule/hedge.h"

namespace heed::core::fuzzy {

struct Proposition {
  int variable = -1;    // input variable index, or output index when `output`
  bool output = false;  // an output variable: its degree so far (chained rules)
  // Set by Engine::build: the flattened index of (variable, term) among the input (or
  // output) terms, and whether the variable is disabled (the proposition is then 0).
  int slot = -1;
  bool disabled = false;
  int term = -1;              // term index; -1 for "is any"
  std::vector<Hedge> hedges;  // as written, left to right; applied right to left
};

struct RuleNode {
  enum class Kind { Proposition, And, Or };
  Kind kind = Kind::Proposition;
  int left = -1, right = -1;  // children (And/Or)
  Proposition proposition;
};

struct Consequent {
  int output = -1;
  int term = -1;
  int slot = -1;  // set by Engine::build: flattened index among the output terms
  std::vector<Hedge> hedges;
};

struct Rule {
  std::string text;  // as written in FLL (trimmed)
  double weight = 1.0;
  std::vector<RuleNode> nodes;  // antecedent tree
  int root = -1;
  std::vector<Consequent> consequents;
  bool uses_and = false, uses_or = false;
  int line = 0;
};

}  // namespace heed::core::fuzzy
