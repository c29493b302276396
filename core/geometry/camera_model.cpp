#include "core/geometry/camera_model.h"

#include "core/io/bounded_file.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>

namespace heed::core {

namespace {
bool finitePositive(double v) { return std::isfinite(v) && v > 0; }
constexpr std::uint64_t kMaxCalibBytes = 64 << 10;
}  // namespace

Status PinholeIntrinsics::validate() const {
  if (!finitePositive(fx) || !finitePositive(fy))
    return makeError("camera intrinsics: fx and fy must be finite and > 0 (got fx=" +
                     std::to_string(fx) + ", fy=" + std::to_string(fy) + ")");
  if (!std::isfinite(cx) || !std::isfinite(cy))
    return makeError("camera intrinsics: cx and cy must be finite");
  if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide)
    return makeError("camera intrinsics: width and height must be in 1.." +
                     std::to_string(kMaxImageSide) + " (got " + std::to_string(width) + "x" +
                     std::to_string(height) + ")");
  return {};
}

Status StereoCalibration::validate() const {
  if (auto s = left.validate(); !s) return makeError("stereo calibration: " + s.message());
  if (!finitePositive(baseline))
    return makeError("stereo calibration: baseline must be finite and > 0 m (got " +
                     std::to_string(baseline) + ")");
  if (!std::isfinite(doffs)) return makeError("stereo calibration: doffs must be finite");
  return {};
}

Status RgbdCalibration::validate() const {
  if (auto s = intrinsics.validate(); !s) return makeError("RGB-D calibration: " + s.message());
  if (!finitePositive(depth_scale))
    return makeError(
        "RGB-D calibration: depth_scale must be finite and > 0 (metres per depth unit)");
  return {};
}

// Middlebury 2014 calib.txt: one key=value per line; cam0/cam1 are 3x3 matrices written
// "[f 0 cx; 0 f cy; 0 0 1]"; baseline is in millimetres.
Result<MiddleburyCalib> loadMiddleburyCalib(const std::string& path) {
  auto text = readBoundedFile(path, kMaxCalibBytes, "Middlebury calibration file");
  if (!text) return text.error();
  return parseMiddleburyCalib(*text, path);
}

Result<MiddleburyCalib> parseMiddleburyCalib(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::map<std::string, std::string> kv;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    kv[line.substr(0, eq)] = line.substr(eq + 1);
  }
  auto number = [&](const std::string& key, double& out) -> Status {
    auto it = kv.find(key);
    if (it == kv.end()) return makeError("'" + path + "': missing key '" + key + "'");
    std::istringstream ss(it->second);
    if (!(ss >> out) || !std::isfinite(out))
      return makeError("'" + path + "': key '" + key + "' is not a number: '" + it->second + "'");
    return {};
  };
  auto matrix = [&](const std::string& key, double m[9]) -> Status {
    auto it = kv.find(key);
    if (it == kv.end()) return makeError("'" + path + "': missing key '" + key + "'");
    std::string s = it->second;
    for (char& c : s)
      if (c == '[' || c == ']' || c == ';') c = ' ';
    std::istringstream ss(s);
    for (int i = 0; i < 9; ++i)
      if (!(ss >> m[i]) || !std::isfinite(m[i]))
        return makeError("'" + path + "': key '" + key + "' is not a 3x3 matrix: '" + it->second +
                         "'");
    return {};
  };
  double cam0[9];
  double doffs = 0, baseline_mm = 0, width = 0, height = 0, ndisp = 0;
  if (auto s = matrix("cam0", cam0); !s) return s.error();
  if (auto s = number("doffs", doffs); !s) return s.error();
  if (auto s = number("baseline", baseline_mm); !s) return s.error();
  if (auto s = number("width", width); !s) return s.error();
  if (auto s = number("height", height); !s) return s.error();
  if (kv.count("ndisp"))
    if (auto s = number("ndisp", ndisp); !s) return s.error();
  MiddleburyCalib out;
  out.calib.left.fx = cam0[0];
  out.calib.left.cx = cam0[2];
  out.calib.left.fy = cam0[4];
  out.calib.left.cy = cam0[5];
  for (const auto& [key, v] : {std::pair{"width", width}, {"height", height}, {"ndisp", ndisp}})
    if (v < 0 || v > kMaxImageSide)
      return makeError("'" + path + "': " + key + " " + std::to_string(v) +
                       " is out of range (0.." + std::to_string(kMaxImageSide) + ")");
  out.calib.left.width = static_cast<int>(width);
  out.calib.left.height = static_cast<int>(height);
  out.calib.baseline = baseline_mm * 1e-3;
  out.calib.doffs = doffs;
  out.ndisp = static_cast<int>(ndisp);
  if (auto s = out.calib.validate(); !s) return makeError("'" + path + "': " + s.message());
  return out;
}

}  // namespace heed::core
