#include "core/fuzzy/number_text.h"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace heed::core::fuzzy {

bool parseFuzzyNumber(std::string t, double& v) {
  if (!t.empty() && t[0] == '+') t.erase(0, 1);
  if (t.empty()) return false;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  return ec == std::errc() && p == t.data() + t.size();
}

}  // namespace heed::core::fuzzy
