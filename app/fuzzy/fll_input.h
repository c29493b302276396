#pragma once
// What heed-fuzzy's commands share: loading an engine (FLL, or MATLAB .fis by its extension)
// with a readable error, and reading
// and printing numbers the way the CSV input and the traces use them. Plain functions.
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/fuzzy/engine.h"

namespace heed::app::fuzzy {

// True for a path ending in .fis: read as MATLAB FIS, anything else as FLL.
bool isFis(const std::string& path);
core::Result<core::fuzzy::Engine> loadEngine(const std::string& path);

// Cells of one input row: comma, semicolon, tab or space separated.
std::vector<std::string> splitRow(const std::string& line);
// The whole of `s` as a number.
bool toNumber(const std::string& s, double& v);
// %.9g
std::string formatValue(double v);

}  // namespace heed::app::fuzzy
