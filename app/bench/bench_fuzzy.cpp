// heed-bench fuzzy: heed's fuzzy engine against Debian's fuzzylite 6 (`fuzzylite benchmark`)
// on the same FLL files and the same inputs, side by side in one run (issue 3: ≥ 10× the rate
// of fuzzylite at the same or better accuracy).
//
// Both rates come from the median time of a run over all inputs (fuzzylite's t1…tN).
// Accuracy of both is measured against a reference computed independently of heed's exact
// integration: heed's midpoint-rule centroid (fuzzylite's method) at 50,000 samples.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include <unistd.h>

#include "app/bench/bench_support.h"
#include "app/common/command_registry.h"
#include "core/fuzzy/engine.h"
#include "core/fuzzy/fll/fll_importer.h"

namespace heed::bench {
namespace {

using core::fuzzy::BuildOptions;
using core::fuzzy::Engine;
using core::fuzzy::FuzzyTrace;
using core::fuzzy::Workspace;

struct FuzzyliteRun {
  bool ok = false;
  std::string error;
  double median_ns_per_run = 0;  // one run = every input row once
  long evaluations = 0;
  std::vector<double> outputs;  // first output of each row, 12 decimals
};

std::string runCommand(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    status = -1;
    return out;
  }
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  status = pclose(p);
  return out;
}

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string c;
  while (std::getline(s, c, '\t')) cells.push_back(c);
  return cells;
}

FuzzyliteRun runFuzzylite(const std::string& fll, const std::string& fld, const std::string& out_fld,
                          int runs) {
  FuzzyliteRun r;
  int status = 0;
  const std::string q = "'";
  const std::string text = runCommand("fuzzylite benchmark " + q + fll + q + " " + q + fld + q + " " +
                                          std::to_string(runs) + " 2>&1",
                                      status);
  std::stringstream lines(text);
  std::string header, values;
  std::getline(lines, header);
  std::getline(lines, values);
  const auto h = splitTabs(header), v = splitTabs(values);
  // The accuracy columns are empty without expected outputs, so values shift left of
  // "units": read "evaluations" by position and the times relative to "nanoseconds".
  size_t ev = 0, units = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    if (h[i] == "evaluations") ev = i;
  }
  for (size_t i = 0; i < v.size(); ++i) {
    if (v[i] == "nanoseconds") units = i;
  }
  if (status != 0 || ev == 0 || units == 0 || v.size() < units + 3) {
    r.error = "fuzzylite benchmark failed (is Debian's fuzzylite installed?): " + text.substr(0, 300);
    return r;
  }
  r.evaluations = std::stol(v[ev]);
  // Per-run times t1…tN follow sum, mean and sd: take their median, as for heed.
  std::vector<double> t;
  for (size_t i = units + 4; i < v.size(); ++i) t.push_back(std::stod(v[i]));
  r.median_ns_per_run = t.empty() ? std::stod(v[units + 2]) : percentile(t, 50);
  runCommand("fuzzylite -i " + q + fll + q + " -of fld -d " + q + fld + q + " -o " + q + out_fld + q +
                 " -decimals 12 -dheader false -dinputs false 2>&1",
             status);
  std::ifstream f(out_fld);
  for (double x; f >> x;) r.outputs.push_back(x);
  r.ok = status == 0 && static_cast<long>(r.outputs.size()) == r.evaluations;
  if (!r.ok) r.error = "fuzzylite could not export the outputs";
  return r;
}

