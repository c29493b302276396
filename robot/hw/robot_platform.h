#pragma once
// RobotPlatform (core/README.md §10): the mobile base as the rest of heed sees it — velocity
// commands, odometry and the 16-sonar ring. Implemented by the simulator (SimRobotPlatform) and by
// replay / real drivers. Implementations are thread-safe: agents on different threads may
// command and read the same platform.
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/frames.h"

namespace heed::robot {

// Odometry estimate in the odom frame (drifts on a real robot and in the simulator).
struct Odometry {
  double stamp = 0;   // s
  core::Pose2D pose;  // odom pose of base_link
  double v = 0;       // m/s, measured forward speed
  double omega = 0;   // rad/s, measured turn rate (positive = left)
};

// Where one sonar sits on the robot (base_link) and where it points.
struct SonarPose {
  double x = 0, y = 0;  // m
  double z = 0.3;       // m above the floor
  double angle = 0;     // rad, beam axis, 0 = forward, positive = left
};

// One reading of the whole ring. ranges[i] belongs to poses()[i]; a beam that sees nothing
// within max_range reports max_range.
struct SonarScan {
  double stamp = 0;
  std::vector<double> ranges;  // m, 16 values
  double max_range = 5.0;      // m
  double beam_width = 0.44;    // rad, full cone angle (≈25°)
};

// Speed and acceleration limits of the base; commands beyond them are clamped.
struct PlatformLimits {
  double max_v = 0.7;            // m/s
  double max_omega = 1.5;        // rad/s
  double max_accel = 0.8;        // m/s²
  double max_alpha = 2.5;        // rad/s²
  double radius = 0.25;          // m, footprint (circle) for collision checks
  double emergency_decel = 2.0;  // m/s², braking after an emergency stop
  double emergency_alpha = 5.0;  // rad/s², the same for turning
  core::Status validate() const;
};

class RobotPlatform {
 public:
  virtual ~RobotPlatform() = default;
  // Commanded forward speed v (m/s) and turn rate omega (rad/s); clamped to limits().
  // Error if the platform is absent or not finite values were given.
  virtual core::Status setVelocity(double v, double omega) = 0;
  // Zero velocity at once, braking at limits().emergency_decel / emergency_alpha until
  // standing (a platform without a hard brake falls back to setVelocity(0, 0)). A later
  // setVelocity() ends the hard braking.
  virtual core::Status emergencyStop() { return setVelocity(0, 0); }
  virtual core::Result<Odometry> odometry() const = 0;
  virtual core::Result<SonarScan> sonars() const = 0;
  virtual const std::vector<SonarPose>& sonarPoses() const = 0;
  virtual PlatformLimits limits() const = 0;
  virtual std::string name() const = 0;
};

// The Pioneer-style ring: 8 front sonars at ±90, ±50, ±30, ±10° and 8 rear ones mirrored,
// on a 0.22 m radius at 0.3 m height.
std::vector<SonarPose> defaultSonarRing();

}  // namespace heed::robot
