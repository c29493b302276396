#include "robot/skills/look_for_person.h"

#include <algorithm>
#include <numbers>

#include "robot/skills/person_target.h"

namespace heed::robot {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

LookForPerson::LookForPerson(double rate_hz)
    : Skill("LookForPerson", "skill.look_for_person", rate_hz,
            {{"near", 2.0, 0.3, 8.0, "m", "people nearer than this are taken (d_l)"},
             {"amplitude_deg", 60, 5, 139, "deg", "half-width of the sweep"},
             {"speed_deg_s", 110, 5, 114, "deg/s", "pan speed of the sweep"},
             {"tilt_deg", 10, -47, 31, "deg", "tilt of the sweep (lowest tilt while attending)"},
             {"attend", 1, 0, 1, "", "1: pause the sweep on people within attend_range"},
             {"attend_range", 3.0, 0.5, 8.0, "m", "people nearer than this are looked at"},
             {"attend_for", 1.2, 0.1, 10.0, "s", "longest look at an unverified candidate"}}) {}

void LookForPerson::onStart(const SkillArguments&, double now) {
  found_ = attending_ = -1;
  done_.clear();
  sweeping_ = fixating_ = false;
  sweep(now);
}

void LookForPerson::onHalted(double now) {
  if (sweeping_) deactivate("behaviour.inspect_around", now);
  if (fixating_) deactivate("behaviour.fixate_point", now);
  sweeping_ = fixating_ = false;
}

void LookForPerson::sweep(double now) {
  if (fixating_) deactivate("behaviour.fixate_point", now);
  fixating_ = false;
  if (sweeping_) return;
  AgentMessage m = message(msg::kActivate, now);
  m.numbers = {{"amplitude", number("amplitude_deg") * kDeg},
               {"speed", number("speed_deg_s") * kDeg},
               {"tilt", number("tilt_deg") * kDeg}};
  activate("behaviour.inspect_around", std::move(m));
  sweeping_ = true;
}

void LookForPerson::look(const core::Track& t, double now) {
  if (sweeping_) deactivate("behaviour.inspect_around", now);
  sweeping_ = false;
  AgentMessage m = fixateMessage(t, now, number("tilt_deg") * kDeg);
  if (!fixating_)
    activate("behaviour.fixate_point", std::move(m));
  else
    update("behaviour.fixate_point", std::move(m));
  fixating_ = true;
}

void LookForPerson::onPerception(const core::PerceptionResult& r) {
  if (const core::Track* t = mostInterested(r, number("near"))) {
    found_ = t->id;
    event("PersonFound",
          "person " + std::to_string(t->id) + " at " + std::to_string(t->base.norm()).substr(0, 4) +
              " m, interest " + std::to_string(t->interest).substr(0, 4),
          r.stamp, t->id);
    succeed("found person " + std::to_string(t->id), r.stamp);
    return;
  }
  if (number("attend") >= 0.5) attend(r);
}

void LookForPerson::attend(const core::PerceptionResult& r) {
  const double range = number("attend_range");
  const core::Track* cur = nullptr;
  for (const auto& t : r.tracks)
    if (t.id == attending_ && t.base.norm() <= range) cur = &t;
  if (cur && !cur->face_seen && r.stamp - attend_since_ >= number("attend_for")) {
    done_.push_back(cur->id);  // no face in time: sweep on
    cur = nullptr;
  }
  if (!cur) {
    attending_ = -1;
    // The nearest of the face-verified people and the candidates not yet looked at: an
    // unverified person standing nearer than a verified one is looked at first (watching a
    // verified person farther away would leave the nearer one unseen above the image).
    for (const auto& t : r.tracks) {
      if (t.base.norm() > range) continue;
      const bool unlooked = t.state == core::TrackState::Tentative &&
                            std::find(done_.begin(), done_.end(), t.id) == done_.end();
      if (!t.face_seen && !unlooked) continue;
      if (!cur || t.base.norm() < cur->base.norm()) cur = &t;
    }
    if (cur) {
      attending_ = cur->id;
      attend_since_ = r.stamp;
    }
  }
  if (cur)
    look(*cur, r.stamp);
  else
    sweep(r.stamp);
}

}  // namespace heed::robot
