// heed-eval frame: runs the perception pipeline once on a user's RGB-D or stereo frame and
// prints the candidates and per-stage timings as one JSON object.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/common/command_registry.h"
#include "core/geometry/camera_model.h"
#include "core/geometry/frames.h"
#include "core/pipeline/perception_pipeline.h"

namespace {

using namespace heed::core;

constexpr const char* kUsage =
    "usage: heed-eval frame --rgbd COLOR.png DEPTH.png --camera META.yaml [--json]\n"
    "       heed-eval frame --stereo LEFT.png RIGHT.png --calib calib.txt [--height M]\n"
    "                       [--tilt-deg D] [--json]\n"
    "  --camera   YAML with intrinsics {fx, fy, cx, cy, width, height, depth_scale} and\n"
    "             optionally ground_plane.coefficients [a, b, c, d] (camera frame), which\n"
    "             then gives the camera pose; else --height/--tilt-deg apply\n"
    "  --calib    Middlebury 2014 calib.txt\n"
    "  --height   camera height above the floor (m, default 1.0); --tilt-deg: up positive\n"
    "  --repeat N run the frame N times and report the median timings (the first run pays\n"
    "             for warm-up)\n"
    "  --no-faces skip face verification; --json print JSON (default: a short table)\n";

std::string num(double v, int precision = 4) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s.precision(precision);
  s << std::fixed << v;
  return s.str();
}

int fail(const std::string& message) {
  std::cerr << "heed-eval frame: " << message << "\n";
  return 1;
}

