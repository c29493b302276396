#include "robot/skills/follow_person.h"

#include "robot/skills/person_target.h"

namespace heed::robot {

FollowPerson::FollowPerson(double rate_hz)
    : PersonSkill(
          "FollowPerson", "skill.follow_person", rate_hz,
          personParameters({{"distance", 0.8, 0.5, 5.0, "m", "distance kept (d_fp)"},
                            {"max_v", 0.5, 0.05, 1.5, "m/s", "highest forward speed"},
                            {"safety", 0.5, 0.2, 2.0, "m", "closest approach to an obstacle"},
                            {"coast", 1.0, 0.0, 5.0, "s",
                             "unseen this long, keep the distance from the predicted position"}})) {
}

AgentMessage FollowPerson::approach(const core::Track& t, double now, bool with_limits) const {
  AgentMessage m = message(msg::kApproach, now);
  m.numbers = {
      {"x", t.x(0)}, {"y", t.x(1)}, {"keep", number("distance")}, {"vx", t.x(2)}, {"vy", t.x(3)}};
  if (with_limits) {
    m.numbers["max_v"] = number("max_v");
    m.numbers["safety"] = number("safety");
  }
  return m;
}

void FollowPerson::onStart(const SkillArguments&, double now) {
  fixating_ = driving_ = false;
  if (!pickPerson(now)) return;
  const core::Track* t = findTrack(*latest(), person());
  activate("behaviour.fixate_point", fixateMessage(*t, now));
  activate("behaviour.approach_target", approach(*t, now, true));
  fixating_ = driving_ = true;
}

void FollowPerson::onHalted(double now) {
  if (fixating_) deactivate("behaviour.fixate_point", now);
  if (driving_) deactivate("behaviour.approach_target", now);
  fixating_ = driving_ = false;
}

void FollowPerson::onPerception(const core::PerceptionResult& r) {
  const core::Track* t = seen(r);
  if (status() != SkillStatus::Running) return;
  if (!t) {
    // Unseen for up to `coast`: keep the distance from where the tracker predicts the person,
    // so that someone hidden while walking at the robot is backed away from, not waited for
    // until they stand too near to be seen. Then stop until they are seen again.
    const core::Track* predicted = findTrack(r, person());
    if (driving_ && predicted && r.stamp - lastSeen() <= number("coast")) {
      update("behaviour.fixate_point", fixateMessage(*predicted, r.stamp));
      update("behaviour.approach_target", approach(*predicted, r.stamp, false));
      return;
    }
    if (driving_) deactivate("behaviour.approach_target", r.stamp);
    driving_ = false;
    return;
  }
  update("behaviour.fixate_point", fixateMessage(*t, r.stamp));
  if (driving_)
    update("behaviour.approach_target", approach(*t, r.stamp, false));
  else
    activate("behaviour.approach_target", approach(*t, r.stamp, true));
  driving_ = true;
}

}  // namespace heed::robot
