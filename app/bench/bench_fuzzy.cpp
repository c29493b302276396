// heed-bench fuzzy: heed's fuzzy engine against Debian's fuzzylite 6 (`fuzzylite benchmark`)
// on the same FLL files and the same inputs, side by side in one run (issue 3: ≥ 10× the rate
// of fuzzylite at the same or better accuracy).
//
// Both rates come from the median time of a run over all inputs (fuzzylite's t1…tN).
// Accuracy of both is measured against a reference computed independently of heed's exact
// integration: heed's midpoint-rule centroid (fuzzylite's method) at 50,000 samples.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <span>
#include <sstream>

#include <unistd.h>

#include "app/common/allocation_counter.h"
#include "app/common/cli.h"
#include "app/common/command_registry.h"
#include "app/common/goals.h"
#include "app/common/json_output.h"
#include "app/common/report_table.h"
#include "app/common/resource_dir.h"
#include "app/common/statistics.h"
#include "app/common/stopwatch.h"
#include "core/common/system_files.h"
#include "core/fuzzy/engine.h"
#include "core/fuzzy/fll/fll_importer.h"

namespace heed::app::bench {
namespace {

using app::formatNumber;
using app::Goal;
using app::Json;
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

// A number fuzzylite printed; NaN when the cell is not one (its output format changed).
double cellNumber(const std::string& cell) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() ? NAN : v;
}

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string c;
  while (std::getline(s, c, '\t')) cells.push_back(c);
  return cells;
}

FuzzyliteRun runFuzzylite(const std::string& fll, const std::string& fld,
                          const std::string& out_fld, int runs) {
  FuzzyliteRun r;
  int status = 0;
  const std::string q = "'";
  const std::string text = runCommand("fuzzylite benchmark " + q + fll + q + " " + q + fld + q +
                                          " " + std::to_string(runs) + " 2>&1",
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
    r.error =
        "fuzzylite benchmark failed (is Debian's fuzzylite installed?): " + text.substr(0, 300);
    return r;
  }
  const double evaluations = cellNumber(v[ev]);
  // Per-run times t1…tN follow sum, mean and sd: take their median, as for heed.
  std::vector<double> t;
  bool all_numbers = std::isfinite(evaluations);
  for (size_t i = units + 4; i < v.size(); ++i) {
    t.push_back(cellNumber(v[i]));
    all_numbers = all_numbers && std::isfinite(t.back());
  }
  r.median_ns_per_run = !all_numbers ? NAN : t.empty() ? cellNumber(v[units + 2]) : app::median(t);
  if (!std::isfinite(r.median_ns_per_run)) {
    r.error = "fuzzylite benchmark printed no numbers where expected: " + values.substr(0, 300);
    return r;
  }
  r.evaluations = static_cast<long>(evaluations);
  runCommand("fuzzylite -i " + q + fll + q + " -of fld -d " + q + fld + q + " -o " + q + out_fld +
                 q + " -decimals 12 -dheader false -dinputs false 2>&1",
             status);
  std::ifstream f(out_fld);
  for (std::string line; std::getline(f, line);) {  // one row per input: its first output
    std::istringstream row(line);
    if (double x; row >> x) r.outputs.push_back(x);
  }
  r.ok = status == 0 && static_cast<long>(r.outputs.size()) == r.evaluations;
  if (!r.ok) r.error = "fuzzylite could not export the outputs";
  return r;
}

struct FuzzyOptions {
  std::string fll;  // empty: the shipped rule bases
  int n = 2000;     // inputs
  int runs = 20;
  bool json = false;
};

// One rule base measured: heed with and without trace, fuzzylite, both against a reference.
struct RuleBaseResult {
  std::string name, file;
  int rules = 0, resolution = 0;
  app::SampleStats plain, traced;
  double heed_rate = 0, trace_rate = 0, allocs = 0, heed_err = 0, fl_err = 0, fl_rate = NAN;
  FuzzyliteRun fuzzylite;
  double min_ratio = 10;  // issue 3's goal for heed's own rule bases; 1 for other kinds
  double ratio() const { return heed_rate / fl_rate; }
};

// Inputs uniform over each range, the same for both engines, written to an FLD file as
// fuzzylite reads them back (12 decimals).
std::vector<double> writeInputs(const Engine& e, int n, const std::string& fld) {
  std::mt19937 rng(42);
  std::vector<double> in(static_cast<size_t>(n) * e.inputCount());
  std::ofstream f(fld);
  for (size_t k = 0; k < e.inputCount(); ++k) f << (k ? " " : "") << e.spec().inputs[k].name;
  f << "\n";
  char buf[64];
  for (int i = 0; i < n; ++i) {
    for (size_t k = 0; k < e.inputCount(); ++k) {
      const auto& v = e.spec().inputs[k];
      double x = std::uniform_real_distribution<double>(v.minimum, v.maximum)(rng);
      std::snprintf(buf, sizeof buf, "%.12f", x);
      x = std::strtod(buf, nullptr);
      in[static_cast<size_t>(i) * e.inputCount() + k] = x;
      f << (k ? " " : "") << buf;
    }
    f << "\n";
  }
  return in;
}

