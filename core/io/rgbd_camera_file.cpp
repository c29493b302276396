#include "core/io/rgbd_camera_file.h"

#include <charconv>
#include <map>
#include <sstream>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/geometry/frames.h"
#include "core/io/bounded_file.h"

namespace heed::core {

namespace {
constexpr std::uint64_t kMaxCameraFileBytes = 64 << 10;
}  // namespace

Result<RgbdCameraFile> readRgbdCameraFile(const std::string& path) {
  auto text = readBoundedFile(path, kMaxCameraFileBytes, "camera file");
  if (!text) return text.error();
  return parseRgbdCameraFile(*text, path);
}

namespace {

std::string trimmed(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// The text before a comment ('#' first on the line or after a blank).
std::string withoutComment(const std::string& line) {
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t'))
      return line.substr(0, i);
  }
  return line;
}

bool number(const std::string& t, double& v) {
  const std::string s = trimmed(t);
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && ec == std::errc() && p == s.data() + s.size();
}

// The direct children `key: value` of the top-level sections this file reads.
struct CameraYaml {
  std::map<std::string, std::pair<std::string, int>> intrinsics, ground_plane;  // value, line
  bool has_intrinsics = false;
};

Result<CameraYaml> readSections(const std::string& text, const std::string& path) {
  CameraYaml y;
  std::istringstream in(text);
  std::string raw, section;
  size_t child_indent = 0;
  for (int line = 1; std::getline(in, raw); ++line) {
    const std::string l = withoutComment(raw);
    const std::string t = trimmed(l);
    if (t.empty() || t.rfind("%YAML", 0) == 0 || t == "---" || t == "...") continue;
    const size_t indent = l.find_first_not_of(" \t");
    const size_t colon = t.find(':');
    if (indent == 0) {
      section = colon == std::string::npos ? std::string() : trimmed(t.substr(0, colon));
      if (section == "intrinsics") y.has_intrinsics = true;
      child_indent = 0;
      continue;
    }
    if (section != "intrinsics" && section != "ground_plane") continue;  // not read
    if (child_indent == 0) child_indent = indent;
    if (indent != child_indent) continue;  // deeper: not a field of ours
    if (colon == std::string::npos || colon == 0) {
      return makeError("'" + path + "' line " + std::to_string(line) +
                       ": expected 'key: value' in " + section + ", found '" + t + "'");
    }
    auto& fields = section == "intrinsics" ? y.intrinsics : y.ground_plane;
    fields[trimmed(t.substr(0, colon))] = {trimmed(t.substr(colon + 1)), line};
  }
  return y;
}

}  // namespace

// Read line by line rather than with OpenCV's YAML parser: that parser never returns on some
// damaged files (a dedented flow sequence before blank lines at the end, found by fuzzing),
// and a corrupt camera file must give an error, not a hung tool. The file's other sections
// (any YAML) are skipped unread.
Result<RgbdCameraFile> parseRgbdCameraFile(const std::string& text, const std::string& path) {
  auto y = readSections(text, path);
  if (!y) return y.error();
  if (!y->has_intrinsics) return makeError("'" + path + "' has no 'intrinsics' section");
  RgbdCameraFile out;
  auto& k = out.intrinsics;
  auto field = [&](const char* key, double& v) -> Status {
    const auto it = y->intrinsics.find(key);
    if (it == y->intrinsics.end()) return {};
    if (!number(it->second.first, v)) {
      return makeError("'" + path + "' line " + std::to_string(it->second.second) +
                       ": intrinsics." + key + " '" + it->second.first + "' is not a number");
    }
    return {};
  };
  for (auto [key, v] : {std::pair{"fx", &k.fx}, {"fy", &k.fy}, {"cx", &k.cx}, {"cy", &k.cy}}) {
    if (auto s = field(key, *v); !s) return s.error();
  }
  for (auto [key, side] : {std::pair{"width", &k.width}, {"height", &k.height}}) {
    double v = -1;
    if (auto s = field(key, v); !s) return s.error();
    if (!y->intrinsics.count(key)) continue;
    if (!(v >= 0 && v <= kMaxImageSide))
      return makeError("'" + path + "': intrinsics." + key + " is out of range (0.." +
                       std::to_string(kMaxImageSide) + ")");
    *side = static_cast<int>(v);
  }
  if (y->intrinsics.count("depth_scale")) {
    double v = 0;
    if (auto s = field("depth_scale", v); !s) return s.error();
    out.depth_scale = v;
  }
  if (const auto it = y->ground_plane.find("coefficients"); it != y->ground_plane.end()) {
    std::string list = it->second.first;
    std::vector<double> c;
    bool ok = list.size() >= 2 && list.front() == '[' && list.back() == ']';
    if (ok) {
      std::istringstream items(list.substr(1, list.size() - 2));
      for (std::string item; ok && std::getline(items, item, ',');) {
        double v = 0;
        ok = number(item, v);
        c.push_back(v);
      }
    }
    if (!ok || c.size() != 4)
      return makeError("'" + path + "': ground_plane.coefficients needs 4 values");
    out.ground_plane = Eigen::Vector4d(c[0], c[1], c[2], c[3]);
  }
  return out;
}

Result<SensorFrame> loadRgbdFrame(const std::string& color_path, const std::string& depth_path,
                                  const std::string& camera_path) {
  auto camera = readRgbdCameraFile(camera_path);
  if (!camera) return camera.error();
  return loadRgbdFrame(color_path, depth_path, *camera);
}

Result<SensorFrame> loadRgbdFrame(const std::string& color_path, const std::string& depth_path,
                                  const RgbdCameraFile& cam) {
  SensorFrame f;
  f.kind = FrameKind::Rgbd;
  f.color = cv::imread(color_path, cv::IMREAD_COLOR);
  if (f.color.empty()) return makeError("cannot read colour image '" + color_path + "'");
  f.depth = cv::imread(depth_path, cv::IMREAD_UNCHANGED);
  if (f.depth.empty()) return makeError("cannot read depth image '" + depth_path + "'");
  const RgbdCameraFile* camera = &cam;
  f.rgbd.intrinsics = camera->intrinsics;
  if (f.rgbd.intrinsics.width == 0) f.rgbd.intrinsics.width = f.depth.cols;
  if (f.rgbd.intrinsics.height == 0) f.rgbd.intrinsics.height = f.depth.rows;
  if (camera->depth_scale) f.rgbd.depth_scale = *camera->depth_scale;
  if (camera->ground_plane) {
    f.has_camera_pose = true;
    f.camera_to_base = cameraToBaseFromGroundPlane(*camera->ground_plane);
  }
  return f;
}

}  // namespace heed::core
