#include "robot/behaviours/approach_target.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace heed::robot {

namespace {
// The nearest sonar return within ±half_width of `direction` (rad, base_link) that is not the
// target (returns within target_radius of it are the target itself).
double clearanceTowards(double direction, double half_width, const ApproachParams& p,
                        const Eigen::Vector2d& target, const SonarScan& scan,
                        const std::vector<SonarPose>& poses) {
  double clearance = scan.max_range;
  const std::size_t n = std::min(scan.ranges.size(), poses.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scan.ranges[i];
    if (r >= scan.max_range) continue;  // nothing seen (a return ≤ 0 counts as blocked)
    const Eigen::Vector2d dir(std::cos(poses[i].angle), std::sin(poses[i].angle));
    if ((Eigen::Vector2d(poses[i].x, poses[i].y) + r * dir - target).norm() < p.target_radius)
      continue;
    if (std::abs(std::remainder(poses[i].angle - direction, 2 * std::numbers::pi)) <=
        half_width + 1e-9)
      clearance = std::min(clearance, r);
  }
  return clearance;
}

// The target's velocity (odom, m/s) from a message's vx, vy; 0 when absent or not finite.
Eigen::Vector2d targetVelocity(const AgentMessage& m) {
  const Eigen::Vector2d v(m.number("vx", 0), m.number("vy", 0));
  return v.allFinite() ? v : Eigen::Vector2d::Zero();
}
}  // namespace

VelocityCommand keepAwayCommand(const ApproachParams& p, const Eigen::Vector2d& target,
                                const SonarScan& scan, const std::vector<SonarPose>& poses,
                                const PlatformLimits& lim, double distance) {
  VelocityCommand c;
  const double bearing = std::atan2(target.y(), target.x());
  c.omega = std::clamp(p.k_turn * bearing, -lim.max_omega, lim.max_omega);
  // Back away only from a target in front (the robot keeps facing it) and only as far as the
  // rear sonars see free room beyond the safety margin, on the same braking profile.
  const double overshoot = p.keep - distance - p.reverse_deadband;
  if (overshoot <= 0 || p.max_reverse <= 0) return c;
  // Full speed straight ahead, none from 45° off: a target to the side is turned to first.
  const double ahead = std::clamp(
      (std::cos(bearing) - std::numbers::sqrt2 / 2) / (1 - std::numbers::sqrt2 / 2), 0.0, 1.0);
  // Behind and to the sides: a reversing robot swings its back through the half behind it.
  const double room =
      clearanceTowards(std::numbers::pi, std::numbers::pi / 2, p, target, scan, poses) - p.safety;
  if (room <= 0) return c;
  const double v = std::min({p.max_reverse, lim.max_v, std::sqrt(2.0 * p.max_accel * overshoot),
                             std::sqrt(2.0 * p.max_accel * room)});
  c.v = -v * ahead;
  return c;
}

