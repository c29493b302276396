#include "robot/sim/person_script.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace heed::robot::sim {
namespace {
constexpr double kPi = std::numbers::pi;
double wrap(double a) { return std::remainder(a, 2 * kPi); }
double turnTowards(double from, double to, double max_step) {
  const double d = wrap(to - from);
  return wrap(from + std::clamp(d, -max_step, max_step));
}
}  // namespace

PersonScript::PersonScript(const PersonSpec& spec) : spec_(&spec) {
  s_.pos = spec.start;
  s_.body_yaw = s_.head_yaw = spec.start_facing;
  s_.interact = spec.interact;
  s_.look = spec.look_at_robot;
}

const Waypoint* PersonScript::active() const {
  if (pausing_ || finished_) return last_;
  return next_ < spec_->path.size() ? &spec_->path[next_] : last_;
}

void PersonScript::advance(double t, double dt, const Eigen::Vector3d& camera) {
  const Eigen::Vector2d camera_xy = camera.head<2>();
  const auto& path = spec_->path;
  s_.present = t >= spec_->start_time && t < spec_->end_time;
  s_.vel.setZero();
  s_.walking = false;
  if (!s_.present || path.empty()) return;
  double motion_yaw = s_.body_yaw;
  // Spend dt exactly: pauses, arrivals and the walk after them within one step.
  const Eigen::Vector2d start = s_.pos;
  double left = dt;
  for (size_t guard = 0; left > 1e-12 && guard < path.size() + 4; ++guard) {
    if (pausing_) {
      const double used = std::min(left, pause_left_);
      pause_left_ -= used;
      left -= used;
      if (pause_left_ <= 1e-12) pausing_ = false;
      continue;
    }
    if (finished_) break;
    const Waypoint& w = path[next_];
    const Eigen::Vector2d to = w.pos - s_.pos;
    const double dist = to.norm();
    if (dist > 1e-9) motion_yaw = std::atan2(to.y(), to.x());
    const double need = dist / w.speed;
    if (need <= left) {
      s_.pos = w.pos;
      left -= need;
      last_ = &w;
      if (w.pause > 0) {
        pausing_ = true;
        pause_left_ = w.pause;
      }
      if (++next_ >= path.size()) {
        if (spec_->loop && path.size() > 1)
          next_ = 0;
        else
          finished_ = true;
      }
    } else {
      s_.pos += to / dist * (w.speed * left);
      left = 0;
      s_.walking = true;
    }
  }
  const Eigen::Vector2d moved = s_.pos - start;
  s_.vel = moved / dt;
  s_.phase += moved.norm() / 0.7 * kPi;  // one stride (two steps) per 1.4 m
  const Waypoint* a = active();
  if (a) {
    s_.look = a->look_at_robot;
    if (a->interact >= 0) s_.interact = a->interact == 1;
  }
  const Eigen::Vector2d to_cam = camera_xy - s_.pos;
  const double cam_yaw = std::atan2(to_cam.y(), to_cam.x());
  double want = s_.body_yaw;
  const Facing f = a ? a->facing : Facing::Path;
  if (f == Facing::Path) {
    if (s_.walking) want = motion_yaw;
  } else if (f == Facing::Robot)
    want = cam_yaw;
  else if (f == Facing::Away)
    want = cam_yaw + kPi;
  else
    want = a->facing_angle;
  s_.body_yaw = turnTowards(s_.body_yaw, want, 4.0 * dt);
  double head_want = s_.body_yaw;
  if (s_.look) head_want = s_.body_yaw + std::clamp(wrap(cam_yaw - s_.body_yaw), -1.4, 1.4);
  s_.head_yaw = turnTowards(s_.head_yaw, head_want, 6.0 * dt);
  // Someone looking at the camera also tilts the head towards it (eyes ≈ 0.1 m below the top).
  double pitch_want = 0;
  if (s_.look)
    pitch_want = std::clamp(
        std::atan2(camera.z() - (spec_->height - 0.1), std::max(0.3, to_cam.norm())), -0.6, 0.4);
  s_.head_pitch += std::clamp(pitch_want - s_.head_pitch, -2.0 * dt, 2.0 * dt);
  if (!s_.walking) s_.phase = std::round(s_.phase / kPi) * kPi;  // feet together when standing
}

}  // namespace heed::robot::sim
