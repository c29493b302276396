#include "core/io/rgbd_camera_file.h"

#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/geometry/frames.h"

namespace heed::core {

Result<RgbdCameraFile> readRgbdCameraFile(const std::string& path) {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    return makeError("cannot parse camera file '" + path + "': " + e.what());
  }
  if (!fs.isOpened()) return makeError("cannot open camera file '" + path + "'");
  const cv::FileNode in = fs["intrinsics"];
  if (in.empty()) return makeError("'" + path + "' has no 'intrinsics' section");
  RgbdCameraFile out;
  auto& k = out.intrinsics;
  k.fx = static_cast<double>(in["fx"]);
  k.fy = static_cast<double>(in["fy"]);
  k.cx = static_cast<double>(in["cx"]);
  k.cy = static_cast<double>(in["cy"]);
  k.width = in["width"].empty() ? 0 : static_cast<int>(in["width"]);
  k.height = in["height"].empty() ? 0 : static_cast<int>(in["height"]);
  if (!in["depth_scale"].empty()) out.depth_scale = static_cast<double>(in["depth_scale"]);
  const cv::FileNode gp = fs["ground_plane"]["coefficients"];
  if (!gp.empty()) {
    std::vector<double> c;
    gp >> c;
    if (c.size() != 4) return makeError("'" + path + "': ground_plane.coefficients needs 4 values");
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
