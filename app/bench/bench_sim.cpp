// heed-bench sim: how fast the simulator renders (stereo pair / RGB-D with ground truth),
// steps its physics and casts its sonars, on one core.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/common/cli.h"
#include "app/common/command_registry.h"
#include "app/common/goals.h"
#include "app/common/json_output.h"
#include "app/common/report_table.h"
#include "app/common/resource_dir.h"
#include "app/common/statistics.h"
#include "app/common/stopwatch.h"
#include "robot/sim/sim_world.h"

namespace heed::app::bench {
namespace {

namespace fs = std::filesystem;
using app::formatNumber;
using app::Json;

struct SimOptions {
  std::string scenario;
  int frames = 200;
  bool quick = false, json = false;
  CLI::Option* frames_option = nullptr;
};

struct RenderTiming {
  std::string mode;
  app::SampleStats wall, cpu;
};

std::string defaultScenario() { return app::resourcePath("scenarios/crowd.scn"); }

Json statsJson(const app::SampleStats& s) {
  return {{"count", s.count}, {"median", s.median}, {"p95", s.p95},      {"mean", s.mean},
          {"min", s.min},     {"max", s.max},       {"stddev", s.stddev}};
}

core::Result<RenderTiming> timeRendering(robot::sim::SimWorld& world, int frames, int w, int h,
                                         bool rgbd) {
  robot::sim::CameraSpec cam = world.scenario().camera;
  cam.width = w;
  cam.height = h;
  cam.rgbd = rgbd;
  std::vector<double> wall, cpu;
  for (int i = 0; i < frames + 5; ++i) {
    world.step(1.0 / 15);
    app::Stopwatch sw;
    app::CpuStopwatch cw;
    auto f = world.render(cam);
    if (!f) return f.error();
    if (i >= 5) {
      wall.push_back(sw.elapsedMs());
      cpu.push_back(cw.elapsedMs());
    }
  }
  const std::string mode =
      std::string(rgbd ? "RGB-D " : "stereo pair ") + std::to_string(w) + "x" + std::to_string(h);
  return RenderTiming{mode, app::summarize(wall), app::summarize(cpu)};
}

int runSim(SimOptions& o) {
  if (!o.frames_option->count()) o.frames = o.quick ? 40 : 200;
  if (o.scenario.empty()) o.scenario = defaultScenario();
  auto loaded = robot::sim::SimWorld::load(o.scenario);
  if (!loaded) {
    std::cerr << "heed-bench sim: " << loaded.message() << "\n";
    return 1;
  }
  auto world = *loaded;
  std::vector<RenderTiming> renders;
  for (bool rgbd : {false, true})
    for (auto [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
      auto t = timeRendering(*world, o.frames, w, h, rgbd);
      if (!t) {
        std::cerr << "heed-bench sim: " << t.message() << "\n";
        return 1;
      }
      renders.push_back(std::move(*t));
    }
  // Physics and sonars.
  std::vector<double> step_ms, sonar_ms;
  for (int i = 0; i < o.frames; ++i) {
    app::Stopwatch a;
    world->step(1.0 / 15);
    step_ms.push_back(a.elapsedMs());
    app::Stopwatch b;
    (void)world->sonars();
    sonar_ms.push_back(b.elapsedMs());
  }
  const app::SampleStats st = app::summarize(step_ms), so = app::summarize(sonar_ms);
  app::Goal render_goal{"stereo pair 320x240 render, median", renders[0].wall.median, 20.0, "ms"};
  render_goal.measured_cpu = renders[0].cpu.median;
  const std::vector<app::Goal> goals = {
      render_goal,
      {"physics: simulated s per wall s", (1.0 / 15) / std::max(1e-9, st.median / 1000), 1.0, "x",
       true}};
  if (o.json) {
    Json modes = Json::array();
    for (const auto& r : renders)
      modes.push_back({{"mode", r.mode}, {"wall", statsJson(r.wall)}, {"cpu", statsJson(r.cpu)}});
    app::printJson(std::cout, Json{{"command", "heed-bench sim"},
                                   {"scenario", o.scenario},
                                   {"frames", o.frames},
                                   {"render", std::move(modes)},
                                   {"step_1_15s", statsJson(st)},
                                   {"sonar_scan", statsJson(so)},
                                   {"goals", app::toJson(goals)}});
    return 0;
  }
  app::ReportTable table(
      {"mode", "frames", "wall median ms", "wall p95 ms", "CPU median ms", "CPU p95 ms"},
      "Simulator rendering (one core, ground truth included)");
  for (const auto& r : renders)
    table.addRow({r.mode, std::to_string(o.frames), formatNumber(r.wall.median, 1),
                  formatNumber(r.wall.p95, 1), formatNumber(r.cpu.median, 1),
                  formatNumber(r.cpu.p95, 1)});
  std::cout << "scenario " << o.scenario << " (" << world->scenario().people.size()
            << " people)\n\n";
  table.print(std::cout);
  std::cout << "\nphysics step of 1/15 s: median " << formatNumber(st.median, 3)
            << " ms; 16-sonar scan: median " << formatNumber(so.median, 3) << " ms\n\n";
  app::printGoals(std::cout, goals, "Goals (issue 4)");
  return 0;
}

app::CommandAction defineSim(CLI::App& cmd) {
  auto o = std::make_shared<SimOptions>();
  cmd.add_option("--scenario", o->scenario,
                 "scenario file (default resources/scenarios/crowd.scn)");
  o->frames_option =
      cmd.add_option("--frames", o->frames, "rendered frames per mode (default 200, --quick 40)")
          ->check(CLI::Range(1, 1000000));
  cmd.add_flag("--quick", o->quick, "40 frames per mode");
  cmd.add_flag("--json", o->json, "print one JSON object instead of the tables");
  cmd.footer(
      "Renders frames of a scenario while its people walk, at 320x240 and 640x480, stereo and\n"
      "RGB-D, with ground truth; times physics steps and sonar scans too.");
  return [o] { return runSim(*o); };
}

}  // namespace
}  // namespace heed::app::bench

HEED_COMMAND("sim", "simulator speed: stereo / RGB-D rendering with ground truth, physics, sonars",
             heed::app::bench::defineSim);
