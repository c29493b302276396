#pragma once
// RgbdCamera (core/README.md §2, §10): grabs colour + registered depth as core::SensorFrame (kind =
// Rgbd; depth CV_16UC1 in units of rgbd.depth_scale or CV_32FC1 metres, 0 = no reading).
// grab() is called from one thread at a time; calibration()/mount() are thread-safe.
#include <string>

#include "core/common/result.h"
#include "core/common/sensor_frame.h"
#include "core/geometry/camera_model.h"
#include "core/geometry/frames.h"

namespace heed::robot {

class RgbdCamera {
 public:
  virtual ~RgbdCamera() = default;
  virtual core::Result<core::SensorFrame> grab() = 0;
  virtual core::RgbdCalibration calibration() const = 0;
  virtual core::CameraMount mount() const = 0;
  virtual std::string name() const = 0;
};

}  // namespace heed::robot
