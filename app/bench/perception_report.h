#pragma once
// What `heed-bench perception` measures, as one value: measurePerception() fills it, and the
// goals, the JSON and the text are made from it by the functions below (so every printer
// shows the same figures). Single-threaded.
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "app/bench/perception_runs.h"
#include "app/common/goals.h"
#include "app/common/json_output.h"
#include "app/common/stopwatch.h"
#include "core/common/result.h"

namespace heed::app::bench {

struct PerceptionBenchOptions {
  int frames = 200;           // measured frames per run (after kWarmupFrames)
  std::string data_dir;       // shared data folder; empty: no real frames
  std::string scenario_path;  // simulator scenario; "none": skipped
};

// Region size ζ_R: the likelihood map alone and the whole pipeline.
struct ZetaResult {
  double zeta = 0;
  int window = 0;  // cells
  std::vector<double> likelihood, likelihood_cpu;
  Samples run;
};

struct PerceptionReport {
  PerceptionBenchOptions options;
  std::string face_photo;
  double load_start = -1;
  app::Stopwatch wall;
  std::vector<std::pair<std::string, Samples>> resolution;  // stereo, 3 people: 320x240, 640x480
  double rss_after_640 = -1;
  StageCosts stage_allocs;                                      // stages one by one, 320x240
  std::vector<std::pair<int, Samples>> people, people_nofaces;  // RGB-D 320x240, 1 / 3 / 10
  std::vector<std::pair<double, Samples>> cells;                // cell size, m
  std::vector<ZetaResult> zetas;
  std::vector<std::pair<std::string, Samples>> real;  // frames of the shared data folder
  std::vector<std::string> real_notes;                // what was not found there
  std::vector<std::pair<std::string, Samples>> sim;   // simulator, 320x240 and 640x480
  std::vector<double> sim_render_ms;
  std::string sim_note;
  double rss = -1;  // peak RSS at the end, MiB
};

core::Result<PerceptionReport> measurePerception(const PerceptionBenchOptions& options);

// A run besides the two resolution runs, named for the allocation summary.
struct NamedRun {
  std::string name;
  const Samples* samples;
};
std::vector<NamedRun> otherRuns(const PerceptionReport& r);
// Cost of each extra person from 1 to 10 people without face detection (ms; wall or CPU).
double extraPersonMs(const PerceptionReport& r, bool cpu);

// Issue 2 / core/README.md §12 budgets.
std::vector<app::Goal> perceptionGoals(const PerceptionReport& r);

app::Json perceptionJson(const PerceptionReport& r, const std::vector<app::Goal>& goals);
void printPerceptionText(std::ostream& os, const PerceptionReport& r,
                         const std::vector<app::Goal>& goals);

}  // namespace heed::app::bench
