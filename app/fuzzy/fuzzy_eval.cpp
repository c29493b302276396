// heed-fuzzy eval FILE.fll [--input CSV|-]: one CSV row of outputs per input row.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/common/command_registry.h"
#include "app/fuzzy/fll_input.h"

namespace heed::app::fuzzy {
namespace {

using core::fuzzy::Engine;

struct EvalCommand {
  std::string file, input = "-";
};

// Maps the engine's inputs to the header's columns by name; false (and a message) if one is
// missing.
bool mapHeader(const Engine& e, const std::vector<std::string>& cells, int row,
               std::vector<int>& column_of) {
  for (size_t k = 0; k < column_of.size(); ++k) {
    auto it = std::find(cells.begin(), cells.end(), e.spec().inputs[k].name);
    if (it == cells.end()) {
      std::fprintf(stderr, "line %d: the header has no column '%s'\n", row,
                   e.spec().inputs[k].name.c_str());
      return false;
    }
    column_of[k] = static_cast<int>(it - cells.begin());
  }
  return true;
}

int evaluateRows(const Engine& e, std::istream& in) {
  std::vector<int> column_of(e.inputCount());
  for (size_t k = 0; k < column_of.size(); ++k) column_of[k] = static_cast<int>(k);
  core::fuzzy::Workspace ws(e);
  std::vector<double> x(e.inputCount()), y(e.outputCount());
  for (size_t o = 0; o < y.size(); ++o)
    std::printf("%s%s", o ? "," : "", e.spec().outputs[o].name.c_str());
  std::printf("\n");
  std::string line;
  int row = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++row;
    const auto cells = splitRow(line);
    if (cells.empty() || cells[0][0] == '#') continue;
    double probe = 0;
    if (first && !toNumber(cells[0], probe)) {  // header: map columns by name
      first = false;
      if (!mapHeader(e, cells, row, column_of)) return 1;
      continue;
    }
    first = false;
    for (size_t k = 0; k < x.size(); ++k) {
      const int c = column_of[k];
      if (c >= static_cast<int>(cells.size()) || !toNumber(cells[c], x[k])) {
        std::fprintf(stderr, "line %d: column %d ('%s') is missing or not a number\n", row, c + 1,
                     e.spec().inputs[k].name.c_str());
        return 1;
      }
    }
    e.evaluate(x, y, ws);
    for (size_t o = 0; o < y.size(); ++o)
      std::printf("%s%s", o ? "," : "", formatValue(y[o]).c_str());
    std::printf("\n");
  }
  return 0;
}

int runEval(const EvalCommand& c) {
  auto e = loadEngine(c.file);
  if (!e) {
    std::fprintf(stderr, "%s\n", e.message().c_str());
    return 1;
  }
  if (c.input == "-") return evaluateRows(*e, std::cin);
  std::ifstream file(c.input);
  if (!file) {
    std::fprintf(stderr, "cannot open '%s'\n", c.input.c_str());
    return 1;
  }
  return evaluateRows(*e, file);
}

CommandAction defineEval(CLI::App& cmd) {
  auto c = std::make_shared<EvalCommand>();
  cmd.add_option("file", c->file, "the rule base (.fll)")->required();
  cmd.add_option("--input", c->input, "CSV of input rows, '-' for stdin");
  cmd.footer(
      "Reads rows of input values (comma, semicolon, tab or space separated; an optional header\n"
      "line of input names picks and orders the columns) and prints one CSV row of output values\n"
      "per row.");
  return [c] { return runEval(*c); };
}

}  // namespace
}  // namespace heed::app::fuzzy

HEED_COMMAND("eval", "evaluate rows of inputs (CSV or stdin) and print one row of outputs each",
             heed::app::fuzzy::defineEval);
