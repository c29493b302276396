#pragma once
// Approach Target (multi-agent paper §3): drives to a point in odom with a virtual force
// field — attraction to the target, repulsion from every sonar return nearer than the
// influence radius — under the behaviour's speed and acceleration limits (and the platform's).
// It stops `keep` metres short of the target, backs away (facing it) when the target comes
// nearer, and never drives on when an obstacle is nearer than `safety` in the direction of
// motion. Sonar returns within target_radius of the target
// are the target itself (the person being followed): they neither repel nor stop the robot —
// `keep` is what keeps it away from them. Activate / Approach numbers: x, y (m, odom), keep
// (m); Activate also: max_v (m/s), safety (m).
#include "robot/behaviours/behaviour.h"
#include "robot/hw/robot_platform.h"

namespace heed::robot {

struct ApproachParams {
  double keep = 0.8;       // m, distance to stop short of the target
  double max_v = 0.5;      // m/s
  double max_accel = 0.5;  // m/s²
  double safety = 0.5;     // m, closest approach to an obstacle (sonar range)
  double influence = 1.2;  // m, sonar returns nearer than this repel
  double k_attract = 1.0;
  double k_repel = 0.35;
  double k_turn = 1.8;          // rad/s per rad of heading error
  double target_radius = 0.45;  // m, returns this near the target belong to it
  // Nearer than keep − reverse_deadband, the robot backs away from a target in front at up to
  // max_reverse while the rear sonars see room beyond `safety` (0 = never reverse).
  double max_reverse = 0.6;        // m/s
  double reverse_deadband = 0.08;  // m
  // A target coming at the robot is judged where it will be this much later (its speed
  // towards the robot, from the Approach message's vx, vy): the robot starts backing away
  // before the person is too near, as it cannot stop or reverse at once.
  double lookahead = 1.0;  // s
};

struct VelocityCommand {
  double v = 0, omega = 0;
};

// One step of the field for a target at `target` (base_link) and a sonar scan: the command
// before the acceleration limit. `closing` (m/s, ≥ 0) is how fast the target comes towards the
// robot: the distance kept is judged closing·lookahead nearer. Pure; used by the behaviour and
// its tests.
VelocityCommand forceFieldCommand(const ApproachParams& p, const Eigen::Vector2d& target,
                                  const SonarScan& scan, const std::vector<SonarPose>& poses,
                                  const PlatformLimits& limits, double closing = 0);

// Nearer than keep: turn to face the target and back away from it when it is in front and the
// rear sonars see room (the command before the acceleration limit). Pure.
VelocityCommand keepAwayCommand(const ApproachParams& p, const Eigen::Vector2d& target,
                                const SonarScan& scan, const std::vector<SonarPose>& poses,
                                const PlatformLimits& limits, double distance);

class ApproachTarget final : public Behaviour {
 public:
  explicit ApproachTarget(RobotPlatform& platform, double rate_hz = 15);

 private:
  bool onActivate(const AgentMessage& m, double now) override;
  void onMessage(const AgentMessage& m) override;
  void onDeactivate() override;
  void onTick(double now) override;
  RobotPlatform& platform_;
  ApproachParams p_;
  Eigen::Vector2d target_{0, 0}, target_velocity_{0, 0};  // odom
  double v_ = 0, last_ = -1;
};

}  // namespace heed::robot