VelocityCommand forceFieldCommand(const ApproachParams& p, const Eigen::Vector2d& target,
                                  const SonarScan& scan, const std::vector<SonarPose>& poses,
                                  const PlatformLimits& lim, double closing) {
  const double dist = target.norm();
  const double gap = dist - p.keep;
  // Where a target coming at the robot will be after the lookahead.
  const double ahead_dist = dist - std::max(0.0, closing) * std::max(0.0, p.lookahead);
  // Nearer than `keep`, the attraction would point away from the target and turn the robot's
  // back on it: the robot turns to face the target instead, so that a person who steps closer
  // or walks round the robot stays in front of it, and backs away from a target ahead.
  if (ahead_dist <= p.keep && dist > 1e-6)
    return keepAwayCommand(p, target, scan, poses, lim, ahead_dist);
  Eigen::Vector2d force =
      dist > 1e-6 ? Eigen::Vector2d(target / dist * p.k_attract * std::clamp(gap, -1.0, 1.0))
                  : Eigen::Vector2d::Zero();
  const double front_clearance =
      clearanceTowards(0.0, std::numbers::pi / 4, p, target, scan, poses);  // ±45° of heading
  const std::size_t n = std::min(scan.ranges.size(), poses.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scan.ranges[i];
    if (r >= p.influence || r <= 0) continue;
    const Eigen::Vector2d dir(std::cos(poses[i].angle), std::sin(poses[i].angle));
    const Eigen::Vector2d hit = Eigen::Vector2d(poses[i].x, poses[i].y) + r * dir;
    if ((hit - target).norm() < p.target_radius) continue;
    const double push = p.k_repel * (1.0 / r - 1.0 / p.influence);
    force -= dir * push;
  }
  VelocityCommand c;
  if (force.norm() < 1e-6) return c;
  const double heading = std::atan2(force.y(), force.x());
  c.omega = std::clamp(p.k_turn * heading, -lim.max_omega, lim.max_omega);
  // Forward only while the force points ahead; on a braking profile that ends at the gap
  // (v² = 2·a·gap), so the robot arrives in finite time instead of creeping up.
  const double ahead = std::max(0.0, std::cos(heading));
  c.v = std::min({p.max_v, lim.max_v, std::sqrt(2.0 * p.max_accel * std::max(0.0, gap))}) * ahead;
  // Braking distance to the safety margin: v²/(2a) must fit in the clearance left.
  const double room = std::max(0.0, front_clearance - p.safety);
  c.v = std::min(c.v, std::sqrt(2.0 * p.max_accel * room));
  if (front_clearance <= p.safety) c.v = 0;
  return c;
}

ApproachTarget::ApproachTarget(RobotPlatform& platform, double rate_hz)
    : Behaviour("ApproachTarget", {"behaviour.approach_target"}, rate_hz), platform_(platform) {}

bool ApproachTarget::onActivate(const AgentMessage& m, double) {
  ApproachParams d;
  p_.keep = std::max(0.0, m.number("keep", d.keep));
  p_.max_v = std::clamp(m.number("max_v", d.max_v), 0.0, platform_.limits().max_v);
  p_.safety = std::max(0.1, m.number("safety", d.safety));
  target_ = {m.number("x", 0), m.number("y", 0)};
  target_velocity_ = targetVelocity(m);
  v_ = 0;
  last_ = -1;
  return target_.allFinite();
}

void ApproachTarget::onMessage(const AgentMessage& m) {
  if (m.type != msg::kApproach) return;
  target_ = {m.number("x", target_.x()), m.number("y", target_.y())};
  target_velocity_ = targetVelocity(m);
  p_.keep = std::max(0.0, m.number("keep", p_.keep));
}

void ApproachTarget::onDeactivate() {
  v_ = 0;
  (void)platform_.setVelocity(0, 0);
}

void ApproachTarget::onTick(double now) {
  auto odo = platform_.odometry();
  auto scan = platform_.sonars();
  if (!odo) return fail(odo.message());
  if (!scan) return fail(scan.message());
  const Eigen::Vector2d t = core::odomToBase2D(odo->pose, target_);
  // The target's own speed towards the robot (odom velocity onto the line between them).
  const Eigen::Vector2d away = target_ - Eigen::Vector2d(odo->pose.x, odo->pose.y);
  const double closing = away.norm() > 1e-6 ? -target_velocity_.dot(away.normalized()) : 0.0;
  const PlatformLimits& lim = platform_.limits();
  VelocityCommand c = forceFieldCommand(p_, t, *scan, platform_.sonarPoses(), lim, closing);
  const double dt = last_ < 0 ? 1.0 / rate() : std::clamp(now - last_, 0.0, 0.5);
  last_ = now;
  // Speeding up at the behaviour's rate, braking (towards 0) at the platform's.
  const double up = p_.max_accel * dt, down = std::max(p_.max_accel, lim.max_accel) * dt;
  const double lo = v_ > 0 ? v_ - down : v_ - up, hi = v_ < 0 ? v_ + down : v_ + up;
  v_ = std::clamp(c.v, lo, hi);
  if (c.v == 0) v_ = 0;  // an obstacle inside the margin (ahead or behind): stop now
  (void)platform_.setVelocity(v_, c.omega);
}

}  // namespace heed::robot
