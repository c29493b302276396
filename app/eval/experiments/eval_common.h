#pragma once
// Shared machinery of `heed-eval run` and `heed-eval calibrate`: run settings and their
// options, the report every experiment fills (printed as text or JSON), the per-run simulation loop
// (SimWorld render → PerceptionPipeline → scoring callback), PTU policies driven from ground
// truth, and a small thread pool for independent runs.
// Threading: a RunSettings / ExperimentReport is a plain value. runParallel() calls each task
// on one of its threads; tasks must not share a SimWorld or a PerceptionPipeline.
#include <atomic>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/common/goals.h"
#include "app/common/json_output.h"
#include "app/common/report_table.h"
#include "app/common/statistics.h"
#include "core/common/result.h"
#include "core/pipeline/perception_options.h"
#include "core/pipeline/perception_result.h"
#include "robot/sim/ground_truth.h"
#include "robot/sim/scenario.h"
#include "robot/sim/sim_world.h"

namespace heed::net {
class SessionRecorder;
}

namespace heed::app::eval {

// What the user asked for on the command line (shared by every experiment of one call).
struct RunSettings {
  int jobs = 1;                    // parallel runs
  uint64_t seed = 0;               // 0 = the scenario's own seed (+ run parameters)
  bool quick = false;              // smoke test: a few seconds per run, few runs
  double seconds = 0;              // > 0: cap on simulated seconds per run
  robot::sim::ScenarioParams set;  // fixed parameters (removed from the sweeps)
  // Likelihood / candidate overrides (negative = keep the perception default).
  double mu_o = -1, sigma_o = -1, theta_min = -1;
  // --record: the first run that starts records its frames and results here (then the
  // flag is taken; other runs are not recorded).
  std::shared_ptr<net::SessionRecorder> recorder;
  std::shared_ptr<std::atomic<bool>> record_taken;
  bool verbose = false;  // progress on stderr
  // PTU policy of Tables I/II: "scenario" (still camera as the scenario sets it, as the
  // paper's) or "fixate" (on the true person). Empty = the experiment's default.
  std::string ptu;
  // --dump DIR: Tables I/II write the left image and a line of numbers of (up to 10 per run)
  // failed frames there, for looking into misses.
  std::string dump_dir;
  // Table III's Inspect-Around-like sweep.
  double sweep_amplitude_deg = 60, sweep_speed_deg_s = 110, sweep_tilt_deg = 10;
  // "attend": the sweep stops on a tentative track (a candidate without a face yet) to let
  // its face be verified, as Look For Person would; "plain": sweep only.
  std::string sweep_mode = "attend";
  // Where candidates come from: "likelihood" (the multi-agent paper's map) or "background"
  // (the fuzzy paper's objects above a background height map; every run then starts with
  // its registration, the people entering only after it).
  std::string detector = "likelihood";
  // --interest: the interest rule base, a name or an FLL file (app::interestFile(name)).
  std::string interest;  // empty: the default
};

// One experiment's result: its tables and goals, printed as text or JSON.
struct ExperimentReport {
  std::string scenario;       // scenario name
  std::string experiment;     // table1 … / interest / mot
  std::string title;          // human heading
  std::string status = "ok";  // "ok", "skipped", "error"
  std::string message;        // why skipped / what failed
  std::string protocol;       // how it was measured (PTU policy, gates, counted frames)
  std::vector<ReportTable> tables;
  std::vector<Goal> goals;
  long runs = 0, frames = 0;
  double wall_seconds = 0;
};

// A goal of core/README.md §11 as the experiments state it: "≥ 98 %", a whole-number limit.
Goal specGoal(std::string name, double measured, double limit, std::string unit,
              bool higher_is_better);

// A scenario argument → file: an existing path, or NAME → <resources>/scenarios/NAME.scn.
core::Result<std::string> resolveScenario(const std::string& arg);

// Declares the options `heed-eval run` and `heed-eval calibrate` share on `cmd`: --json,
// --quick, --verbose, --jobs N, --seed S, --seconds S, --set NAME=VALUE (repeatable).
void addSharedRunOptions(CLI::App& cmd, RunSettings& settings, bool& json);

// Resolves and parses every named scenario (with settings.set applied) before anything runs,
// so nothing runs half-configured: the first problem is the error.
core::Result<std::vector<std::pair<std::string, robot::sim::Scenario>>> loadScenarios(
    const std::vector<std::string>& names, const robot::sim::ScenarioParams& set);

// The runs to make for a scenario: its sweeps with settings.set removed, reduced for --quick
// (first and last value of the first sweep, first value of the others).
std::vector<robot::sim::ScenarioParams> plannedRuns(const robot::sim::Scenario& scenario,
                                                    const RunSettings& settings);

// Perception options for a scenario's camera: mount from the scenario, disparity range wide
// enough for 0.6 m at its focal length, plus the settings' likelihood overrides.
core::PerceptionOptions perceptionOptionsFor(const robot::sim::Scenario& scenario,
                                             const RunSettings& settings);

// One processed frame, handed to an experiment's scoring callback.
struct FrameContext {
  const robot::sim::FrameTruth& truth;
  const core::SensorFrame& frame;
  const core::PerceptionResult& result;
  robot::sim::SimWorld& world;
  long index = 0;             // processed frame number in this run
  double process_ms = 0;      // wall time of PerceptionPipeline::process
  double process_cpu_ms = 0;  // CPU time of this thread in it (unaffected by other load)
};

// Called before each render (to drive the PTU / robot from the truth) and after each
// processed frame (to score). Returning false from after() ends the run early.
struct RunHooks {
  std::function<void(robot::sim::SimWorld&, const robot::sim::WorldTruth&)> before;
  std::function<bool(const FrameContext&)> after;
};

struct RunOutcome {
  long frames = 0;
  double sim_seconds = 0;
};

// Loads the scenario with `params`, creates a pipeline, and steps it: render, process, score,
// advance by `stride` camera periods, until the scenario (or settings.seconds / --quick cap)
// ends. `recorder` (may be null) receives the sensor frames and results.
core::Result<RunOutcome> simulateRun(const std::string& path,
                                     const robot::sim::ScenarioParams& params,
                                     const RunSettings& settings, const RunHooks& hooks,
                                     int stride = 1, double quick_seconds = 2.0,
                                     net::SessionRecorder* recorder = nullptr,
                                     const core::PerceptionOptions* options = nullptr);

// PTU policy "fixate": pan at the person's true direction (from the PTU axis), tilt so that
// the person's [0.5 m, top] span is centred in the image, raised if needed until the top of
// the head (+0.15 m) is inside it. Clamped to the PTU limits.
core::PtuAngles fixateAngles(const robot::sim::Scenario& scenario,
                             const robot::sim::PersonTruth& p);

// Nearest element to `p` among `pts` within `gate` (m); −1 if none.
int nearestWithin(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& pts, double gate);

// Runs tasks[i] for every i on `jobs` threads; a task's exception becomes its error text.
std::vector<std::string> runParallel(int jobs, const std::vector<std::function<void()>>& tasks);

// Every planned run of the scenario through `run(params, index)` on settings.jobs threads:
// the results in run order, and per run the text of an exception it threw (empty if none).
template <class Run, class Fn>
std::pair<std::vector<Run>, std::vector<std::string>> runPlanned(const robot::sim::Scenario& sc,
                                                                 const RunSettings& settings,
                                                                 Fn run) {
  const auto runs = plannedRuns(sc, settings);
  std::vector<Run> slots(runs.size());
  std::vector<std::function<void()>> tasks;
  for (std::size_t i = 0; i < runs.size(); ++i)
    tasks.push_back([&, i] { slots[i] = run(runs[i], i); });
  auto thrown = runParallel(settings.jobs, tasks);
  return {std::move(slots), std::move(thrown)};
}

// An experiment's report with the scenario's name, experiment and a title filled in.
ExperimentReport newReport(const robot::sim::Scenario& sc, std::string title, std::string protocol);

// Param value as a number (NaN if absent / not a number).
double paramNumber(const robot::sim::ScenarioParams& p, const std::string& key);
std::string paramText(const robot::sim::ScenarioParams& p, const std::string& key);

// Printing.
std::string formatReportText(const ExperimentReport& r);
Json reportsJson(const std::vector<ExperimentReport>& reports, double total_seconds);
// Prints as JSON with the precision the experiments are stated to.
void printReportsJson(std::ostream& os, const std::vector<ExperimentReport>& reports,
                      double total_seconds);

}  // namespace heed::app::eval
