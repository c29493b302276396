#include "robot/hw/robot_platform.h"

#include <cmath>
#include <numbers>

namespace heed::robot {

core::Status PlatformLimits::validate() const {
  for (double v : {max_v, max_omega, max_accel, max_alpha, radius})
    if (!std::isfinite(v) || v <= 0)
      return core::makeError(
          "platform limits: max_v, max_omega, max_accel, max_alpha and radius must be > 0");
  if (!(emergency_decel >= max_accel) || !(emergency_alpha >= max_alpha) ||
      !std::isfinite(emergency_decel) || !std::isfinite(emergency_alpha))
    return core::makeError(
        "platform limits: emergency_decel / emergency_alpha must be finite and "
        "at least max_accel / max_alpha");
  if (max_v > 3.0)
    return core::makeError("platform limits: max_v above 3 m/s is not a mobile robot");
  return {};
}

std::vector<SonarPose> defaultSonarRing() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const double front[8] = {90, 50, 30, 10, -10, -30, -50, -90};
  std::vector<SonarPose> ring;
  const double r = 0.22;
  for (double a : front)
    ring.push_back({0.05 + r * std::cos(a * kDeg), r * std::sin(a * kDeg), 0.3, a * kDeg});
  for (double a : front) {
    const double b = (180.0 - a) * kDeg;  // rear ring, mirrored: -90 … 90 seen from behind
    ring.push_back(
        {-0.05 + r * std::cos(b), r * std::sin(b), 0.3, std::remainder(b, 2 * std::numbers::pi)});
  }
  return ring;
}

}  // namespace heed::robot
