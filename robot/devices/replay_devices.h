#pragma once
// A recording as the robot's devices: the sensor frames of an MCAP file (heed/sensor_frame)
// as the camera, and a platform and PTU that report the recorded pose and angles and refuse
// every motion (a replay is read-only). The camera mount comes from the recording's
// heed.run metadata (its scenario) when present, else from `fallback_mount`.
#include <string>

#include "core/common/result.h"
#include "robot/server/robot_devices.h"

namespace heed::robot {

struct ReplayDeviceOptions {
  double speed = 1.0;  // 1 = recorded speed, 0 = as fast as possible
  bool loop = false;
  core::CameraMount fallback_mount;
  std::string resources_dir;  // to find the recording's scenario
};

core::Result<RobotDevices> replayDevices(const std::string& mcap_path,
                                         const ReplayDeviceOptions& options);

}  // namespace heed::robot
