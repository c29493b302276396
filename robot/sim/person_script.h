#pragma once
// PersonScript: plays one person's scripted path (waypoints, speeds, pauses, facing, head
// looking at the robot, wants-to-interact) forward in time. Deterministic; not shared.
#include <Eigen/Core>

#include "robot/sim/scenario.h"

namespace heed::robot::sim {

struct PersonState {
  Eigen::Vector2d pos{0, 0}, vel{0, 0};
  double body_yaw = 0, head_yaw = 0;
  double head_pitch = 0;  // rad, + = looking up (towards a camera above the eyes)
  double phase = 0;       // gait phase (rad), advances with the distance walked
  bool present = false, walking = false, look = false, interact = false;
};

class PersonScript {
 public:
  explicit PersonScript(const PersonSpec& spec);
  // Advance to time t (t grows by dt). camera: where the robot's camera is (for facing
  // "robot" and heads looking at it).
  void advance(double t, double dt, const Eigen::Vector3d& camera);
  const PersonState& state() const { return s_; }

 private:
  const Waypoint* active() const;
  const PersonSpec* spec_;
  PersonState s_;
  size_t next_ = 0;  // waypoint being walked to
  double pause_left_ = 0;
  bool pausing_ = false;
  bool finished_ = false;
  const Waypoint* last_ = nullptr;
};

}  // namespace heed::robot::sim
