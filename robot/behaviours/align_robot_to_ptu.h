#pragma once
// Align Robot To PTU (multi-agent paper §3): turns the robot so that its heading joins the
// direction the PTU looks in, through the fuzzy controller of align_robot_to_ptu.fll
// (PanError deg → TurnRate deg/s). The controller's saturation must not exceed the
// platform's turn-rate limit (checked at creation); commands are clamped to the limits.
#include <memory>

#include "core/fuzzy/fuzzy_system.h"
#include "robot/behaviours/behaviour.h"
#include "robot/hw/ptu.h"
#include "robot/hw/robot_platform.h"

namespace heed::robot {

class AlignRobotToPtu final : public Behaviour {
 public:
  static core::Result<std::unique_ptr<AlignRobotToPtu>> create(RobotPlatform& platform,
                                                               const Ptu& ptu,
                                                               core::fuzzy::FuzzySystem& system,
                                                               double rate_hz = 15);
  // The controller's turn rate (rad/s) for a pan error (rad), before the platform clamp.
  double turnRate(double pan_error) const;

 private:
  AlignRobotToPtu(RobotPlatform& platform, const Ptu& ptu, core::fuzzy::FuzzySystem& system,
                  double rate_hz);
  bool onActivate(const AgentMessage& m, double now) override;
  void onDeactivate() override;
  void onTick(double now) override;
  RobotPlatform& platform_;
  const Ptu& ptu_;
  core::fuzzy::FuzzySystem& system_;
};

}  // namespace heed::robot
