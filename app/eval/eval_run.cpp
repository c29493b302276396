// heed-eval run SCENARIO… : replays the papers' experiments in the simulator, headless and
// faster than real time, and prints each table beside the paper's numbers and core/README.md §11's
// goals.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/utility.hpp>

#include "app/common/cli.h"
#include "app/common/command_registry.h"
#include "app/eval/experiments/experiments.h"
#include "net/record/session_recorder.h"

namespace {

using namespace heed::app::eval;
namespace fs = std::filesystem;

struct RunCommand {
  RunSettings settings;
  std::vector<std::string> scenarios;
  std::string record_path;
  bool json = false;
};

int fail(const std::string& message) {
  std::cerr << "heed-eval run: " << message << "\n";
  return 2;
}

// Every shipped scenario whose experiment heed-eval scores, in the paper's order.
std::vector<std::string> allScenarios() {
  std::vector<std::string> out;
  for (const auto& k : knownExperiments())
    if (resolveScenario(k.scenario)) out.push_back(k.scenario);
  return out;
}

std::vector<std::string> expandAll(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& n : names) {
    if (n != "all") {
      out.push_back(n);
      continue;
    }
    for (const auto& s : allScenarios()) out.push_back(s);
  }
  return out;
}

void printSummary(const std::vector<ExperimentReport>& reports, int errors, double total,
                  const RunSettings& settings) {
  int met = 0, goals = 0;
  for (const auto& r : reports)
    for (const auto& g : r.goals) {
      ++goals;
      met += g.met();
    }
  std::cout << "summary: " << met << "/" << goals << " goals met, " << reports.size()
            << " experiment(s)";
  if (errors) std::cout << ", " << errors << " failed";
  std::cout << ", " << heed::app::formatNumber(total, 1) << " s wall, jobs " << settings.jobs
            << (settings.quick ? ", quick" : "") << "\n";
}

void closeRecorder(const RunCommand& c) {
  const auto st = c.settings.recorder->close();
  const auto stats = c.settings.recorder->stats();
  std::cerr << "recorded " << stats.written << " messages to " << c.record_path
            << (stats.dropped ? " (" + std::to_string(stats.dropped) + " dropped)" : std::string())
            << (st ? "" : ": " + st.message()) << "\n";
}

int runCommand(RunCommand& c) {
  RunSettings& settings = c.settings;
  const std::vector<std::string> scenarios = expandAll(c.scenarios);
  if (scenarios.empty()) return fail("no scenario given (see --help)");
  if (!settings.dump_dir.empty()) {
    std::error_code ec;
    fs::create_directories(settings.dump_dir, ec);
    if (ec) return fail("--dump: cannot create '" + settings.dump_dir + "': " + ec.message());
  }
  // Resolve and parse every scenario first: nothing runs half-configured.
  auto loaded = loadScenarios(scenarios, settings.set);
  if (!loaded) return fail(loaded.message());
  if (!c.record_path.empty()) {
    auto rec = std::make_shared<heed::net::SessionRecorder>();
    if (auto st = rec->open(c.record_path); !st) return fail("--record: " + st.message());
    settings.recorder = rec;
    settings.record_taken = std::make_shared<std::atomic<bool>>(false);
  }
  // Runs are parallel at the level of whole runs; OpenCV's own threads would only compete.
  if (settings.jobs > 1) cv::setNumThreads(1);

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<ExperimentReport> reports;
  int errors = 0;
  for (const auto& [path, sc] : *loaded) {
    if (settings.verbose) std::cerr << "running " << sc.name << " (" << path << ")\n";
    ExperimentReport r = runExperiment(path, sc, settings);
    errors += r.status == "error";
    if (!c.json) std::cout << formatReportText(r) << std::flush;
    reports.push_back(std::move(r));
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (settings.recorder) closeRecorder(c);
  if (c.json)
    printReportsJson(std::cout, reports, total);
  else
    printSummary(reports, errors, total, settings);
  return errors ? 1 : 0;
}

void addTableOptions(CLI::App& cmd, RunSettings& s) {
  cmd.add_option("--mu-o", s.mu_o, "override the likelihood's μo (m²)")
      ->check(heed::app::positive())
      ->default_str("");
  cmd.add_option("--sigma-o", s.sigma_o, "override the likelihood's σo (m²)")
      ->check(heed::app::positive())
      ->default_str("");
  cmd.add_option("--theta-min", s.theta_min, "override the candidates' θ_min")
      ->check(heed::app::positive())
      ->default_str("");
  cmd.add_option(
         "--ptu", s.ptu,
         "Tables I/II: 'scenario' (default: still camera, as the paper) or 'fixate' (the PTU "
         "follows the true person)")
      ->check(CLI::IsMember({"scenario", "fixate"}));
  cmd.add_option("--detector", s.detector,
                 "where candidates come from: 'likelihood' (default, the multi-agent paper's "
                 "likelihood map) or 'background' (the fuzzy paper: objects above a background "
                 "height map registered before the people enter)")
      ->check(CLI::IsMember({"likelihood", "background"}));
  heed::app::addInterestOption(cmd, s.interest);
  cmd.add_option(
      "--dump", s.dump_dir,
      "Tables I/II: write up to 10 missed frames per run (image + numbers) to DIR; crowd: one "
      "CSV per run with per-frame truth, candidates and tracks; interest: one PNG per run "
      "of each person's interest over time");
  cmd.add_option("--sweep-speed", s.sweep_speed_deg_s, "Table III's sweep speed (°/s)")
      ->check(heed::app::aboveAndAtMost(0, 139));
  cmd.add_option("--sweep-amplitude", s.sweep_amplitude_deg, "Table III's sweep amplitude (±°)")
      ->check(heed::app::inRange(0, 139));
  cmd.add_option("--sweep-tilt", s.sweep_tilt_deg, "Table III's sweep tilt (°, up positive)")
      ->check(heed::app::strictlyBetween(-47, 31));
  cmd.add_option(
         "--sweep-mode", s.sweep_mode,
         "'attend': stop on a tentative track within 3 m to verify its face; 'plain': never")
      ->check(CLI::IsMember({"attend", "plain"}));
}

heed::app::CommandAction defineRun(CLI::App& cmd) {
  auto c = std::make_shared<RunCommand>();
  cmd.add_option(
      "scenario", c->scenarios,
      "a .scn file or the name of a shipped scenario (candidates-at-distance, "
      "faces-at-distance, look-for-person, face-person, follow-person, interest, crowd); "
      "'all' runs every shipped scenario that has an experiment");
  addSharedRunOptions(cmd, c->settings, c->json);
  cmd.add_option("--record", c->record_path,
                 "write the first run's sensor frames and perception to an MCAP file");
  addTableOptions(cmd, c->settings);
  return [c] { return runCommand(*c); };
}

}  // namespace

HEED_COMMAND("run", "replay the papers' experiments in the simulator and score them", defineRun);
