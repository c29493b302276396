#include "robot/skills/interact.h"

#include <cstdio>

#include "robot/skills/person_target.h"

namespace heed::robot {

namespace {
const char* serviceOf(Interact::Phase p) {
  switch (p) {
    case Interact::Phase::Look:
      return "skill.look_for_person";
    case Interact::Phase::Face:
      return "skill.face_person";
    case Interact::Phase::Follow:
      return "skill.follow_person";
    case Interact::Phase::None:
      break;
  }
  return "";
}
std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}
constexpr double kArrived = 0.05;  // m: Follow Person has brought the robot near enough
}  // namespace

const char* Interact::toString(Phase p) {
  switch (p) {
    case Phase::None:
      return "None";
    case Phase::Look:
      return "Look";
    case Phase::Face:
      return "Face";
    case Phase::Follow:
      return "Follow";
  }
  return "?";
}

Interact::Interact(double rate_hz)
    : Skill("Interact", "skill.interact", rate_hz,
            {{"look_near", 0.8, 0.3, 5.0, "m", "Look For Person takes people nearer than this"},
             {"near", 0.8, 0.4, 5.0, "m", "Follow Person brings the robot this near, then Face"},
             {"far", 1.0, 0.5, 6.0, "m", "a faced person beyond this is followed"},
             {"lost_timeout", 2.0, 0.1, 30, "s", "unseen this long: back to Look For Person"}},
            {"events"}) {}

void Interact::stopChild(double now) {
  if (phase_ == Phase::None) return;
  AgentMessage stop = message("Stop", now);
  stop.texts["reason"] = "";
  sendTo(serviceOf(phase_), std::move(stop));
}

void Interact::enter(Phase p, double now, const std::string& why) {
  const Phase from = phase_;
  stopChild(now);
  phase_ = p;
  AgentMessage start = message("Start", now);
  if (p == Phase::Look) {
    start.texts["near"] = std::to_string(number("look_near"));
  } else {
    start.texts["track_id"] = std::to_string(person_);
    start.texts["lost_timeout"] = std::to_string(number("lost_timeout"));
    if (p == Phase::Follow) start.texts["distance"] = std::to_string(number("near"));
  }
  sendTo(serviceOf(p), std::move(start));
  event("InteractPhase", std::string(toString(from)) + " -> " + toString(p) + ": " + why, now,
        person_);
}

void Interact::onStart(const SkillArguments&, double now) {
  phase_ = Phase::None;
  person_ = -1;
  enter(Phase::Look, now, "started");
}

void Interact::onHalted(double now) {
  stopChild(now);
  phase_ = Phase::None;
}

void Interact::onOtherMessage(const AgentMessage& m) {
  if (m.type != msg::kEvent || status() != SkillStatus::Running) return;
  const std::string type = m.text("type"), skill = m.text("skill");
  if (phase_ == Phase::Look && skill == "LookForPerson" && type == "PersonFound") {
    person_ = static_cast<int>(m.number("track_id", -1));
    last_seen_ = m.stamp;
    enter(Phase::Face, m.stamp, "person " + std::to_string(person_) + " found");
  } else if ((phase_ == Phase::Face && skill == "FacePerson") ||
             (phase_ == Phase::Follow && skill == "FollowPerson")) {
    if (type == "SkillFailed") enter(Phase::Look, m.stamp, m.text("text"));
  }
}

void Interact::onPerception(const core::PerceptionResult& r) {
  if (phase_ != Phase::Face && phase_ != Phase::Follow) return;
  const core::Track* t = findTrack(r, person_);
  if (!t || !t->matched) {
    if (r.stamp - last_seen_ > number("lost_timeout"))
      enter(Phase::Look, r.stamp, "person " + std::to_string(person_) + " lost");
    return;
  }
  last_seen_ = r.stamp;
  const double d = t->base.norm();
  if (phase_ == Phase::Face && d > number("far"))
    enter(Phase::Follow, r.stamp,
          "person at " + fmt(d) + " m, beyond " + fmt(number("far")) + " m");
  else if (phase_ == Phase::Follow && d <= number("near") + kArrived)
    enter(Phase::Face, r.stamp,
          "person at " + fmt(d) + " m, within " + fmt(number("near") + kArrived) + " m");
}

}  // namespace heed::robot
