#pragma once
// Reads fuzzylite's FLL text (fuzzylite 6; fuzzylite 5's `accumulation`/`activation: Minimum`
// spellings too) into an EngineSpec, collecting every problem with its line and column.
// Stateless; thread-safe.
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/fuzzy/engine.h"
#include "core/fuzzy/engine_spec.h"

namespace heed::core::fuzzy {

struct FllParse {
  EngineSpec spec;
  std::vector<Diagnostic> problems;  // syntax problems only; Engine::check finds the rest
};

// Syntax only: every malformed line is reported; the spec holds what could be read.
FllParse parseFll(const std::string& text);
// Syntax and meaning (unknown variables or terms in rules, unordered parameters …), sorted by
// line. Empty = the text builds an engine with these options.
std::vector<Diagnostic> checkFll(const std::string& text, const BuildOptions& options = {});
// Parse and build. On failure the message lists every problem, one per line.
Result<Engine> importFll(const std::string& text, const BuildOptions& options = {});
Result<Engine> importFllFile(const std::string& path, const BuildOptions& options = {});
Result<std::string> readTextFile(const std::string& path);

}  // namespace heed::core::fuzzy
