// heed-eval render: renders one frame of a scenario to PNGs (stereo pair or colour + depth,
// plus false-colour depth and person-id images) to look at what the simulator produces.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/common/cli.h"
#include "app/common/command_registry.h"
#include "app/common/statistics.h"
#include "app/common/stopwatch.h"
#include "robot/sim/sim_world.h"

namespace {

using heed::robot::sim::CameraSpec;
using heed::robot::sim::SimWorld;

cv::Mat depthVis(const cv::Mat& depth_m, double max_m) {
  cv::Mat u8;
  depth_m.convertTo(u8, CV_8UC1, -255.0 / max_m, 255.0);
  cv::Mat vis;
  cv::applyColorMap(u8, vis, cv::COLORMAP_TURBO);
  vis.setTo(cv::Scalar(0, 0, 0), depth_m <= 0);
  return vis;
}

struct RenderCommand {
  std::string scenario, out, size = "320x240";
  bool rgbd = false;
  double time = 0;
  uint64_t seed = 0;
  int repeat = 1;
  std::vector<std::string> params;
};

// Renders the frame `repeat` times; returns the last frame and the median wall and CPU ms.
struct Rendered {
  heed::core::Result<heed::robot::sim::RenderedFrame> frame;
  double ms = 0, cpu_ms = 0;
};

Rendered renderTimed(SimWorld& w, const CameraSpec& cam, int repeat) {
  // CPU time of this thread is measured too: on a busy machine it is the fairer figure.
  std::vector<double> times, cpu;
  auto frame = w.render(cam);
  for (int r = 0; r < repeat; ++r) {
    heed::app::Stopwatch wall;
    heed::app::CpuStopwatch c;
    frame = w.render(cam);
    cpu.push_back(c.elapsedMs());
    times.push_back(wall.elapsedMs());
  }
  return {std::move(frame), heed::app::median(times), heed::app::median(cpu)};
}

void writeImages(const RenderCommand& c, const std::string& tag,
                 const heed::robot::sim::RenderedFrame& frame) {
  std::filesystem::create_directories(c.out);
  auto write = [&](const std::string& name, const cv::Mat& m) {
    const std::string p = (std::filesystem::path(c.out) / (name + "_" + tag + ".png")).string();
    cv::imwrite(p, m);
    std::printf("wrote %s\n", p.c_str());
  };
  const auto& f = frame.frame;
  if (!c.rgbd) {
    write("left", f.left);
    write("right", f.right);
  } else {
    write("color", f.color);
    write("depth_mm", f.depth);
    cv::Mat m;
    f.depth.convertTo(m, CV_32FC1, f.depth.type() == CV_16UC1 ? f.rgbd.depth_scale : 1.0);
    write("depth_vis", depthVis(m, 8.0));
  }
  write("depth_truth_vis", depthVis(frame.truth.depth, 8.0));
  cv::Mat ids;
  frame.truth.ids.convertTo(ids, CV_8UC1, 40.0);
  cv::applyColorMap(ids, ids, cv::COLORMAP_JET);
  ids.setTo(cv::Scalar(0, 0, 0), frame.truth.ids == 0);
  write("ids", ids);
}

void printViews(const heed::robot::sim::RenderedFrame& frame) {
  for (const auto& v : frame.truth.views) {
    const auto& p = frame.truth.world.people[v.id];
    std::printf(
        "  %s at %.2f m, %.0f deg: visible %.0f%% (%d px), face %s %.1f px, looking %s, interact "
        "%s\n",
        p.name.c_str(), p.distance, p.angle * 180 / std::numbers::pi, 100 * v.visible_fraction,
        v.visible_pixels, v.face_visible ? "visible" : "hidden", v.face_size_px,
        p.looking_at_robot ? "yes" : "no", p.wants_to_interact ? "yes" : "no");
  }
}

int run(const RenderCommand& c) {
  int width = 0, height = 0;
  char rest = 0;
  if (std::sscanf(c.size.c_str(), "%dx%d%c", &width, &height, &rest) != 2 || width < 16 ||
      height < 16) {
    std::fprintf(stderr, "heed-eval render: --size needs WIDTHxHEIGHT (e.g. 640x480), got '%s'\n",
                 c.size.c_str());
    return 2;
  }
  heed::robot::sim::ScenarioParams params;
  for (const auto& p : c.params) params[p.substr(0, p.find('='))] = p.substr(p.find('=') + 1);
  auto world = SimWorld::load(c.scenario, params, c.seed);
  if (!world) {
    std::fprintf(stderr, "heed-eval render: %s\n", world.message().c_str());
    return 1;
  }
  SimWorld& w = **world;
  const double dt = 1.0 / 15.0;
  while (w.time() + 1e-9 < c.time) w.step(std::min(dt, c.time - w.time()));
  CameraSpec cam = w.scenario().camera;
  cam.width = width;
  cam.height = height;
  cam.rgbd = c.rgbd;
  const Rendered r = renderTimed(w, cam, c.repeat);
  if (!r.frame) {
    std::fprintf(stderr, "heed-eval render: %s\n", r.frame.message().c_str());
    return 1;
  }
  const std::string tag = std::to_string(width) + "x" + std::to_string(height);
  writeImages(c, tag, *r.frame);
  std::printf("t = %.3f s, %s %s rendered in %.1f ms wall, %.1f ms CPU (median of %d)\n",
              r.frame->frame.stamp, c.rgbd ? "rgb-d" : "stereo", tag.c_str(), r.ms, r.cpu_ms,
              c.repeat);
  printViews(*r.frame);
  return 0;
}

heed::app::CommandAction defineRender(CLI::App& cmd) {
  auto c = std::make_shared<RenderCommand>();
  cmd.add_option("scenario", c->scenario, "scenario file (.scn)")->required();
  cmd.add_option("--out", c->out, "folder for the PNGs")->required();
  cmd.add_option("--size", c->size, "image size WIDTHxHEIGHT");
  cmd.add_flag("--rgbd", c->rgbd, "colour + depth instead of a stereo pair");
  cmd.add_option("--time", c->time, "simulated time of the frame (s)")
      ->check(heed::app::inRange(0, 1e6));
  cmd.add_option("--param", c->params, "scenario parameter NAME=VALUE (repeatable)")
      ->check(heed::app::nameEqualsValue());
  cmd.add_option("--seed", c->seed, "seed (default: the scenario's own)");
  cmd.add_option("--repeat", c->repeat, "render N times and print the median time")
      ->check(CLI::Range(1, 100000));
  return [c] { return run(*c); };
}

}  // namespace

HEED_COMMAND("render", "render one frame of a scenario to PNGs (stereo pair or RGB-D)",
             defineRender);
