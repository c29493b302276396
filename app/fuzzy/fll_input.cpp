#include "app/fuzzy/fll_input.h"

#include <cstdio>
#include <cstdlib>

#include "core/fuzzy/fis/fis_importer.h"
#include "core/fuzzy/fll/fll_importer.h"

namespace heed::app::fuzzy {

bool isFis(const std::string& path) {
  return path.size() >= 4 && (path.compare(path.size() - 4, 4, ".fis") == 0 ||
                              path.compare(path.size() - 4, 4, ".FIS") == 0);
}

core::Result<core::fuzzy::Engine> loadEngine(const std::string& path) {
  return isFis(path) ? core::fuzzy::importFisFile(path) : core::fuzzy::importFllFile(path);
}

std::vector<std::string> splitRow(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',' || c == ';' || c == '\t' || c == ' ' || c == '\r') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool toNumber(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && !s.empty();
}

std::string formatValue(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace heed::app::fuzzy
