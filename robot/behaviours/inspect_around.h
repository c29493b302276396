#pragma once
// Inspect Around (multi-agent paper §3): pans the PTU back and forth around a direction so
// that the camera sweeps the room. Activate numbers: centre (rad, pan of the middle of the
// sweep), amplitude (rad, half-width), speed (rad/s), tilt (rad).
#include <numbers>

#include "robot/behaviours/behaviour.h"
#include "robot/hw/ptu.h"

namespace heed::robot {

struct InspectAroundParams {
  double centre = 0;
  double amplitude = 60.0 * std::numbers::pi / 180.0;
  double speed = 110.0 * std::numbers::pi / 180.0;
  double tilt = 10.0 * std::numbers::pi / 180.0;
};

class InspectAround final : public Behaviour {
 public:
  InspectAround(Ptu& ptu, double rate_hz = 15);

 private:
  bool onActivate(const AgentMessage& m, double now) override;
  void onTick(double now) override;
  Ptu& ptu_;
  InspectAroundParams p_;
  int dir_ = 1;
  bool speed_set_ = false;
};

}  // namespace heed::robot
