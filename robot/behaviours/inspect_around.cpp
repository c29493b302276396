#include "robot/behaviours/inspect_around.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace heed::robot {

namespace {
constexpr double kTurnMargin = 0.5 * std::numbers::pi / 180.0;  // rad before the end
}

InspectAround::InspectAround(Ptu& ptu, double rate_hz)
    : Behaviour("InspectAround", {"behaviour.inspect_around"}, rate_hz), ptu_(ptu) {}

bool InspectAround::onActivate(const AgentMessage& m, double) {
  InspectAroundParams d;
  p_.centre = m.number("centre", d.centre);
  p_.amplitude = std::clamp(m.number("amplitude", d.amplitude), 0.0, 3.2);
  p_.speed = m.number("speed", d.speed);
  p_.tilt = m.number("tilt", d.tilt);
  speed_set_ = false;
  // Start towards the side the PTU is nearer to, so the sweep continues where it is.
  if (auto s = ptu_.state(); s.ok()) dir_ = s->angles.pan >= p_.centre ? 1 : -1;
  return true;
}

void InspectAround::onTick(double) {
  const core::PtuLimits lim = ptu_.limits();
  if (!speed_set_) {
    PtuSpeed sp = ptu_.maxSpeed();
    sp.pan = std::min(sp.pan, p_.speed);
    if (auto st = ptu_.setSpeed(sp); !st) return fail(st.message());
    speed_set_ = true;
  }
  auto s = ptu_.state();
  if (!s) return fail(s.message());
  const double hi = std::min(p_.centre + p_.amplitude, lim.pan_max);
  const double lo = std::max(p_.centre - p_.amplitude, lim.pan_min);
  if (dir_ > 0 && s->angles.pan >= hi - kTurnMargin)
    dir_ = -1;
  else if (dir_ < 0 && s->angles.pan <= lo + kTurnMargin)
    dir_ = 1;
  core::PtuAngles target{dir_ > 0 ? hi : lo, std::clamp(p_.tilt, lim.tilt_min, lim.tilt_max)};
  (void)ptu_.setTarget(target);  // refused only while the E-stop holds the PTU
}

}  // namespace heed::robot
