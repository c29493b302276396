// heed-bench sim: how fast the simulator renders (stereo pair / RGB-D with ground truth),
// steps its physics and casts its sonars, on one core.
#include <filesystem>
#include <iostream>

#include "app/bench/bench_support.h"
#include "app/common/command_registry.h"
#include "robot/sim/sim_world.h"

namespace heed::bench {
namespace {

namespace fs = std::filesystem;

const char* kSimUsage =
    "usage: heed-bench sim [--scenario FILE] [--frames N] [--quick] [--json]\n"
    "  Renders N frames (default 200; --quick 40) of a scenario (default\n"
    "  resources/scenarios/crowd.scn) while its people walk, at 320x240 and 640x480, stereo\n"
    "  and RGB-D, with ground truth; times physics steps and sonar scans too.\n";

std::string defaultScenario() {
  for (const char* p : {"resources/scenarios/crowd.scn", "../resources/scenarios/crowd.scn",
                        "../../resources/scenarios/crowd.scn"})
    if (fs::exists(p)) return p;
  return "resources/scenarios/crowd.scn";
}

int runSim(const std::vector<std::string>& args) {
  ArgParser parser({"--json", "--quick", "--help", "-h"}, {"--frames", "--scenario"});
  if (!parser.parse(args)) {
    std::cerr << "heed-bench sim: " << parser.error() << "\n" << kSimUsage;
    return 2;
  }
  if (parser.has("--help") || parser.has("-h")) {
    std::cout << kSimUsage;
    return 0;
  }
  int frames = 0;
  if (!parser.intValue("--frames", parser.has("--quick") ? 40 : 200, frames) || frames < 1) {
    std::cerr << "heed-bench sim: --frames must be a number ≥ 1\n";
    return 2;
  }
  const std::string path = parser.value("--scenario", defaultScenario());
  auto loaded = robot::sim::SimWorld::load(path);
  if (!loaded) {
    std::cerr << "heed-bench sim: " << loaded.message() << "\n";
    return 1;
  }
  auto world = *loaded;
  JsonValue report = JsonValue::object();
  report.set("command", "heed-bench sim");
  report.set("scenario", path);
  report.set("frames", frames);
  Table table({"mode", "frames", "wall median ms", "wall p95 ms", "CPU median ms", "CPU p95 ms"},
              "Simulator rendering (one core, ground truth included)");
  std::vector<Goal> goals;
  JsonValue modes = JsonValue::array();
  for (bool rgbd : {false, true}) {
    for (auto [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
      robot::sim::CameraSpec cam = world->scenario().camera;
      cam.width = w;
      cam.height = h;
      cam.rgbd = rgbd;
      std::vector<double> wall, cpu;
      for (int i = 0; i < frames + 5; ++i) {
        world->step(1.0 / 15);
        Stopwatch sw;
        CpuStopwatch cw;
        auto f = world->render(cam);
        if (!f) {
          std::cerr << "heed-bench sim: " << f.message() << "\n";
          return 1;
        }
        if (i >= 5) {
          wall.push_back(sw.elapsedMs());
          cpu.push_back(cw.elapsedMs());
        }
      }
      const std::string name = std::string(rgbd ? "RGB-D " : "stereo pair ") + std::to_string(w) + "x" + std::to_string(h);
      const TimingStats sw = computeStats(wall), sc = computeStats(cpu);
      table.addRow({name, std::to_string(frames), formatNumber(sw.median, 1), formatNumber(sw.p95, 1),
                    formatNumber(sc.median, 1), formatNumber(sc.p95, 1)});
      JsonValue m = JsonValue::object();
      m.set("mode", name);
      m.set("wall", toJson(sw));
      m.set("cpu", toJson(sc));
      modes.push(m);
      if (!rgbd && w == 320) {
        Goal g{"stereo pair 320x240 render, median", sw.median, 20.0, "ms"};
        g.measured_cpu = sc.median;
        goals.push_back(g);
      }
    }
  }
  report.set("render", modes);
  // Physics and sonars.
  std::vector<double> step_ms, sonar_ms;
  for (int i = 0; i < frames; ++i) {
    Stopwatch a;
    world->step(1.0 / 15);
    step_ms.push_back(a.elapsedMs());
    Stopwatch b;
    (void)world->sonars();
    sonar_ms.push_back(b.elapsedMs());
  }
  const TimingStats st = computeStats(step_ms), so = computeStats(sonar_ms);
  report.set("step_1_15s", toJson(st));
  report.set("sonar_scan", toJson(so));
  goals.push_back({"physics: simulated s per wall s", (1.0 / 15) / std::max(1e-9, st.median / 1000), 1.0, "x", true});
  JsonValue gj = JsonValue::array();
  for (const auto& g : goals) gj.push(toJson(g));
  report.set("goals", gj);
  if (parser.has("--json")) {
    std::cout << report.dump() << "\n";
    return 0;
  }
  std::cout << "scenario " << path << " (" << world->scenario().people.size() << " people)\n\n";
  table.print(std::cout);
  std::cout << "\nphysics step of 1/15 s: median " << formatNumber(st.median, 3) << " ms; 16-sonar scan: median "
            << formatNumber(so.median, 3) << " ms\n\n";
  printGoals(std::cout, goals, "Goals (issue 4)");
  return 0;
}

}  // namespace
}  // namespace heed::bench

HEED_COMMAND("sim", "simulator speed: stereo / RGB-D rendering with ground truth, physics, sonars",
             heed::bench::runSim);