int run(const std::vector<std::string>& args) {
  ArgParser p({"--json"}, {"--fll", "--n", "--runs"});
  int n = 0, runs = 0;
  if (!p.parse(args) || !p.intValue("--n", 2000, n) || !p.intValue("--runs", 20, runs)) {
    std::cerr << p.error() << "\nusage: heed-bench fuzzy [--fll FILE] [--n INPUTS] [--runs R] [--json]\n";
    return 2;
  }
  std::vector<std::string> files;
  if (p.has("--fll")) {
    files.push_back(p.value("--fll"));
  } else {
    files = {std::string(HEED_RESOURCES_DIR) + "/fuzzy/interest.fll",
             std::string(HEED_RESOURCES_DIR) + "/fuzzy/align_robot_to_ptu.fll"};
  }
  const auto dir = std::filesystem::temp_directory_path() / ("heed-bench-fuzzy-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);

  Table table({"rule base", "rules", "heed evals/s", "+trace evals/s", "fuzzylite evals/s", "ratio",
               "heed max err", "fuzzylite max err", "allocs/eval"},
              "fuzzy engine: heed vs fuzzylite 6 (" + std::to_string(n) + " inputs, " +
                  std::to_string(runs) + " runs, one thread)");
  JsonValue json = JsonValue::object();
  JsonValue results = JsonValue::array();
  std::vector<Goal> goals;
  int rc = 0;
  for (const std::string& file : files) {
    auto engine = core::fuzzy::importFllFile(file);
    if (!engine) {
      std::cerr << engine.message() << "\n";
      return 1;
    }
    const Engine& e = *engine;
    const std::string name = std::filesystem::path(file).stem().string();
    // Inputs: uniform over each range, the same for both engines (written to an FLD file).
    std::mt19937 rng(42);
    std::vector<double> in(static_cast<size_t>(n) * e.inputCount());
    const std::string fld = (dir / (name + ".fld")).string();
    {
      std::ofstream f(fld);
      for (size_t k = 0; k < e.inputCount(); ++k) f << (k ? " " : "") << e.spec().inputs[k].name;
      f << "\n";
      char buf[64];
      for (int i = 0; i < n; ++i) {
        for (size_t k = 0; k < e.inputCount(); ++k) {
          const auto& v = e.spec().inputs[k];
          double x = std::uniform_real_distribution<double>(v.minimum, v.maximum)(rng);
          std::snprintf(buf, sizeof buf, "%.12f", x);  // what fuzzylite reads back
          x = std::strtod(buf, nullptr);
          in[static_cast<size_t>(i) * e.inputCount() + k] = x;
          f << (k ? " " : "") << buf;
        }
        f << "\n";
      }
    }
    auto rowIn = [&](int i) { return std::span<const double>(in).subspan(static_cast<size_t>(i) * e.inputCount(), e.inputCount()); };

    // heed, no trace and with trace.
    Workspace ws(e);
    FuzzyTrace trace;
    std::vector<double> out(e.outputCount()), ours(static_cast<size_t>(n));
    auto pass = [&](bool traced) {
      for (int i = 0; i < n; ++i) {
        e.evaluate(rowIn(i), out, ws, traced ? &trace : nullptr);
        ours[static_cast<size_t>(i)] = out[0];
      }
    };
    const TimingStats plain = computeStats(timeRuns([&] { pass(false); }, runs, 3));
    const TimingStats traced = computeStats(timeRuns([&] { pass(true); }, runs, 3));
    AllocationScope scope;
    pass(false);
    const double allocs = static_cast<double>(scope.count().allocations) / n;
    const double heed_rate = n / (plain.median * 1e-3), trace_rate = n / (traced.median * 1e-3);

    // Reference: the midpoint rule at 50,000 samples.
    core::fuzzy::EngineSpec fine = e.spec();
    for (auto& o : fine.outputs) o.defuzzifier.resolution = 50000;
    auto ref = Engine::build(fine, BuildOptions{.exact_centroid = false});
    Workspace rws(*ref);
    std::vector<double> reference(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      ref->evaluate(rowIn(i), out, rws);
      reference[static_cast<size_t>(i)] = out[0];
    }

    const FuzzyliteRun fl = runFuzzylite(file, fld, (dir / (name + ".out.fld")).string(), runs);
    double heed_err = 0, fl_err = 0;
    for (int i = 0; i < n; ++i) {
      heed_err = std::max(heed_err, std::abs(ours[static_cast<size_t>(i)] - reference[static_cast<size_t>(i)]));
      if (fl.ok) fl_err = std::max(fl_err, std::abs(fl.outputs[static_cast<size_t>(i)] - reference[static_cast<size_t>(i)]));
    }
    const double fl_rate = fl.ok ? fl.evaluations / (fl.median_ns_per_run * 1e-9) : NAN;
    const double ratio = heed_rate / fl_rate;
    table.addRow({name, std::to_string(e.ruleCount()), formatNumber(heed_rate, 0), formatNumber(trace_rate, 0),
                  fl.ok ? formatNumber(fl_rate, 0) : "n/a", fl.ok ? formatNumber(ratio, 1) + "x" : "n/a",
                  formatNumber(heed_err * 1e6, 3) + "e-6", fl.ok ? formatNumber(fl_err * 1e6, 1) + "e-6" : "n/a",
                  formatNumber(allocs, 1)});
    if (!fl.ok) {
      std::cerr << fl.error << "\n";
      rc = 1;
    }
    goals.push_back({name + ": heed / fuzzylite evaluation rate", ratio, 10, "x", true});
    goals.push_back({name + ": heed max error ≤ fuzzylite's (1e-6)", heed_err * 1e6, fl_err * 1e6, "", false});
    goals.push_back({name + ": allocations per evaluation (no trace)", allocs, 0, "", false});
    JsonValue r = JsonValue::object();
    r.set("rule_base", name);
    r.set("file", std::filesystem::path(file).filename().string());
    r.set("inputs", n);
    r.set("runs", runs);
    r.set("rules", static_cast<int>(e.ruleCount()));
    r.set("heed_evals_per_s", heed_rate);
    r.set("heed_trace_evals_per_s", trace_rate);
    r.set("heed_run_ms", toJson(plain));
    r.set("fuzzylite_evals_per_s", fl_rate);
    r.set("ratio", ratio);
    r.set("heed_max_error", heed_err);
    r.set("fuzzylite_max_error", fl_err);
    r.set("fuzzylite_resolution", e.spec().outputs[0].defuzzifier.resolution);
    r.set("heed_allocations_per_eval", allocs);
    results.push(std::move(r));
  }
  std::filesystem::remove_all(dir);
  json.set("results", std::move(results));
  JsonValue g = JsonValue::array();
  for (const auto& x : goals) g.push(toJson(x));
  json.set("goals", std::move(g));
  if (p.has("--json")) {
    std::cout << json.dump() << "\n";
  } else {
    table.print(std::cout);
    std::cout << "errors: max |output − midpoint reference at 50000 samples| over the inputs; fuzzylite "
                 "uses the file's resolution, heed integrates piecewise-linear centroids exactly.\n\n";
    printGoals(std::cout, goals, "goals");
  }
  for (const auto& x : goals) {
    if (!x.met()) rc = rc ? rc : 3;
  }
  return rc;
}

}  // namespace
}  // namespace heed::bench

HEED_COMMAND("fuzzy", "fuzzy engine vs fuzzylite 6 on the same FLL and inputs (rate, accuracy)",
             heed::bench::run);
