#include "app/common/report_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

namespace heed::app {

std::string formatNumber(double value, int decimals) {
  if (!std::isfinite(value)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

std::size_t displayWidth(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++n;
  return n;
}

std::string pad(const std::string& s, std::size_t w, bool right) {
  const std::size_t n = displayWidth(s);
  if (n >= w) return s;
  return right ? std::string(w - n, ' ') + s : s + std::string(w - n, ' ');
}

namespace {

bool looksNumeric(const std::string& s) {
  if (s.empty()) return false;
  const char c = s[0];
  return (c >= '0' && c <= '9') || ((c == '-' || c == '+' || c == '.') && s.size() > 1) ||
         s == "-" || s == "–";
}

bool alignRight(const Cell& cell) { return cell.is_number || looksNumeric(cell.text); }
}  // namespace

void ReportTable::addRow(const std::vector<std::string>& texts) {
  std::vector<Cell> row;
  for (const auto& t : texts) row.push_back(Cell::str(t));
  row.resize(columns.size(), Cell::str(""));
  rows.push_back(std::move(row));
}

void ReportTable::print(std::ostream& os, int indent) const {
  const std::string margin(static_cast<std::size_t>(std::max(indent, 0)), ' ');
  std::vector<std::size_t> w(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) w[c] = displayWidth(columns[c]);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size() && c < w.size(); ++c)
      w[c] = std::max(w[c], displayWidth(row[c].display()));
  auto rule = [&] {
    os << margin;
    for (std::size_t c = 0; c < columns.size(); ++c)
      os << (c ? "  " : "") << std::string(w[c], '-');
    os << "\n";
  };
  if (!title.empty()) os << margin << title << "\n";
  os << margin;
  for (std::size_t c = 0; c < columns.size(); ++c)
    os << (c ? "  " : "") << pad(columns[c], w[c], c > 0);
  os << "\n";
  rule();
  for (const auto& row : rows) {
    if (row.empty()) {
      rule();
      continue;
    }
    os << margin;
    for (std::size_t c = 0; c < row.size() && c < w.size(); ++c)
      os << (c ? "  " : "") << pad(row[c].display(), w[c], c > 0 && alignRight(row[c]));
    os << "\n";
  }
  for (const auto& n : notes) os << margin << n << "\n";
}

std::string ReportTable::str(int indent) const {
  std::ostringstream os;
  print(os, indent);
  return os.str();
}

Json ReportTable::toJson() const {
  Json rows_json = Json::array();
  for (const auto& row : rows) {
    if (row.empty()) continue;
    Json r = Json::array();
    for (const auto& cell : row) {
      if (!cell.is_number)
        r.push_back(cell.text);
      else if (std::isfinite(cell.number))
        r.push_back(cell.number);
      else
        r.push_back(nullptr);
    }
    rows_json.push_back(std::move(r));
  }
  return Json{
      {"title", title}, {"columns", columns}, {"rows", std::move(rows_json)}, {"notes", notes}};
}

}  // namespace heed::app
