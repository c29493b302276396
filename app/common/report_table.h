#pragma once
// The one report table of the tools: a title, column headings, rows of cells (numbers with
// their precision, or text) and notes, printed as aligned text or as JSON. Numbers keep their
// value for JSON and are formatted only when printed. A plain value.
#include <iosfwd>
#include <string>
#include <vector>

#include "app/common/json_output.h"

namespace heed::app {

// `value` with `decimals` decimals; "–" when not finite.
std::string formatNumber(double value, int decimals = 2);
// Characters as a terminal shows them (UTF-8 continuation bytes do not count).
std::size_t displayWidth(const std::string& s);
// `s` padded with blanks to `width` characters, on the left when `right` (numbers).
std::string pad(const std::string& s, std::size_t width, bool right);

struct Cell {
  bool is_number = true;
  double number = 0;
  std::string text;
  int precision = 1;
  static Cell num(double v, int precision = 1) { return Cell{true, v, {}, precision}; }
  static Cell str(std::string s) { return Cell{false, 0, std::move(s), 0}; }
  std::string display() const { return is_number ? formatNumber(number, precision) : text; }
};

struct ReportTable {
  std::string name;   // JSON key, e.g. "by_distance"
  std::string title;  // printed heading
  std::vector<std::string> columns;
  std::vector<std::vector<Cell>> rows;  // an empty row prints as a rule
  std::vector<std::string> notes;       // printed under the table

  ReportTable() = default;
  explicit ReportTable(std::vector<std::string> column_names, std::string heading = {})
      : title(std::move(heading)), columns(std::move(column_names)) {}
  // A row of already formatted text (numbers right-aligned when they look like numbers).
  void addRow(const std::vector<std::string>& texts);
  void addSeparator() { rows.emplace_back(); }

  // Columns sized to their widest cell (in characters, not bytes); every line starts with
  // `indent` spaces.
  void print(std::ostream& os, int indent = 0) const;
  std::string str(int indent = 0) const;
  Json toJson() const;  // {title, columns, rows, notes}
};

}  // namespace heed::app