Result<SensorFrame> loadRgbd(const std::string& color, const std::string& depth,
                             const std::string& meta) {
  SensorFrame f;
  f.kind = FrameKind::Rgbd;
  f.color = cv::imread(color, cv::IMREAD_COLOR);
  if (f.color.empty()) return makeError("cannot read colour image '" + color + "'");
  f.depth = cv::imread(depth, cv::IMREAD_UNCHANGED);
  if (f.depth.empty()) return makeError("cannot read depth image '" + depth + "'");
  cv::FileStorage fs;
  try {
    fs.open(meta, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    return makeError("cannot parse camera file '" + meta + "': " + e.what());
  }
  if (!fs.isOpened()) return makeError("cannot open camera file '" + meta + "'");
  const cv::FileNode in = fs["intrinsics"];
  if (in.empty()) return makeError("'" + meta + "' has no 'intrinsics' section");
  auto& k = f.rgbd.intrinsics;
  k.fx = static_cast<double>(in["fx"]);
  k.fy = static_cast<double>(in["fy"]);
  k.cx = static_cast<double>(in["cx"]);
  k.cy = static_cast<double>(in["cy"]);
  k.width = in["width"].empty() ? f.depth.cols : static_cast<int>(in["width"]);
  k.height = in["height"].empty() ? f.depth.rows : static_cast<int>(in["height"]);
  if (!in["depth_scale"].empty()) f.rgbd.depth_scale = static_cast<double>(in["depth_scale"]);
  const cv::FileNode gp = fs["ground_plane"]["coefficients"];
  if (!gp.empty()) {
    std::vector<double> c;
    gp >> c;
    if (c.size() != 4) return makeError("'" + meta + "': ground_plane.coefficients needs 4 values");
    f.has_camera_pose = true;
    f.camera_to_base = cameraToBaseFromGroundPlane(Eigen::Vector4d(c[0], c[1], c[2], c[3]));
  }
  return f;
}

int runFrame(const std::vector<std::string>& args) {
  std::string mode, a, b, camera, calib;
  double height = 1.0, tilt_deg = 0.0, repeat = 1;
  bool json = false, faces = true;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    auto next = [&](std::string& out) {
      if (i + 1 >= args.size()) return false;
      out = args[++i];
      return true;
    };
    auto nextNum = [&](double& out) {
      std::string v;
      if (!next(v)) return false;
      try {
        out = std::stod(v);
      } catch (...) {
        return false;
      }
      return std::isfinite(out);
    };
    if (s == "--rgbd" || s == "--stereo") {
      mode = s.substr(2);
      if (!next(a) || !next(b)) return fail(s + " needs two image files\n" + kUsage);
    } else if (s == "--camera") {
      if (!next(camera)) return fail("--camera needs a file");
    } else if (s == "--calib") {
      if (!next(calib)) return fail("--calib needs a file");
    } else if (s == "--height") {
      if (!nextNum(height)) return fail("--height needs a number (m)");
    } else if (s == "--tilt-deg") {
      if (!nextNum(tilt_deg)) return fail("--tilt-deg needs a number (degrees)");
    } else if (s == "--repeat") {
      if (!nextNum(repeat) || repeat < 1 || repeat > 10000) return fail("--repeat needs a count >= 1");
    } else if (s == "--json") {
      json = true;
    } else if (s == "--no-faces") {
      faces = false;
    } else if (s == "--help" || s == "-h") {
      std::cout << kUsage;
      return 0;
    } else {
      return fail("unknown argument '" + s + "'\n" + kUsage);
    }
  }
  if (mode.empty()) return fail(std::string("give --rgbd or --stereo\n") + kUsage);

  PerceptionOptions options;
  options.verify_faces = faces;
  options.mount.height = height;
  SensorFrame frame;
  if (mode == "rgbd") {
    if (camera.empty()) return fail("--rgbd needs --camera META.yaml");
    auto f = loadRgbd(a, b, camera);
    if (!f) return fail(f.message());
    frame = std::move(*f);
    // A Kinect-class camera sees people up to ~10 m away.
    options.plan_view.grid.x_max = 10.0;
    options.plan_view.z_max = 10.0;
  } else {
    if (calib.empty()) return fail("--stereo needs --calib calib.txt");
    auto c = loadMiddleburyCalib(calib);
    if (!c) return fail(c.message());
    frame.kind = FrameKind::Stereo;
    frame.left = cv::imread(a, cv::IMREAD_COLOR);
    frame.right = cv::imread(b, cv::IMREAD_COLOR);
    if (frame.left.empty()) return fail("cannot read left image '" + a + "'");
    if (frame.right.empty()) return fail("cannot read right image '" + b + "'");
    frame.stereo = c->calib;
    if (c->ndisp > 0) options.stereo.num_disparities = (c->ndisp + 15) / 16 * 16;
  }
  frame.ptu.tilt = tilt_deg * 3.14159265358979323846 / 180.0;
  auto pipeline = PerceptionPipeline::create(options);
  if (!pipeline) return fail(pipeline.message());
  auto r = pipeline->process(frame);
  if (!r) return fail(r.message());
  if (repeat > 1) {
    std::vector<StageTimings> all{r->timings};
    for (int i = 1; i < static_cast<int>(repeat); ++i) {
      frame.stamp += 0.1;
      auto again = pipeline->process(frame);
      if (!again) return fail(again.message());
      all.push_back(again->timings);
    }
    auto median = [&](double StageTimings::*field) {
      std::vector<double> v;
      for (const auto& t : all) v.push_back(t.*field);
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return v[v.size() / 2];
    };
    StageTimings& t = r->timings;
    for (auto field : {&StageTimings::stereo, &StageTimings::projection, &StageTimings::candidates,
                       &StageTimings::faces, &StageTimings::tracking, &StageTimings::attention,
                       &StageTimings::interest, &StageTimings::total})
      t.*field = median(field);
  }

  if (!json) {
    std::printf("%zu candidates\n", r->candidates.size());
    for (const auto& c : r->candidates)
      std::printf("  x %.2f m  y %.2f m  height %.2f m  L %.3f  bbox [%d %d %d %d]  face %s\n",
                  c.base.x(), c.base.y(), c.height_region, c.likelihood, c.bbox.x, c.bbox.y,
                  c.bbox.width, c.bbox.height, c.face ? "yes" : "no");
    const auto& t = r->timings;
    std::printf("timings (ms): stereo %.2f  projection %.2f  candidates %.2f  faces %.2f  "
                "tracking %.2f  total %.2f\n",
                t.stereo, t.projection, t.candidates, t.faces, t.tracking, t.total);
    return 0;
  }
  std::ostringstream o;
  o << "{\"mode\":\"" << mode << "\",\"width\":" << frame.image().cols
    << ",\"height\":" << frame.image().rows << ",\"candidates\":[";
  for (size_t i = 0; i < r->candidates.size(); ++i) {
    const auto& c = r->candidates[i];
    o << (i ? "," : "") << "{\"x\":" << num(c.base.x()) << ",\"y\":" << num(c.base.y())
      << ",\"height\":" << num(c.height_region) << ",\"likelihood\":" << num(c.likelihood)
      << ",\"occupancy_region\":" << num(c.occupancy_region)
      << ",\"distance\":" << num(c.distance) << ",\"bbox\":[" << c.bbox.x << "," << c.bbox.y
      << "," << c.bbox.width << "," << c.bbox.height << "],\"head_roi\":[" << c.head_roi.x
      << "," << c.head_roi.y << "," << c.head_roi.width << "," << c.head_roi.height
      << "],\"face\":" << (c.face ? "true" : "false") << "}";
  }
  const auto& t = r->timings;
  o << "],\"timings_ms\":{\"stereo\":" << num(t.stereo, 3) << ",\"projection\":"
    << num(t.projection, 3) << ",\"candidates\":" << num(t.candidates, 3)
    << ",\"faces\":" << num(t.faces, 3) << ",\"tracking\":" << num(t.tracking, 3)
    << ",\"attention\":" << num(t.attention, 3) << ",\"interest\":" << num(t.interest, 3)
    << ",\"total\":" << num(t.total, 3) << "}}";
  std::cout << o.str() << "\n";
  return 0;
}

}  // namespace

HEED_COMMAND("frame", "run perception once on an RGB-D or stereo frame (JSON with --json)",
             runFrame);
