#include "core/fuzzy/fis/fis_line.h"

#include "core/fuzzy/number_text.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

namespace heed::core::fuzzy::fis {

bool near(double a, double b) { return a == b || std::abs(a - b) < kTolerance; }
bool space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && space(s[b])) ++b;
  while (e > b && space(s[e - 1])) --e;
  return s.substr(b, e - b);
}

std::string quoted(const std::string& s) {
  return "'" + (s.size() > 60 ? s.substr(0, 57) + "..." : s) + "'";
}

std::string numberText(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

bool parseNumber(std::string t, double& v) { return parseFuzzyNumber(std::move(t), v); }

std::string validName(const std::string& s) {
  if (trim(s).empty()) return "unnamed";
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '.' || std::isalnum(static_cast<unsigned char>(c))) out += c;
  }
  return out;
}

int Line::column(size_t i) const {
  if (i < columns.size()) return columns[i];
  return columns.empty() ? 1 : columns.back() + 1;
}

std::optional<Line> clean(const std::string& raw, int number) {
  const size_t end = std::min({raw.find("//"), raw.find('#'), raw.size()});
  size_t first = 0;
  while (first < end && space(raw[first])) ++first;
  if (first == end || raw[first] == '%') return std::nullopt;  // blank or a comment
  Line l{number, {}, {}};
  for (size_t i = first; i < end; ++i) {
    if (raw[i] == '\'' || (l.text.empty() && space(raw[i]))) continue;
    l.text.push_back(raw[i]);
    l.columns.push_back(static_cast<int>(i) + 1);
  }
  while (!l.text.empty() && space(l.text.back())) {
    l.text.pop_back();
    l.columns.pop_back();
  }
  if (l.text.empty()) return std::nullopt;
  return l;
}

std::vector<Word> words(const Line& l, size_t begin, size_t end, bool brackets) {
  std::vector<Word> out;
  end = std::min(end, l.text.size());
  auto separator = [&](char c) { return space(c) || (brackets && (c == '[' || c == ']')); };
  for (size_t i = begin; i < end;) {
    if (separator(l.text[i])) {
      ++i;
      continue;
    }
    const size_t b = i;
    while (i < end && !separator(l.text[i])) ++i;
    out.push_back({l.text.substr(b, i - b), l.column(b)});
  }
  return out;
}

}  // namespace heed::core::fuzzy::fis
