// heed-eval run SCENARIO… : replays the papers' experiments in the simulator, headless and
// faster than real time, and prints each table beside the paper's numbers and SPEC §11's goals.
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

#include "app/common/command_registry.h"
#include "app/eval/experiments/experiments.h"
#include "net/record/session_recorder.h"

namespace {

using namespace heed::app::eval;
namespace fs = std::filesystem;

constexpr const char* kUsage =
    "usage: heed-eval run SCENARIO... [--json] [--jobs N] [--seed S] [--quick] [--record FILE.mcap]\n"
    "                     [--seconds S] [--set NAME=VALUE]... [--mu-o M2] [--sigma-o M2]\n"
    "                     [--theta-min L] [--ptu scenario|fixate] [--sweep-speed DEG_S]\n"
    "                     [--sweep-amplitude DEG] [--sweep-tilt DEG] [--sweep-mode attend|plain]\n"
    "                     [--dump DIR] [--verbose]\n"
    "  SCENARIO   a .scn file or the name of a shipped scenario (candidates-at-distance,\n"
    "             faces-at-distance, look-for-person, face-person, follow-person, interest,\n"
    "             crowd); 'all' runs every shipped scenario that has an experiment\n"
    "  --json     print one JSON object with every table instead of text\n"
    "  --jobs N   independent runs in N threads (default 1)\n"
    "  --seed S   seed of every run (default: each scenario's own)\n"
    "  --quick    smoke test: a few simulated seconds per run, first/last distance, one subject\n"
    "  --record   write the first run's sensor frames and perception to an MCAP file\n"
    "  --seconds  cap the simulated seconds of each run\n"
    "  --set      fix a scenario parameter (e.g. --set d=2.5 --set subject=1); it is no longer swept\n"
    "  --mu-o, --sigma-o, --theta-min  override the likelihood's μo, σo (m²) and θ_min\n"
    "  --ptu      Tables I/II: 'scenario' (default: still camera, as the paper) or 'fixate'\n"
    "             (PTU follows the true person)\n"
    "  --dump DIR Tables I/II: write up to 10 missed frames per run (image + numbers) to DIR;\n"
    "             crowd: one CSV per run with per-frame truth, candidates and tracks\n"
    "  --sweep-*  Table III's Inspect-Around-like sweep (default ±60° at 110°/s, tilt 10°, and\n"
    "             'attend': stop on a tentative track within 3 m to verify its face; 'plain': never)\n";

int fail(const std::string& message) {
  std::cerr << "heed-eval run: " << message << "\n";
  return 2;
}

// Every shipped scenario whose experiment heed-eval scores, in the paper's order.
std::vector<std::string> allScenarios() {
  const std::vector<std::string> order = {"candidates-at-distance", "faces-at-distance", "look-for-person",
                                          "face-person", "follow-person", "interest", "crowd"};
  std::vector<std::string> out;
  for (const auto& n : order)
    if (resolveScenario(n)) out.push_back(n);
  return out;
}

int runCommand(const std::vector<std::string>& args) {
  RunSettings settings;
  std::vector<std::string> scenarios;
  std::string record_path;
  bool json = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= args.size()) return false;
      out = args[++i];
      return true;
    };
    std::string v;
    double x = 0;
    const auto shared = parseSharedRunOption(args, i, settings, json);
    if (!shared) return fail(shared.message());
    if (*shared) continue;
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--mu-o" || a == "--sigma-o" || a == "--theta-min") {
      if (!value(v) || !parseNumber(v, x) || x <= 0) return fail(a + " needs a positive number");
      (a == "--mu-o" ? settings.mu_o : a == "--sigma-o" ? settings.sigma_o : settings.theta_min) = x;
    } else if (a == "--dump") {
      if (!value(settings.dump_dir)) return fail("--dump needs a directory");
      std::error_code ec;
      fs::create_directories(settings.dump_dir, ec);
      if (ec) return fail("--dump: cannot create '" + settings.dump_dir + "': " + ec.message());
    } else if (a == "--ptu") {
      if (!value(v) || (v != "scenario" && v != "fixate")) return fail("--ptu needs 'scenario' or 'fixate'");
      settings.ptu = v;
    } else if (a == "--sweep-mode") {
      if (!value(v) || (v != "attend" && v != "plain")) return fail("--sweep-mode needs 'attend' or 'plain'");
      settings.sweep_mode = v;
    } else if (a == "--sweep-speed" || a == "--sweep-amplitude" || a == "--sweep-tilt") {
      if (!value(v) || !parseNumber(v, x)) return fail(a + " needs a number (degrees, degrees/s)");
      if (a == "--sweep-speed" && !(x > 0 && x <= 139)) return fail("--sweep-speed must be in (0, 139] °/s");
      if (a == "--sweep-amplitude" && !(x >= 0 && x <= 139)) return fail("--sweep-amplitude must be in [0, 139]°");
      if (a == "--sweep-tilt" && !(x > -47 && x < 31)) return fail("--sweep-tilt must be in (-47, 31)°");
      (a == "--sweep-speed" ? settings.sweep_speed_deg_s
                            : a == "--sweep-amplitude" ? settings.sweep_amplitude_deg : settings.sweep_tilt_deg) = x;
    } else if (a == "--record") {
      if (!value(record_path)) return fail("--record needs an output file (.mcap)");
    } else if (!a.empty() && a[0] == '-') {
      return fail("unknown option '" + a + "'\n" + kUsage);
    } else if (a == "all") {
      for (const auto& s : allScenarios()) scenarios.push_back(s);
    } else {
      scenarios.push_back(a);
    }
  }
  if (scenarios.empty()) return fail("no scenario given\n" + std::string(kUsage));

  // Resolve and parse every scenario first: nothing runs half-configured.
  auto loaded_r = loadScenarios(scenarios, settings.set);
  if (!loaded_r) return fail(loaded_r.message());
  auto& loaded = *loaded_r;
  if (!record_path.empty()) {
    auto rec = std::make_shared<heed::net::SessionRecorder>();
    if (auto st = rec->open(record_path); !st) return fail("--record: " + st.message());
    settings.recorder = rec;
    settings.record_taken = std::make_shared<std::atomic<bool>>(false);
  }
  // Runs are parallel at the level of whole runs; OpenCV's own threads would only compete.
  if (settings.jobs > 1) cv::setNumThreads(1);

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<ExperimentReport> reports;
  int errors = 0;
  for (const auto& [path, sc] : loaded) {
    if (settings.verbose) std::cerr << "running " << sc.name << " (" << path << ")\n";
    ExperimentReport r = runExperiment(path, sc, settings);
    errors += r.status == "error";
    if (!json) std::cout << formatReportText(r) << std::flush;
    reports.push_back(std::move(r));
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (settings.recorder) {
    const auto st = settings.recorder->close();
    const auto stats = settings.recorder->stats();
    std::cerr << "recorded " << stats.written << " messages to " << record_path
              << (stats.dropped ? " (" + std::to_string(stats.dropped) + " dropped)" : std::string())
              << (st ? "" : ": " + st.message()) << "\n";
  }
  if (json) {
    std::cout << formatReportsJson(reports, total);
  } else {
    int met = 0, goals = 0;
    for (const auto& r : reports)
      for (const auto& g : r.goals) {
        ++goals;
        met += g.met;
      }
    std::cout << "summary: " << met << "/" << goals << " goals met, " << reports.size() << " experiment(s)";
    if (errors) std::cout << ", " << errors << " failed";
    std::cout << ", " << fixed(total, 1) << " s wall, jobs " << settings.jobs << (settings.quick ? ", quick" : "")
              << "\n";
  }
  return errors ? 1 : 0;
}

}  // namespace

HEED_COMMAND("run", "replay the papers' experiments in the simulator and score them", runCommand);
