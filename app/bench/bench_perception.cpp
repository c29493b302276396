// heed-bench perception: per-stage cost of the perception pipeline (core/README.md §12, issue 2) on
// one core, at 320x240 and 640x480, against the number of people, the cell size and the region
// size; allocations per frame after warm-up; peak resident memory; optionally the real
// frames of the shared data folder. Prints a table beside the papers' figures (or --json).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/bench/perception_report.h"
#include "app/bench/synthetic_scene.h"
#include "app/common/cli.h"
#include "app/common/command_registry.h"
#include "app/common/resource_dir.h"

namespace heed::app::bench {
namespace {

namespace fs = std::filesystem;

struct PerceptionCommand {
  PerceptionBenchOptions options;
  bool json = false, quick = false;
  std::string save_frames;
  CLI::Option* frames_option = nullptr;
};

// The first synthetic frame of each scene as PNG, to look at what is timed.
int saveFrames(const fs::path& out) {
  fs::create_directories(out);
  for (auto [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
    SyntheticSceneOptions o;
    o.width = w;
    o.height = h;
    o.people = 3;
    o.stereo = true;
    o.face_image_path = SyntheticScene::findFacePhoto();
    o.frames = 1;
    const core::SensorFrame f = SyntheticScene::make(o).frame(0);
    const std::string tag = std::to_string(w) + "x" + std::to_string(h);
    cv::imwrite((out / ("synthetic_" + tag + "_left.png")).string(), f.left);
    cv::imwrite((out / ("synthetic_" + tag + "_right.png")).string(), f.right);
  }
  std::cout << "wrote synthetic frames to " << out.string() << "\n";
  return 0;
}

int runPerception(PerceptionCommand& c) {
  if (!c.frames_option->count()) c.options.frames = c.quick ? 40 : 200;
  if (!c.save_frames.empty()) return saveFrames(c.save_frames);
  cv::setNumThreads(1);  // one core, as the budgets are stated
  auto report = measurePerception(c.options);
  if (!report) {
    std::cerr << "heed-bench perception: " << report.message() << "\n";
    return 1;
  }
  const auto goals = perceptionGoals(*report);
  if (c.json)
    app::printJson(std::cout, perceptionJson(*report, goals));
  else
    printPerceptionText(std::cout, *report, goals);
  return 0;
}

app::CommandAction definePerception(CLI::App& cmd) {
  auto c = std::make_shared<PerceptionCommand>();
  c->options.scenario_path = app::resourcePath("scenarios/crowd.scn");
  c->frames_option =
      cmd.add_option("--frames", c->options.frames,
                     "measured frames per run, after a warm-up (default 200, --quick 40)")
          ->check(CLI::Range(1, 1000000))
          ->default_str("200");
  cmd.add_flag("--quick", c->quick,
               "40 frames per run (fewer than the 200 the budgets are stated for)");
  cmd.add_option("--data", c->options.data_dir,
                 "the shared data folder: also time rgbd/five_people and stereo/motorcycle")
      ->check(CLI::ExistingDirectory);
  cmd.add_option("--scenario", c->options.scenario_path,
                 "simulator scenario also timed at 320x240 and 640x480; 'none' skips it")
      ->default_str("resources/scenarios/crowd.scn");
  cmd.add_option("--save-frames", c->save_frames,
                 "write the first synthetic frame of each scene as PNG to this folder and exit");
  cmd.add_flag("--json", c->json, "print one JSON object instead of the tables");
  cmd.footer(
      "Times every stage of the perception pipeline on one core (cv::setNumThreads(1)): median\n"
      "and p95 after a warm-up, at 320x240 and 640x480, against people in view (1, 3, 10), cell\n"
      "size (0.01, 0.03, 0.05 m) and region size zeta_R (0.3, 0.6, 0.9 m); allocations per\n"
      "frame after warm-up; peak RSS. Frames are synthesised (ray-cast textured people, floor\n"
      "and walls).");
  return [c] { return runPerception(*c); };
}

}  // namespace
}  // namespace heed::app::bench

HEED_COMMAND("perception",
             "per-stage timing, allocations and memory of the perception pipeline (one core)",
             heed::app::bench::definePerception);
