#pragma once
// Frames (core/README.md §1): camera (optical) → base_link via mount · pan · tilt,
// base_link → odom via the robot pose. Plain values; functions are pure and thread-safe.
#include <numbers>

#include <Eigen/Geometry>

#include "core/common/result.h"

namespace heed::core {

// Robot pose in odom (m, rad).
struct Pose2D {
  double x = 0, y = 0, theta = 0;
};

// Pan-tilt unit angles (rad). Pan positive to the left (about +z), tilt positive up.
struct PtuAngles {
  double pan = 0, tilt = 0;
};

struct PtuLimits {
  double pan_min = -139.0 * std::numbers::pi / 180.0;
  double pan_max = 139.0 * std::numbers::pi / 180.0;
  double tilt_min = -47.0 * std::numbers::pi / 180.0;
  double tilt_max = 31.0 * std::numbers::pi / 180.0;
  Status check(const PtuAngles& a) const;
};

// Where the PTU sits on the robot: its rotation centre in base_link, and the camera's
// optical centre relative to that centre (in the PTU frame, x forward, z up).
struct CameraMount {
  double height = 1.0;          // m, PTU rotation centre above the floor
  double forward_offset = 0.0;  // m, PTU centre ahead of the robot centre
  double lateral_offset = 0.0;  // m, to the left
  double camera_forward = 0.0;  // m, optical centre ahead of the PTU axes
  double camera_up = 0.0;       // m, optical centre above the tilt axis
  Status validate() const;
};

// Transform taking points in the camera optical frame (x right, y down, z forward) to
// base_link (x forward, y left, z up).
Eigen::Isometry3d cameraToBase(const CameraMount& mount, const PtuAngles& ptu);

// base_link → odom from the robot pose.
Eigen::Isometry3d baseToOdom(const Pose2D& pose);
Eigen::Vector2d baseToOdom2D(const Pose2D& pose, const Eigen::Vector2d& p);
Eigen::Vector2d odomToBase2D(const Pose2D& pose, const Eigen::Vector2d& p);

// A camera pose that puts a given floor plane (a·x+b·y+c·z+d = 0 in the camera frame,
// normal pointing up, i.e. towards the camera) at z = 0 of base_link, with base_link's x
// axis along the camera's viewing direction projected on the floor.
Eigen::Isometry3d cameraToBaseFromGroundPlane(const Eigen::Vector4d& plane);

}  // namespace heed::core
