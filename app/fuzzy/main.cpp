// heed-fuzzy: evaluate, explain, check and time an FLL rule base with heed's engine.
//   heed-fuzzy eval FILE.fll [--input CSV|-]      one CSV row of outputs per input row
//   heed-fuzzy trace FILE.fll Name=value …         a readable trace of one evaluation
//   heed-fuzzy check FILE.fll [--strict]           OK, or every problem with its line (exit 1)
//   heed-fuzzy bench FILE.fll [--n N]              evaluations per second, with and without trace
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/fuzzy/engine.h"
#include "core/fuzzy/fll/fll_importer.h"

using namespace heed::core::fuzzy;

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: heed-fuzzy eval FILE.fll [--input CSV|-]\n"
               "       heed-fuzzy trace FILE.fll Name=value ...\n"
               "       heed-fuzzy check FILE.fll [--strict]\n"
               "       heed-fuzzy bench FILE.fll [--n N]\n"
               "eval reads rows of input values (comma, semicolon, tab or space separated; an\n"
               "optional header line of input names picks and orders the columns) from CSV or\n"
               "stdin and prints one CSV row of output values per row.\n"
               "check --strict also applies the live-edit rule: every vertex inside its range.\n");
  return 2;
}

Engine load(const std::string& path) {
  auto e = importFllFile(path);
  if (!e) {
    std::fprintf(stderr, "%s\n", e.message().c_str());
    std::exit(1);
  }
  return std::move(*e);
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

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

int eval(const std::vector<std::string>& a) {
  if (a.empty()) return usage();
  const Engine e = load(a[0]);
  std::string input = "-";
  for (size_t i = 1; i < a.size(); ++i) {
    if (a[i] == "--input" && i + 1 < a.size()) input = a[++i];
    else return usage();
  }
  std::ifstream file;
  if (input != "-") {
    file.open(input);
    if (!file) {
      std::fprintf(stderr, "cannot open '%s'\n", input.c_str());
      return 1;
    }
  }
  std::istream& in = input == "-" ? std::cin : file;
  std::vector<int> column_of(e.inputCount());
  for (size_t k = 0; k < column_of.size(); ++k) column_of[k] = static_cast<int>(k);
  Workspace ws(e);
  std::vector<double> x(e.inputCount()), y(e.outputCount());
  for (size_t o = 0; o < y.size(); ++o) std::printf("%s%s", o ? "," : "", e.spec().outputs[o].name.c_str());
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
      for (size_t k = 0; k < column_of.size(); ++k) {
        auto it = std::find(cells.begin(), cells.end(), e.spec().inputs[k].name);
        if (it == cells.end()) {
          std::fprintf(stderr, "line %d: the header has no column '%s'\n", row, e.spec().inputs[k].name.c_str());
          return 1;
        }
        column_of[k] = static_cast<int>(it - cells.begin());
      }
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
    for (size_t o = 0; o < y.size(); ++o) std::printf("%s%s", o ? "," : "", num(y[o]).c_str());
    std::printf("\n");
  }
  return 0;
}

std::string bar(double v, int width = 20) {
  const int n = static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * width));
  return std::string(static_cast<size_t>(n), '#') + std::string(static_cast<size_t>(width - n), '.');
}

