#pragma once
// Writes an engine as fuzzylite 6's FllExporter does (same keys, order and indentation).
// Numbers use fuzzylite's 3 decimals when that is exact, otherwise the shortest text that
// reads back to the same double, so export → import round-trips bit for bit.
// Stateless; thread-safe.
#include <string>

#include "core/fuzzy/engine_spec.h"

namespace heed::core::fuzzy {

std::string exportFll(const EngineSpec& spec);
std::string formatFllNumber(double v);

}  // namespace heed::core::fuzzy
