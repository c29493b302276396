// heed-fuzzy bench FILE.fll [--n N]: evaluations per second, with and without trace.
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <span>

#include "app/common/command_registry.h"
#include "app/common/stopwatch.h"
#include "app/fuzzy/fll_input.h"

namespace heed::app::fuzzy {
namespace {

struct BenchCommand {
  std::string file;
  int n = 200000;
};

int runBench(const BenchCommand& c) {
  auto engine = loadEngine(c.file);
  if (!engine) {
    std::fprintf(stderr, "%s\n", engine.message().c_str());
    return 1;
  }
  const core::fuzzy::Engine& e = *engine;
  std::mt19937 rng(1);
  std::vector<double> inputs(static_cast<size_t>(c.n) * e.inputCount());
  for (size_t i = 0; i < inputs.size(); ++i) {
    const auto& v = e.spec().inputs[i % e.inputCount()];
    inputs[i] = std::uniform_real_distribution<double>(v.minimum, v.maximum)(rng);
  }
  core::fuzzy::Workspace ws(e);
  core::fuzzy::FuzzyTrace t;
  std::vector<double> y(e.outputCount());
  double sink = 0;
  auto run = [&](bool traced) {
    Stopwatch sw;
    for (int i = 0; i < c.n; ++i) {
      e.evaluate(std::span(inputs).subspan(static_cast<size_t>(i) * e.inputCount(), e.inputCount()),
                 y, ws, traced ? &t : nullptr);
      sink += y[0];
    }
    return sw.elapsedMs() / 1e3;
  };
  run(false);  // warm
  const double plain = run(false), traced = run(true);
  std::printf("%s: %d random inputs, one thread\n", c.file.c_str(), c.n);
  std::printf("  without trace  %12.0f evaluations/s  (%.3f us each)\n", c.n / plain,
              1e6 * plain / c.n);
  std::printf("  with trace     %12.0f evaluations/s  (%.3f us each)\n", c.n / traced,
              1e6 * traced / c.n);
  if (std::isnan(sink)) std::printf("  (some outputs were NaN: no rule fired)\n");
  return 0;
}

CommandAction defineBench(CLI::App& cmd) {
  auto c = std::make_shared<BenchCommand>();
  cmd.add_option("file", c->file, "the rule base (.fll)")->required();
  cmd.add_option("--n", c->n, "random inputs")->check(CLI::Range(1, 100000000));
  return [c] { return runBench(*c); };
}

}  // namespace
}  // namespace heed::app::fuzzy

HEED_COMMAND("bench", "evaluations per second, with and without trace",
             heed::app::fuzzy::defineBench);