// First output for every input row.
std::vector<double> evaluateAll(const Engine& e, const std::vector<double>& in, int n,
                                FuzzyTrace* trace) {
  Workspace ws(e);
  std::vector<double> out(e.outputCount()), first(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    e.evaluate(std::span<const double>(in).subspan(static_cast<size_t>(i) * e.inputCount(),
                                                   e.inputCount()),
               out, ws, trace);
    first[static_cast<size_t>(i)] = out[0];
  }
  return first;
}

void measureHeed(const Engine& e, const std::vector<double>& in, const FuzzyOptions& o,
                 RuleBaseResult& r, std::vector<double>& ours) {
  Workspace ws(e);
  FuzzyTrace trace;
  std::vector<double> out(e.outputCount());
  ours.assign(static_cast<size_t>(o.n), 0);
  auto pass = [&](bool traced) {
    for (int i = 0; i < o.n; ++i) {
      e.evaluate(std::span<const double>(in).subspan(static_cast<size_t>(i) * e.inputCount(),
                                                     e.inputCount()),
                 out, ws, traced ? &trace : nullptr);
      ours[static_cast<size_t>(i)] = out[0];
    }
  };
  r.plain = app::summarize(app::timeRuns([&] { pass(false); }, o.runs, 3));
  r.traced = app::summarize(app::timeRuns([&] { pass(true); }, o.runs, 3));
  app::AllocationScope scope;
  pass(false);
  r.allocs = static_cast<double>(scope.count().allocations) / o.n;
  r.heed_rate = o.n / (r.plain.median * 1e-3);
  r.trace_rate = o.n / (r.traced.median * 1e-3);
}

core::Result<RuleBaseResult> measureRuleBase(const std::string& file, const FuzzyOptions& o,
                                             const std::filesystem::path& dir) {
  auto engine = core::fuzzy::importFllFile(file);
  if (!engine) return engine.error();
  const Engine& e = *engine;
  RuleBaseResult r;
  r.name = std::filesystem::path(file).stem().string();
  r.file = std::filesystem::path(file).filename().string();
  r.rules = static_cast<int>(e.ruleCount());
  r.resolution = e.spec().outputs[0].defuzzifier.resolution;
  const std::string fld = (dir / (r.name + ".fld")).string();
  const std::vector<double> in = writeInputs(e, o.n, fld);
  std::vector<double> ours;
  measureHeed(e, in, o, r, ours);
  // Reference: the midpoint rule at 50,000 samples.
  core::fuzzy::EngineSpec fine = e.spec();
  for (auto& out : fine.outputs) out.defuzzifier.resolution = 50000;
  auto ref = Engine::build(fine, BuildOptions{.exact_integration = false});
  const std::vector<double> reference = evaluateAll(*ref, in, o.n, nullptr);
  r.fuzzylite = runFuzzylite(file, fld, (dir / (r.name + ".out.fld")).string(), o.runs);
  for (int i = 0; i < o.n; ++i) {
    const auto k = static_cast<size_t>(i);
    r.heed_err = std::max(r.heed_err, std::abs(ours[k] - reference[k]));
    if (r.fuzzylite.ok)
      r.fl_err = std::max(r.fl_err, std::abs(r.fuzzylite.outputs[k] - reference[k]));
  }
  if (r.fuzzylite.ok) r.fl_rate = r.fuzzylite.evaluations / (r.fuzzylite.median_ns_per_run * 1e-9);
  return r;
}

std::vector<Goal> ruleBaseGoals(const RuleBaseResult& r) {
  return {{r.name + ": heed / fuzzylite evaluation rate", r.ratio(), r.min_ratio, "x", true},
          {r.name + ": heed max error ≤ fuzzylite's (1e-6)", r.heed_err * 1e6, r.fl_err * 1e6, "",
           false},
          {r.name + ": allocations per evaluation (no trace)", r.allocs, 0, "", false}};
}

