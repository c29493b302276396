#pragma once
// Reads MATLAB Fuzzy Logic Toolbox .fis text (and the extensions fuzzylite 6 writes: its extra
// membership functions, norms and hedge codes) into an EngineSpec, as fuzzylite 6's
// FisImporter reads it, collecting every problem with its line and column instead of stopping
// at the first. Stateless; thread-safe.
//
// What it reads, and how it maps to heed:
// - [System]: Name; AndMethod / OrMethod / ImpMethod (the one rule block's conjunction,
//   disjunction, implication; '' = none); AggMethod and DefuzzMethod (every output's
//   aggregation and defuzzifier, resolution 100 as in fuzzylite). MATLAB names (min, prod,
//   max, probor, sum = UnboundedSum, centroid, wtaver …) or fuzzylite's class names. Type and
//   Version are informational, and so are NumRules and NumMFs (fuzzylite 5 wrote stale ones);
//   NumInputs and NumOutputs must match the sections.
// - [InputN] / [OutputN], in file order: Name (reduced to letters, digits, '_' and '.' as
//   fuzzylite does), Range=[min max], NumMFs, MFk='name':'type',[parameters], Enabled; outputs
//   also Default, LockPrevious, LockRange. MATLAB parameter orders become FLL's (gaussmf
//   [sigma mean] → Gaussian mean sigma, gbellmf [a b c] → Bell c a b, sigmf [a c] →
//   Sigmoid c a, gauss2mf, dsigmf, psigmf likewise); one extra parameter is the height
//   (fis_membership.h).
// - [Rules]: `i1 i2 …, o1 o2 … (weight) : connector` becomes FLL rule text (fis_rules.h). A
//   code is the MF number (0 = not used), negative = not, and its fraction a hedge: .01 seldom,
//   .05 somewhat, .2 very, .3 extremely, .4 very very, .99 any (0.99 alone = "is any").
//   Connector 1 = and, 2 = or. Weights are rounded to 3 decimals, as fuzzylite writes them
//   into its rule text. A rule whose input codes are all 0 has no premise: that is how
//   fuzzylite exports a chained rule (premises on output variables), which FIS cannot
//   express. fuzzylite's import drops it; heed skips it too, with a warning.
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/fuzzy/engine.h"
#include "core/fuzzy/engine_spec.h"

namespace heed::core::fuzzy {

struct FisParse {
  EngineSpec spec;
  std::vector<Diagnostic> problems;  // what the text gets wrong; Engine::check finds the rest
  // What the text says that heed reads as fuzzylite does but not as written: a rule with no
  // premise (all input codes 0, how fuzzylite writes a chained rule) is skipped. The engine
  // builds; the chained engine is in the .fll that fuzzylite exported beside the .fis.
  std::vector<Diagnostic> warnings;
};

// Every malformed line is reported; the spec holds what could be read.
FisParse parseFis(const std::string& text);
// Parse and build; warnings alone do not fail it (parseFis shows them). On failure the message
// lists every problem and warning, one per line.
Result<Engine> importFis(const std::string& text, const BuildOptions& options = {});
Result<Engine> importFisFile(const std::string& path, const BuildOptions& options = {});

}  // namespace heed::core::fuzzy
