// heed-fuzzy trace FILE.fll Name=value …: a readable trace of one evaluation.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "app/common/cli.h"
#include "app/common/command_registry.h"
#include "app/fuzzy/fll_input.h"

namespace heed::app::fuzzy {
namespace {

using core::fuzzy::Engine;
using core::fuzzy::FuzzyTrace;

struct TraceCommand {
  std::string file;
  std::vector<std::string> inputs;  // Name=value
};

std::string bar(double v, int width = 20) {
  const int n = static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * width));
  return std::string(static_cast<size_t>(n), '#') +
         std::string(static_cast<size_t>(width - n), '.');
}

void printInputs(const FuzzyTrace& t) {
  for (const auto& in : t.inputs) {
    std::printf(
        "  %s = %s%s\n", in.variable.c_str(), formatValue(in.value).c_str(),
        in.in_range
            ? ""
            : (std::isnan(in.value)
                   ? "   (not given / NaN: no evidence)"
                   : ("   (outside the range; terms saw " + formatValue(in.used) + ")").c_str()));
    for (const auto& d : in.terms)
      std::printf("      %-12s %s %.4f\n", d.term.c_str(), bar(d.degree).c_str(), d.degree);
  }
}

void printOutputs(const FuzzyTrace& t) {
  for (const auto& o : t.outputs) {
    std::printf("\noutput %s in [%s, %s]\n  clipped consequents\n", o.variable.c_str(),
                formatValue(o.minimum).c_str(), formatValue(o.maximum).c_str());
    for (const auto& d : o.clipped)
      std::printf("      %-12s %s %.4f\n", d.term.c_str(), bar(d.degree).c_str(), d.degree);
    std::printf("  aggregated set (%zu samples)\n", o.aggregated.size());
    const int rows = 8;
    for (int r = rows; r >= 1; --r) {
      std::string line;
      for (size_t i = 0; i < o.aggregated.size(); i += 2)
        line += o.aggregated[i] >= (r - 0.5) / rows ? '#' : ' ';
      std::printf("   %4.2f |%s\n", static_cast<double>(r) / rows, line.c_str());
    }
    std::printf("        +%s\n", std::string((o.aggregated.size() + 1) / 2, '-').c_str());
    std::printf("  crisp %s = %s\n", o.variable.c_str(), formatValue(o.crisp).c_str());
  }
}

int runTrace(const TraceCommand& c) {
  auto engine = loadEngine(c.file);
  if (!engine) {
    std::fprintf(stderr, "%s\n", engine.message().c_str());
    return 1;
  }
  const Engine& e = *engine;
  std::vector<double> x(e.inputCount(), std::nan("")), y(e.outputCount());
  for (const auto& a : c.inputs) {
    const size_t eq = a.find('=');
    double v = 0;
    if (eq == std::string::npos || !toNumber(a.substr(eq + 1), v)) {
      std::fprintf(stderr, "expected Name=value, got '%s'\n", a.c_str());
      return kUsageError;
    }
    const int k = e.inputIndex(a.substr(0, eq));
    if (k < 0) {
      std::fprintf(stderr, "unknown input variable '%s'\n", a.substr(0, eq).c_str());
      return kUsageError;
    }
    x[k] = v;
  }
  core::fuzzy::Workspace ws(e);
  FuzzyTrace t;
  e.evaluate(x, y, ws, &t);
  std::printf("engine %s\n\ninputs\n", e.name().c_str());
  printInputs(t);
  std::printf("\nrules (firing strength)\n");
  for (const auto& r : t.rules)
    std::printf("  %c %6.4f  %s\n", r.firing > 0 ? '*' : ' ', r.firing, r.text.c_str());
  printOutputs(t);
  return 0;
}

CommandAction defineTrace(CLI::App& cmd) {
  auto c = std::make_shared<TraceCommand>();
  cmd.add_option("file", c->file, "the rule base (.fll)")->required();
  cmd.add_option("inputs", c->inputs,
                 "input values as Name=value; an input not given is NaN (no evidence)");
  return [c] { return runTrace(*c); };
}

}  // namespace
}  // namespace heed::app::fuzzy

HEED_COMMAND("trace", "a readable trace of one evaluation: memberships, rule strengths, output set",
             heed::app::fuzzy::defineTrace);
