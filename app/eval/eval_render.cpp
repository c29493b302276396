// heed-eval render: renders one frame of a scenario to PNGs (stereo pair or colour + depth,
// plus false-colour depth and person-id images) to look at what the simulator produces.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/common/command_registry.h"
#include "robot/sim/sim_world.h"

namespace {

using heed::robot::sim::CameraSpec;
using heed::robot::sim::SimWorld;

int usage() {
  std::fprintf(stderr,
               "usage: heed-eval render SCENARIO.scn --out DIR [--size 320x240|640x480] [--rgbd]\n"
               "                        [--time T] [--param NAME=VALUE]... [--seed S] [--repeat N]\n");
  return 2;
}

cv::Mat depthVis(const cv::Mat& depth_m, double max_m) {
  cv::Mat u8;
  depth_m.convertTo(u8, CV_8UC1, -255.0 / max_m, 255.0);
  cv::Mat vis;
  cv::applyColorMap(u8, vis, cv::COLORMAP_TURBO);
  vis.setTo(cv::Scalar(0, 0, 0), depth_m <= 0);
  return vis;
}

int run(const std::vector<std::string>& args) {
  std::string scenario, out;
  int width = 320, height = 240;
  bool rgbd = false;
  double t = 0;
  uint64_t seed = 0;
  int repeat = 1;
  heed::robot::sim::ScenarioParams params;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&]() -> const std::string* { return i + 1 < args.size() ? &args[++i] : nullptr; };
    if (a == "--out") { if (auto v = next()) out = *v; else return usage(); }
    else if (a == "--size") {
      auto v = next();
      if (!v || std::sscanf(v->c_str(), "%dx%d", &width, &height) != 2) return usage();
    } else if (a == "--rgbd") rgbd = true;
    else if (a == "--time") { auto v = next(); if (!v) return usage(); t = std::stod(*v); }
    else if (a == "--repeat") { auto v = next(); if (!v) return usage(); repeat = std::max(1, std::stoi(*v)); }
    else if (a == "--seed") { auto v = next(); if (!v) return usage(); seed = std::stoull(*v); }
    else if (a == "--param") {
      auto v = next();
      const auto eq = v ? v->find('=') : std::string::npos;
      if (eq == std::string::npos) return usage();
      params[v->substr(0, eq)] = v->substr(eq + 1);
    } else if (!a.empty() && a[0] == '-') { std::fprintf(stderr, "unknown option %s\n", a.c_str()); return usage(); }
    else if (scenario.empty()) scenario = a;
    else return usage();
  }
  if (scenario.empty() || out.empty()) return usage();
  auto world = SimWorld::load(scenario, params, seed);
  if (!world) {
    std::fprintf(stderr, "heed-eval render: %s\n", world.message().c_str());
    return 1;
  }
  SimWorld& w = **world;
  const double dt = 1.0 / 15.0;
  while (w.time() + 1e-9 < t) w.step(std::min(dt, t - w.time()));
  CameraSpec cam = w.scenario().camera;
  cam.width = width;
  cam.height = height;
  cam.rgbd = rgbd;
  // With --repeat N the same frame is rendered N times and the median time printed.
  // CPU time of this thread is printed too: on a busy machine it is the fairer figure.
  std::vector<double> times, cpu;
  auto frame = w.render(cam);
  auto cpuMs = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
  };
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuMs();
    frame = w.render(cam);
    cpu.push_back(cpuMs() - c0);
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(times.begin(), times.end());
  std::sort(cpu.begin(), cpu.end());
  const double ms = times[times.size() / 2], cpu_ms = cpu[cpu.size() / 2];
  if (!frame) {
    std::fprintf(stderr, "heed-eval render: %s\n", frame.message().c_str());
    return 1;
  }
  std::filesystem::create_directories(out);
  const std::string tag = std::to_string(width) + "x" + std::to_string(height);
  auto write = [&](const std::string& name, const cv::Mat& m) {
    const std::string p = (std::filesystem::path(out) / (name + "_" + tag + ".png")).string();
    cv::imwrite(p, m);
    std::printf("wrote %s\n", p.c_str());
  };
  const auto& f = frame->frame;
  if (!rgbd) {
    write("left", f.left);
    write("right", f.right);
  } else {
    write("color", f.color);
    write("depth_mm", f.depth);
    cv::Mat m;
    f.depth.convertTo(m, CV_32FC1, f.depth.type() == CV_16UC1 ? f.rgbd.depth_scale : 1.0);
    write("depth_vis", depthVis(m, 8.0));
  }
  write("depth_truth_vis", depthVis(frame->truth.depth, 8.0));
  cv::Mat ids;
  frame->truth.ids.convertTo(ids, CV_8UC1, 40.0);
  cv::applyColorMap(ids, ids, cv::COLORMAP_JET);
  ids.setTo(cv::Scalar(0, 0, 0), frame->truth.ids == 0);
  write("ids", ids);
  std::printf("t = %.3f s, %s %s rendered in %.1f ms wall, %.1f ms CPU (median of %d)\n", f.stamp, rgbd ? "rgb-d" : "stereo", tag.c_str(), ms, cpu_ms, repeat);
  for (const auto& v : frame->truth.views) {
    const auto& p = frame->truth.world.people[v.id];
    std::printf("  %s at %.2f m, %.0f deg: visible %.0f%% (%d px), face %s %.1f px, looking %s, interact %s\n",
                p.name.c_str(), p.distance, p.angle * 180 / 3.14159265358979323846, 100 * v.visible_fraction,
                v.visible_pixels, v.face_visible ? "visible" : "hidden", v.face_size_px,
                p.looking_at_robot ? "yes" : "no", p.wants_to_interact ? "yes" : "no");
  }
  return 0;
}

}  // namespace

HEED_COMMAND("render", "render one frame of a scenario to PNGs (stereo pair or RGB-D)", run);
