#pragma once
// A compiled, validated fuzzy engine (core/README.md §9) — Mamdani, Takagi-Sugeno, Tsukamoto or a
// mix, as fuzzylite 6 evaluates them: evaluates crisp inputs to crisp outputs and, on request, a
// FuzzyTrace. Immutable once built: edits build a new Engine (FuzzySystem publishes them).
// Evaluation is const and thread-safe; its scratch memory and its state (the output values
// of the previous call, which lock-previous and Function terms read) live in a per-caller
// Workspace, so evaluating without a trace allocates nothing once the Workspace has been
// prepared for the engine (the first call with it does that).
#include <span>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/fuzzy/defuzzifier/defuzzifier.h"
#include "core/fuzzy/engine_spec.h"
#include "core/fuzzy/fuzzy_trace.h"
#include "core/fuzzy/rule/rule.h"

namespace heed::core::fuzzy {

struct BuildOptions {
  // Live edits require every vertex / centre inside its variable's range; files written by
  // fuzzylite may put vertices outside, so importing alone does not.
  bool require_inside_range = false;
  // Exact integration of piecewise-linear centroids and bisectors (see defuzzifier.h); false forces
  // fuzzylite's midpoint rule at the file's resolution everywhere.
  bool exact_integration = true;
  int trace_samples = 101;  // points of the aggregated set in a trace
};

class Engine;

// Per-caller scratch memory of Engine::evaluate. Not thread-safe: one per thread.
class Workspace {
 public:
  Workspace() = default;
  explicit Workspace(const Engine& engine) { prepare(engine); }
  void prepare(const Engine& engine);  // grows the buffers for this engine (allocates)

 private:
  friend class Engine;
  std::vector<double> input_value_;     // per input: the value the terms see
  std::vector<double> output_value_;    // per output: the last value (persists across calls)
  std::vector<double> previous_value_;  // per output: the last finite value (lock-previous)
  std::vector<double> term_degree_;     // per output term: degree concluded so far (chaining)
  std::vector<std::pair<double, int>> order_;  // Highest / Lowest selection
  std::vector<double> input_degree_;           // per input term (flattened)
  std::vector<double> term_max_min_;   // per output term: max degree with Minimum implication
  std::vector<double> term_max_prod_;  // … with AlgebraicProduct implication
  std::vector<double> rule_firing_;    // per rule (flattened over blocks)
  std::vector<std::vector<Activation>> per_output_;  // activations of each output
  CentroidScratch scratch_;
};

class Engine {
 public:
  // Validates and compiles. On failure the message lists every problem, each with its FLL line.
  static Result<Engine> build(EngineSpec spec, const BuildOptions& options = {});
  // Every problem of a spec (empty = buildable).
  static std::vector<Diagnostic> check(const EngineSpec& spec, const BuildOptions& options = {});

  const EngineSpec& spec() const { return spec_; }
  const BuildOptions& options() const { return options_; }
  const std::string& name() const { return spec_.name; }
  size_t inputCount() const { return spec_.inputs.size(); }
  size_t outputCount() const { return spec_.outputs.size(); }
  int inputIndex(const std::string& name) const;   // -1 if unknown
  int outputIndex(const std::string& name) const;  // -1 if unknown
  size_t ruleCount() const;

  // inputs: one value per input variable (spec order); outputs: one per output variable.
  // Mismatched sizes are a programming error (asserted). trace: filled when not null, in
  // place, so a trace reused from the previous call of this engine causes no allocation.
  void evaluate(std::span<const double> inputs, std::span<double> outputs, Workspace& ws,
                FuzzyTrace* trace = nullptr) const;

 private:
  friend class Workspace;
  struct Block {
    std::vector<Rule> rules;
  };
  double antecedent(const Rule& r, int node, const RuleBlockSpec& b, const Workspace& ws) const;
  void fireBlock(size_t block, size_t first_rule, Workspace& ws, FuzzyTrace* trace) const;
  void trigger(const Rule& r, double firing, const RuleBlockSpec& b, Workspace& ws) const;
  void fuzzify(std::span<const double> inputs, Workspace& ws, FuzzyTrace* trace) const;
  // trace: keep the exact integration's pieces for traceOutput to sample.
  double defuzzify(size_t output, Workspace& ws, bool trace) const;
  void traceOutput(size_t output, double value, const Workspace& ws, FuzzyTrace& trace) const;
  static void bindFunctions(EngineSpec& spec);

  EngineSpec spec_;
  BuildOptions options_;
  std::vector<Block> blocks_;          // compiled rules, parallel to spec_.blocks
  std::vector<size_t> input_offset_;   // first flattened term of each input
  std::vector<size_t> output_offset_;  // first flattened term of each output
  size_t input_terms_ = 0, output_terms_ = 0, rules_ = 0, consequents_ = 0, most_rules_ = 0;
  bool chained_ = false;  // some antecedent reads an output variable
};

}  // namespace heed::core::fuzzy