Json ruleBaseJson(const RuleBaseResult& r, const FuzzyOptions& o) {
  const auto& s = r.plain;
  return {{"rule_base", r.name},
          {"file", r.file},
          {"inputs", o.n},
          {"runs", o.runs},
          {"rules", r.rules},
          {"heed_evals_per_s", r.heed_rate},
          {"heed_trace_evals_per_s", r.trace_rate},
          {"heed_run_ms",
           {{"count", s.count},
            {"median", s.median},
            {"p95", s.p95},
            {"mean", s.mean},
            {"min", s.min},
            {"max", s.max},
            {"stddev", s.stddev}}},
          {"fuzzylite_evals_per_s", r.fl_rate},
          {"ratio", r.ratio()},
          {"heed_max_error", r.heed_err},
          {"fuzzylite_max_error", r.fl_err},
          {"fuzzylite_resolution", r.resolution},
          {"heed_allocations_per_eval", r.allocs}};
}

void addRow(app::ReportTable& t, const RuleBaseResult& r) {
  const bool fl = r.fuzzylite.ok;
  t.addRow({r.name, std::to_string(r.rules), formatNumber(r.heed_rate, 0),
            formatNumber(r.trace_rate, 0), fl ? formatNumber(r.fl_rate, 0) : "n/a",
            fl ? formatNumber(r.ratio(), 1) + "x" : "n/a",
            formatNumber(r.heed_err * 1e6, 3) + "e-6",
            fl ? formatNumber(r.fl_err * 1e6, 1) + "e-6" : "n/a", formatNumber(r.allocs, 1)});
}

int runFuzzy(const FuzzyOptions& o) {
  std::vector<std::string> files;
  size_t own = 1;  // the first `own` files are heed's rule bases (the 10× goal)
  if (!o.fll.empty()) {
    files.push_back(o.fll);
  } else {
    files = {app::interestFile(), app::resourcePath("fuzzy/align_robot_to_ptu.fll")};
    own = files.size();
    // Two engines of other kinds from the examples fuzzylite ships (when installed): a
    // first-order Takagi-Sugeno engine and the Tsukamoto one.
    for (const char* x :
         {"takagi-sugeno/octave/heart_disease_risk.fll", "tsukamoto/tsukamoto.fll"}) {
      const std::string path = std::string(core::kFuzzyliteExamples.path) + "/" + x;
      if (std::filesystem::exists(path)) files.push_back(path);
    }
  }
  const auto dir =
      std::filesystem::temp_directory_path() / ("heed-bench-fuzzy-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  app::ReportTable table(
      {"rule base", "rules", "heed evals/s", "+trace evals/s", "fuzzylite evals/s", "ratio",
       "heed max err", "fuzzylite max err", "allocs/eval"},
      "fuzzy engine: heed vs fuzzylite 6 (" + std::to_string(o.n) + " inputs, " +
          std::to_string(o.runs) + " runs, one thread)");
  Json results = Json::array();
  std::vector<Goal> goals;
  int rc = 0;
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string& file = files[i];
    auto r = measureRuleBase(file, o, dir);
    if (!r) {
      std::cerr << r.message() << "\n";
      std::filesystem::remove_all(dir);
      return 1;
    }
    if (!r->fuzzylite.ok) {
      std::cerr << r->fuzzylite.error << "\n";
      rc = 1;
    }
    if (i >= own) r->min_ratio = 1;  // another kind of engine: at least fuzzylite's rate
    addRow(table, *r);
    for (auto& g : ruleBaseGoals(*r)) goals.push_back(std::move(g));
    results.push_back(ruleBaseJson(*r, o));
  }
  std::filesystem::remove_all(dir);
  if (o.json) {
    app::printJson(std::cout, Json{{"results", std::move(results)}, {"goals", app::toJson(goals)}});
  } else {
    table.print(std::cout);
    std::cout
        << "errors: max |output − midpoint reference at 50000 samples| over the inputs; fuzzylite "
           "uses the file's resolution, heed integrates piecewise-linear centroids exactly.\n\n";
    app::printGoals(std::cout, goals, "goals");
  }
  for (const auto& g : goals)
    if (!g.met()) rc = rc ? rc : 3;
  return rc;
}

app::CommandAction defineFuzzy(CLI::App& cmd) {
  auto o = std::make_shared<FuzzyOptions>();
  cmd.add_option("--fll", o->fll,
                 "one FLL file (default: the shipped interest.fll and align_robot_to_ptu.fll, and "
                 "two of fuzzylite's examples)")
      ->check(CLI::ExistingFile);
  cmd.add_option("--n", o->n, "random inputs per rule base")->check(CLI::Range(1, 10000000));
  cmd.add_option("--runs", o->runs, "timed runs over all inputs")->check(CLI::Range(1, 10000));
  cmd.add_flag("--json", o->json, "print one JSON object instead of the tables");
  return [o] { return runFuzzy(*o); };
}

}  // namespace
}  // namespace heed::app::bench

HEED_COMMAND("fuzzy", "fuzzy engine vs fuzzylite 6 on the same FLL and inputs (rate, accuracy)",
             heed::app::bench::defineFuzzy);
