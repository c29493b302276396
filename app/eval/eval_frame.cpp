// heed-eval frame: runs the perception pipeline once on a user's RGB-D or stereo frame and
// prints the candidates and per-stage timings (a short table, or one JSON object).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/common/cli.h"
#include "app/common/command_registry.h"
#include "app/common/json_output.h"
#include "app/common/resource_dir.h"
#include "app/common/statistics.h"
#include "core/geometry/camera_model.h"
#include "core/io/rgbd_camera_file.h"
#include "core/pipeline/perception_pipeline.h"

namespace {

using namespace heed::core;
using heed::app::Json;

struct FrameCommand {
  std::vector<std::string> rgbd, stereo;  // two image files each
  std::string camera, calib;
  double height = 1.0, tilt_deg = 0.0;
  int repeat = 1;
  bool json = false, no_faces = false;
};

int fail(const std::string& message) {
  std::cerr << "heed-eval frame: " << message << "\n";
  return 1;
}

// The frame and the options it needs (map range, disparities), from the command line.
Result<SensorFrame> loadFrame(const FrameCommand& c, PerceptionOptions& options) {
  if (!c.rgbd.empty()) {
    if (c.camera.empty()) return makeError("--rgbd needs --camera META.yaml");
    // A Kinect-class camera sees people up to ~10 m away.
    options.plan_view.grid.x_max = 10.0;
    options.plan_view.z_max = 10.0;
    return loadRgbdFrame(c.rgbd[0], c.rgbd[1], c.camera);
  }
  if (c.calib.empty()) return makeError("--stereo needs --calib calib.txt");
  auto calib = loadMiddleburyCalib(c.calib);
  if (!calib) return calib.error();
  SensorFrame frame;
  frame.kind = FrameKind::Stereo;
  frame.left = cv::imread(c.stereo[0], cv::IMREAD_COLOR);
  frame.right = cv::imread(c.stereo[1], cv::IMREAD_COLOR);
  if (frame.left.empty()) return makeError("cannot read left image '" + c.stereo[0] + "'");
  if (frame.right.empty()) return makeError("cannot read right image '" + c.stereo[1] + "'");
  frame.stereo = calib->calib;
  if (calib->ndisp > 0) options.stereo.num_disparities = (calib->ndisp + 15) / 16 * 16;
  return frame;
}

// Runs the frame `repeat` times; the timings are the median of each stage (the first run pays
// for warm-up).
Result<PerceptionResult> processRepeated(PerceptionPipeline& pipeline, SensorFrame& frame,
                                         int repeat) {
  auto r = pipeline.process(frame);
  if (!r || repeat <= 1) return r;
  std::vector<StageTimings> all{r->timings};
  for (int i = 1; i < repeat; ++i) {
    frame.stamp += 0.1;
    auto again = pipeline.process(frame);
    if (!again) return again;
    all.push_back(again->timings);
  }
  auto median = [&](double StageTimings::*field) {
    std::vector<double> v;
    for (const auto& t : all) v.push_back(t.*field);
    return heed::app::median(std::move(v));
  };
  StageTimings& t = r->timings;
  for (auto field : {&StageTimings::stereo, &StageTimings::projection, &StageTimings::candidates,
                     &StageTimings::faces, &StageTimings::tracking, &StageTimings::attention,
                     &StageTimings::interest, &StageTimings::total})
    t.*field = median(field);
  return r;
}

void printText(const PerceptionResult& r) {
  std::printf("%zu candidates\n", r.candidates.size());
  for (const auto& c : r.candidates)
    std::printf("  x %.2f m  y %.2f m  height %.2f m  L %.3f  bbox [%d %d %d %d]  face %s\n",
                c.base.x(), c.base.y(), c.height_region, c.likelihood, c.bbox.x, c.bbox.y,
                c.bbox.width, c.bbox.height, c.face ? "yes" : "no");
  const auto& t = r.timings;
  std::printf(
      "timings (ms): stereo %.2f  projection %.2f  candidates %.2f  faces %.2f  "
      "tracking %.2f  total %.2f\n",
      t.stereo, t.projection, t.candidates, t.faces, t.tracking, t.total);
}

Json frameJson(const std::string& mode, const SensorFrame& frame, const PerceptionResult& r) {
  Json candidates = Json::array();
  for (const auto& c : r.candidates)
    candidates.push_back(
        {{"x", c.base.x()},
         {"y", c.base.y()},
         {"height", c.height_region},
         {"likelihood", c.likelihood},
         {"occupancy_region", c.occupancy_region},
         {"distance", c.distance},
         {"bbox", {c.bbox.x, c.bbox.y, c.bbox.width, c.bbox.height}},
         {"head_roi", {c.head_roi.x, c.head_roi.y, c.head_roi.width, c.head_roi.height}},
         {"face", c.face}});
  const auto& t = r.timings;
  return {{"mode", mode},
          {"width", frame.image().cols},
          {"height", frame.image().rows},
          {"candidates", std::move(candidates)},
          {"timings_ms",
           {{"stereo", t.stereo},
            {"projection", t.projection},
            {"candidates", t.candidates},
            {"faces", t.faces},
            {"tracking", t.tracking},
            {"attention", t.attention},
            {"interest", t.interest},
            {"total", t.total}}}};
}

int runFrame(const FrameCommand& c) {
  if (c.rgbd.empty() && c.stereo.empty()) return fail("give --rgbd or --stereo (see --help)");
  PerceptionOptions options;
  options.interest_file = heed::app::interestFile();
  options.verify_faces = !c.no_faces;
  options.mount.height = c.height;
  auto loaded = loadFrame(c, options);
  if (!loaded) return fail(loaded.message());
  SensorFrame frame = std::move(*loaded);
  frame.ptu.tilt = c.tilt_deg * std::numbers::pi / 180.0;
  auto pipeline = PerceptionPipeline::create(options);
  if (!pipeline) return fail(pipeline.message());
  auto r = processRepeated(*pipeline, frame, c.repeat);
  if (!r) return fail(r.message());
  if (c.json)
    heed::app::printJson(std::cout, frameJson(c.rgbd.empty() ? "stereo" : "rgbd", frame, *r), 9,
                         -1);
  else
    printText(*r);
  return 0;
}

heed::app::CommandAction defineFrame(CLI::App& cmd) {
  auto c = std::make_shared<FrameCommand>();
  auto* rgbd = cmd.add_option("--rgbd", c->rgbd, "colour and depth image of an RGB-D frame")
                   ->expected(2)
                   ->type_name("COLOR.png DEPTH.png");
  auto* stereo =
      cmd.add_option("--stereo", c->stereo, "left and right image of a rectified stereo pair")
          ->expected(2)
          ->type_name("LEFT.png RIGHT.png");
  rgbd->excludes(stereo);
  cmd.add_option(
      "--camera", c->camera,
      "YAML with intrinsics {fx, fy, cx, cy, width, height, depth_scale} and optionally "
      "ground_plane.coefficients [a, b, c, d] (camera frame), which then gives the camera pose");
  cmd.add_option("--calib", c->calib, "Middlebury 2014 calib.txt");
  cmd.add_option("--height", c->height, "camera height above the floor (m)")
      ->check(heed::app::inRange(0, 10));
  cmd.add_option("--tilt-deg", c->tilt_deg, "camera tilt (degrees, up positive)")
      ->check(heed::app::inRange(-90, 90));
  cmd.add_option("--repeat", c->repeat, "run the frame N times and report the median timings")
      ->check(CLI::Range(1, 10000));
  cmd.add_flag("--no-faces", c->no_faces, "skip face verification");
  cmd.add_flag("--json", c->json, "print JSON (default: a short table)");
  return [c] { return runFrame(*c); };
}

}  // namespace

HEED_COMMAND("frame", "run perception once on an RGB-D or stereo frame (JSON with --json)",
             defineFrame);
