#pragma once
// StereoCamera (core/README.md §2, §10): grabs rectified left/right colour pairs as
// core::SensorFrame with stamp, PTU angles and odometry pose at the stamp filled in. grab() is
// called from one thread at a time (the perception thread); calibration()/mount() are thread-safe.
#include <string>

#include "core/common/result.h"
#include "core/common/sensor_frame.h"
#include "core/geometry/camera_model.h"
#include "core/geometry/frames.h"

namespace heed::robot {

class StereoCamera {
 public:
  virtual ~StereoCamera() = default;
  // The next frame (kind = Stereo). Error if the device is absent or the grab failed.
  virtual core::Result<core::SensorFrame> grab() = 0;
  virtual core::StereoCalibration calibration() const = 0;
  // Mount of the LEFT (reference) camera on the PTU: cameraToBase(mount(), ptu).
  virtual core::CameraMount mount() const = 0;
  virtual std::string name() const = 0;
};

}  // namespace heed::robot
