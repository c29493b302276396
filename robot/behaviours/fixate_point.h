#pragma once
// Fixate Point (multi-agent paper §3): keeps the camera on a 3-D point given in odom (so it
// stays on it while the robot moves), re-aimed at every tick from the odometry. For a person
// the point is the top of the head and `z_low` the lowest height to keep in view: the tilt
// centres [z_low, z] in the image, raised if needed until z + head_margin is inside it.
// Activate / Fixate numbers: x, y, z (m, odom); optional z_low (m, default 0.5), min_tilt (rad).
#include "core/geometry/frames.h"
#include "robot/behaviours/behaviour.h"
#include "robot/hw/ptu.h"
#include "robot/hw/robot_platform.h"

namespace heed::robot {

struct FixateGeometry {
  core::CameraMount mount;
  double half_vfov = 0.35;    // rad, half the camera's vertical field of view
  double head_margin = 0.15;  // m kept above the point
};

// The PTU angles that look at `p` (base_link) as described above, clamped to `limits`.
core::PtuAngles fixateAngles(const FixateGeometry& g, const Eigen::Vector3d& p, double z_low,
                             const core::PtuLimits& limits);

class FixatePoint final : public Behaviour {
 public:
  FixatePoint(Ptu& ptu, const RobotPlatform& platform, FixateGeometry geometry,
              double rate_hz = 15);

 private:
  bool onActivate(const AgentMessage& m, double now) override;
  void onMessage(const AgentMessage& m) override;
  void onTick(double now) override;
  void take(const AgentMessage& m);
  Ptu& ptu_;
  const RobotPlatform& platform_;
  FixateGeometry g_;
  Eigen::Vector3d target_{1, 0, 1.5};
  double z_low_ = 0.5;
  double min_tilt_ = -10;
};

}  // namespace heed::robot
