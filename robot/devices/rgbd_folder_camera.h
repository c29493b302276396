#pragma once
// A folder of RGB-D frames as a camera: colour + depth PNG pairs — <name>color.png with
// <name>depth.png beside it (color.png / depth.png, 0001_color.png / 0001_depth.png, ...),
// or color/<name>.png with depth/<name>.png — in name order, with the camera file
// `heed-eval frame --camera` reads (intrinsics, depth_scale, optional ground plane). Each
// grab() gives the next pair (stamped at `rate`), and starts over when `loop` is set.
// A folder without pairs, or a pair that cannot be read, is an error naming the file.
// Threading: grab() from one thread at a time.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/common/result.h"
#include "core/io/rgbd_camera_file.h"
#include "robot/hw/rgbd_camera.h"

namespace heed::robot {

class RgbdFolderCamera final : public RgbdCamera {
 public:
  static core::Result<std::unique_ptr<RgbdFolderCamera>> open(const std::string& dir,
                                                              const std::string& camera_file,
                                                              const core::CameraMount& mount,
                                                              double rate, bool loop);
  core::Result<core::SensorFrame> grab() override;
  core::RgbdCalibration calibration() const override;
  core::CameraMount mount() const override { return mount_; }
  std::string name() const override { return "RGB-D folder " + dir_; }
  std::size_t frameCount() const { return pairs_.size(); }
  bool ended() const { return !loop_ && next_ >= pairs_.size(); }

 private:
  RgbdFolderCamera() = default;
  std::string dir_;
  core::RgbdCameraFile camera_;
  core::CameraMount mount_;
  std::vector<std::pair<std::string, std::string>> pairs_;  // colour, depth
  double rate_ = 15;
  bool loop_ = false;
  std::size_t next_ = 0;
  long grabbed_ = 0;
};

}  // namespace heed::robot
