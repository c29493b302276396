#include "robot/devices/rgbd_folder_camera.h"
#include "core/common/path_exists.h"

#include <algorithm>
#include <filesystem>

namespace heed::robot {

namespace fs = std::filesystem;

namespace {

// <name>color.png → <name>depth.png in the same folder, or color/<n>.png → depth/<n>.png.
std::vector<std::pair<std::string, std::string>> findPairs(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> pairs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto at = name.rfind("color.png");
    if (e.is_regular_file() && at != std::string::npos && at + 9 == name.size()) {
      const fs::path depth = dir / (name.substr(0, at) + "depth.png");
      if (core::pathExists(depth)) pairs.emplace_back(e.path().string(), depth.string());
    }
  }
  if (pairs.empty() && fs::is_directory(dir / "color") && fs::is_directory(dir / "depth")) {
    for (const auto& e : fs::directory_iterator(dir / "color", ec)) {
      const fs::path depth = dir / "depth" / e.path().filename();
      if (e.path().extension() == ".png" && core::pathExists(depth))
        pairs.emplace_back(e.path().string(), depth.string());
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace

core::Result<std::unique_ptr<RgbdFolderCamera>> RgbdFolderCamera::open(
    const std::string& dir, const std::string& camera_file, const core::CameraMount& mount,
    double rate, bool loop) {
  if (!fs::is_directory(dir)) return core::makeError("RGB-D folder " + dir + ": no such folder");
  if (!(rate > 0 && rate <= 1000))
    return core::makeError("RGB-D folder " + dir + ": rate must be in (0, 1000] Hz");
  std::unique_ptr<RgbdFolderCamera> c(new RgbdFolderCamera());
  c->dir_ = dir;
  c->mount_ = mount;
  c->rate_ = rate;
  c->loop_ = loop;
  const std::string cam =
      camera_file.empty() ? (fs::path(dir) / "meta.yaml").string() : camera_file;
  auto file = core::readRgbdCameraFile(cam);
  if (!file)
    return core::makeError("RGB-D folder " + dir + ": camera file " + cam + ": " + file.message() +
                           (camera_file.empty() ? " (give one with --camera FILE)" : ""));
  c->camera_ = *file;
  c->pairs_ = findPairs(dir);
  if (c->pairs_.empty())
    return core::makeError("RGB-D folder " + dir +
                           ": no colour/depth pairs (expected <name>color.png with "
                           "<name>depth.png, or color/<name>.png with depth/<name>.png)");
  return c;
}

core::RgbdCalibration RgbdFolderCamera::calibration() const {
  core::RgbdCalibration k;
  k.intrinsics = camera_.intrinsics;
  if (camera_.depth_scale) k.depth_scale = *camera_.depth_scale;
  return k;
}

core::Result<core::SensorFrame> RgbdFolderCamera::grab() {
  if (next_ >= pairs_.size()) {
    if (!loop_)
      return core::makeError(name() + ": all " + std::to_string(pairs_.size()) +
                             " frames were given");
    next_ = 0;
  }
  const auto& [color, depth] = pairs_[next_++];
  auto f = core::loadRgbdFrame(color, depth, camera_);
  if (!f) return core::makeError(name() + ": " + f.message());
  f->stamp = static_cast<double>(grabbed_++) / rate_;
  return f;
}

}  // namespace heed::robot
