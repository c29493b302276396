#include "core/io/rgbd_camera_file.h"

#include <exception>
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

Result<RgbdCameraFile> parseRgbdCameraFile(const std::string& text, const std::string& path) {
  cv::FileStorage fs;
  RgbdCameraFile out;
  try {
    // OpenCV's YAML parser wants a header line; a file without one is read as YAML anyway.
    const bool has_header = text.rfind("%YAML", 0) == 0;
    fs.open(has_header ? text : "%YAML:1.0\n" + text,
            cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) return makeError("cannot parse camera file '" + path + "'");
    const cv::FileNode in = fs["intrinsics"];
    if (!in.isMap()) return makeError("'" + path + "' has no 'intrinsics' section");
    auto& k = out.intrinsics;
    k.fx = static_cast<double>(in["fx"]);
    k.fy = static_cast<double>(in["fy"]);
    k.cx = static_cast<double>(in["cx"]);
    k.cy = static_cast<double>(in["cy"]);
    for (auto [key, side] : {std::pair{"width", &k.width}, {"height", &k.height}}) {
      const cv::FileNode n = in[key];
      if (n.empty()) continue;
      const double v = static_cast<double>(n);
      if (!(v >= 0 && v <= kMaxImageSide))
        return makeError("'" + path + "': intrinsics." + key + " is out of range (0.." +
                         std::to_string(kMaxImageSide) + ")");
      *side = static_cast<int>(v);
    }
    if (!in["depth_scale"].empty()) out.depth_scale = static_cast<double>(in["depth_scale"]);
    const cv::FileNode gp = fs["ground_plane"]["coefficients"];
    if (!gp.empty()) {
      if (!gp.isSeq() || gp.size() != 4)
        return makeError("'" + path + "': ground_plane.coefficients needs 4 values");
      std::vector<double> c;
      gp >> c;
      if (c.size() != 4)
        return makeError("'" + path + "': ground_plane.coefficients needs 4 values");
      out.ground_plane = Eigen::Vector4d(c[0], c[1], c[2], c[3]);
    }
  } catch (const cv::Exception& e) {
    return makeError("cannot parse camera file '" + path + "': " + e.what());
  } catch (const std::exception& e) {
    // OpenCV's YAML parser also lets std::length_error out of some damaged files.
    return makeError("cannot parse camera file '" + path + "': " + e.what());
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
