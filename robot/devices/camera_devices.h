#pragma once
// A real camera on a robot whose base and PTU heed has no driver for here: the platform stands
// still at the odom origin and refuses motion (stopping is always accepted), the PTU holds the
// angles it was given. Skills that only look (Look For Person's detection, the interest) work;
// those that move say why they cannot. Two cameras: a UVC stereo camera with side-by-side
// frames and its calibration file, and a folder of RGB-D frames with its camera file.
#include <string>

#include "core/common/result.h"
#include "core/geometry/frames.h"
#include "robot/server/robot_devices.h"

namespace heed::robot {

struct CameraDeviceOptions {
  core::CameraMount mount;  // the camera's mount on the PTU
  core::PtuAngles ptu;      // where the (fixed) PTU points, rad
  double rate = 15;         // Hz, how often a frame is taken
  bool loop = false;        // RGB-D folder: start over after the last frame
};

core::Result<RobotDevices> uvcStereoDevices(const std::string& device,
                                            const std::string& calibration_file,
                                            const CameraDeviceOptions& options);
core::Result<RobotDevices> rgbdFolderDevices(const std::string& dir, const std::string& camera_file,
                                             const CameraDeviceOptions& options);

}  // namespace heed::robot
