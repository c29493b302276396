#pragma once
// The camera file of an RGB-D frame: the layout of the shared data's rgbd/five_people/meta.yaml
// (intrinsics {fx, fy, cx, cy, width, height, depth_scale} and optionally
// ground_plane.coefficients [a, b, c, d] in the camera frame). One reader for the tools and the
// tests, so that a change of layout is made once. Plain functions, no shared state.
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/common/result.h"
#include "core/common/sensor_frame.h"

namespace heed::core {

struct RgbdCameraFile {
  PinholeIntrinsics intrinsics;                 // width / height 0 when the file does not give them
  std::optional<double> depth_scale;            // m per depth unit, when given
  std::optional<Eigen::Vector4d> ground_plane;  // a x + b y + c z + d = 0, camera frame
};

// Files above 64 KB and sides beyond kMaxImageSide are refused.
Result<RgbdCameraFile> readRgbdCameraFile(const std::string& path);
// The same from the file's text; `path` names it in messages.
Result<RgbdCameraFile> parseRgbdCameraFile(const std::string& text, const std::string& path);

// Colour + depth images and their camera file as one RGB-D frame: width / height from the
// depth image when the file has none, and the camera pose from the ground plane when it has
// one (else the frame's mount and PTU angles apply).
Result<SensorFrame> loadRgbdFrame(const std::string& color_path, const std::string& depth_path,
                                  const std::string& camera_path);
// The same with the camera file read already (a folder of frames reads it once).
Result<SensorFrame> loadRgbdFrame(const std::string& color_path, const std::string& depth_path,
                                  const RgbdCameraFile& camera);

}  // namespace heed::core
