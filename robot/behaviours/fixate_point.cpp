#include "robot/behaviours/fixate_point.h"

#include <algorithm>
#include <cmath>

namespace heed::robot {

core::PtuAngles fixateAngles(const FixateGeometry& g, const Eigen::Vector3d& p, double z_low,
                             const core::PtuLimits& lim) {
  const auto& m = g.mount;
  const Eigen::Vector2d rel = p.head<2>() - Eigen::Vector2d(m.forward_offset, m.lateral_offset);
  const double d = std::max(0.3, rel.norm());
  const double cam_z = m.height + m.camera_up;
  core::PtuAngles a;
  a.pan = std::atan2(rel.y(), rel.x());
  const double top = std::atan2(p.z() - cam_z, d), bottom = std::atan2(z_low - cam_z, d);
  const double head = std::atan2(p.z() + g.head_margin - cam_z, d) - g.half_vfov;
  a.tilt = std::max(0.5 * (top + bottom), head);
  a.pan = std::clamp(a.pan, lim.pan_min, lim.pan_max);
  a.tilt = std::clamp(a.tilt, lim.tilt_min + 1e-3, lim.tilt_max - 1e-3);
  return a;
}

FixatePoint::FixatePoint(Ptu& ptu, const RobotPlatform& platform, FixateGeometry geometry,
                         double rate_hz)
    : Behaviour("FixatePoint", {"behaviour.fixate_point"}, rate_hz),
      ptu_(ptu),
      platform_(platform),
      g_(geometry) {}

void FixatePoint::take(const AgentMessage& m) {
  target_ = {m.number("x", target_.x()), m.number("y", target_.y()), m.number("z", target_.z())};
  z_low_ = m.number("z_low", 0.5);
  min_tilt_ = m.number("min_tilt", -10);
}

bool FixatePoint::onActivate(const AgentMessage& m, double) {
  take(m);
  if (!target_.allFinite()) {
    fail("the point to fixate is not finite");
    return false;
  }
  (void)ptu_.setSpeed(ptu_.maxSpeed());
  return true;
}

void FixatePoint::onMessage(const AgentMessage& m) {
  if (m.type == msg::kFixate) take(m);
}

void FixatePoint::onTick(double) {
  auto odo = platform_.odometry();
  if (!odo) return fail(odo.message());
  const Eigen::Vector2d b = core::odomToBase2D(odo->pose, target_.head<2>());
  core::PtuAngles a = fixateAngles(g_, {b.x(), b.y(), target_.z()}, z_low_, ptu_.limits());
  a.tilt = std::max(a.tilt, std::min(min_tilt_, ptu_.limits().tilt_max - 1e-3));
  (void)ptu_.setTarget(a);  // refused only while the E-stop holds the PTU
}

}  // namespace heed::robot
