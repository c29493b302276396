#include "robot/skills/person_target.h"

namespace heed::robot {

const core::Track* findTrack(const core::PerceptionResult& r, int id) {
  for (const auto& t : r.tracks)
    if (t.id == id) return &t;
  return nullptr;
}

const core::Track* mostInterested(const core::PerceptionResult& r, double max_distance) {
  const core::Track* best = nullptr;
  for (const auto& t : r.tracks) {
    if (t.state != core::TrackState::Confirmed || t.base.norm() >= max_distance) continue;
    if (!best || t.interest > best->interest + 1e-9 ||
        (t.interest > best->interest - 1e-9 && t.base.norm() < best->base.norm()))
      best = &t;
  }
  return best;
}

Eigen::Vector3d headPoint(const core::Track& t) {
  return {t.x(0), t.x(1), t.height > 1.0 ? t.height : 1.75};
}

AgentMessage fixateMessage(const core::Track& t, double stamp, double min_tilt) {
  AgentMessage m;
  m.type = msg::kFixate;
  m.stamp = stamp;
  const Eigen::Vector3d p = headPoint(t);
  m.numbers = {{"x", p.x()}, {"y", p.y()}, {"z", p.z()}, {"z_low", 0.5}, {"min_tilt", min_tilt}};
  return m;
}

}  // namespace heed::robot