int trace(const std::vector<std::string>& a) {
  if (a.empty()) return usage();
  const Engine e = load(a[0]);
  std::vector<double> x(e.inputCount(), std::nan("")), y(e.outputCount());
  for (size_t i = 1; i < a.size(); ++i) {
    const size_t eq = a[i].find('=');
    double v = 0;
    if (eq == std::string::npos || !toNumber(a[i].substr(eq + 1), v)) {
      std::fprintf(stderr, "expected Name=value, got '%s'\n", a[i].c_str());
      return 2;
    }
    const int k = e.inputIndex(a[i].substr(0, eq));
    if (k < 0) {
      std::fprintf(stderr, "unknown input variable '%s'\n", a[i].substr(0, eq).c_str());
      return 2;
    }
    x[k] = v;
  }
  Workspace ws(e);
  FuzzyTrace t;
  e.evaluate(x, y, ws, &t);
  std::printf("engine %s\n\ninputs\n", e.name().c_str());
  for (const auto& in : t.inputs) {
    std::printf("  %s = %s%s\n", in.variable.c_str(), num(in.value).c_str(),
                in.in_range ? "" : (std::isnan(in.value) ? "   (not given / NaN: no evidence)"
                                                        : ("   (outside the range; terms saw " + num(in.used) + ")").c_str()));
    for (const auto& d : in.terms) std::printf("      %-12s %s %.4f\n", d.term.c_str(), bar(d.degree).c_str(), d.degree);
  }
  std::printf("\nrules (firing strength)\n");
  for (size_t r = 0; r < t.rules.size(); ++r) {
    std::printf("  %c %6.4f  %s\n", t.rules[r].firing > 0 ? '*' : ' ', t.rules[r].firing, t.rules[r].text.c_str());
  }
  for (const auto& o : t.outputs) {
    std::printf("\noutput %s in [%s, %s]\n  clipped consequents\n", o.variable.c_str(), num(o.minimum).c_str(),
                num(o.maximum).c_str());
    for (const auto& d : o.clipped) std::printf("      %-12s %s %.4f\n", d.term.c_str(), bar(d.degree).c_str(), d.degree);
    std::printf("  aggregated set (%zu samples)\n", o.aggregated.size());
    const int rows = 8;
    for (int r = rows; r >= 1; --r) {
      std::string line;
      for (size_t i = 0; i < o.aggregated.size(); i += 2) line += o.aggregated[i] >= (r - 0.5) / rows ? '#' : ' ';
      std::printf("   %4.2f |%s\n", static_cast<double>(r) / rows, line.c_str());
    }
    std::printf("        +%s\n", std::string((o.aggregated.size() + 1) / 2, '-').c_str());
    std::printf("  crisp %s = %s\n", o.variable.c_str(), num(o.crisp).c_str());
  }
  return 0;
}

int check(const std::vector<std::string>& a) {
  if (a.empty()) return usage();
  BuildOptions o;
  for (size_t i = 1; i < a.size(); ++i) {
    if (a[i] == "--strict") o.require_inside_range = true;
    else return usage();
  }
  auto text = readTextFile(a[0]);
  if (!text) {
    std::fprintf(stderr, "%s\n", text.message().c_str());
    return 1;
  }
  const auto problems = checkFll(*text, o);
  if (problems.empty()) {
    std::printf("OK\n");
    return 0;
  }
  for (const auto& p : problems) {
    std::printf("%s:%s%s\n", a[0].c_str(),
                p.line > 0 ? (std::to_string(p.line) + (p.column > 0 ? ":" + std::to_string(p.column) : "") + ": ").c_str() : " ",
                p.message.c_str());
  }
  return 1;
}

int bench(const std::vector<std::string>& a) {
  if (a.empty()) return usage();
  const Engine e = load(a[0]);
  int n = 200000;
  for (size_t i = 1; i < a.size(); ++i) {
    if (a[i] == "--n" && i + 1 < a.size()) n = std::max(1, std::atoi(a[++i].c_str()));
    else return usage();
  }
  std::mt19937 rng(1);
  std::vector<double> inputs(static_cast<size_t>(n) * e.inputCount());
  for (size_t i = 0; i < inputs.size(); ++i) {
    const auto& v = e.spec().inputs[i % e.inputCount()];
    inputs[i] = std::uniform_real_distribution<double>(v.minimum, v.maximum)(rng);
  }
  Workspace ws(e);
  FuzzyTrace t;
  std::vector<double> y(e.outputCount());
  double sink = 0;
  auto run = [&](bool traced) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
      e.evaluate(std::span(inputs).subspan(static_cast<size_t>(i) * e.inputCount(), e.inputCount()), y, ws,
                 traced ? &t : nullptr);
      sink += y[0];
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  run(false);  // warm
  const double plain = run(false), traced = run(true);
  std::printf("%s: %d random inputs, one thread\n", a[0].c_str(), n);
  std::printf("  without trace  %12.0f evaluations/s  (%.3f us each)\n", n / plain, 1e6 * plain / n);
  std::printf("  with trace     %12.0f evaluations/s  (%.3f us each)\n", n / traced, 1e6 * traced / n);
  if (std::isnan(sink)) std::printf("  (some outputs were NaN: no rule fired)\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string cmd = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (cmd == "eval") return eval(args);
  if (cmd == "trace") return trace(args);
  if (cmd == "check") return check(args);
  if (cmd == "bench") return bench(args);
  return usage();
}
