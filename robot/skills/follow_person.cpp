#include "robot/skills/follow_person.h"

#include "robot/skills/person_target.h"

namespace heed::robot {

FollowPerson::FollowPerson(double rate_hz)
    : PersonSkill(
          "FollowPerson", "skill.follow_person", rate_hz,
          personParameters({{"distance", 0.8, 0.5, 5.0, "m", "distance kept (d_fp)"},
                            {"max_v", 0.5, 0.05, 1.5, "m/s", "highest forward speed"},
                            {"safety", 0.5, 0.2, 2.0, "m", "closest approach to an obstacle"}})) {}

AgentMessage FollowPerson::approach(const core::Track& t, double now, bool with_limits) const {
  AgentMessage m = message(msg::kApproach, now);
  m.numbers = {{"x", t.x(0)}, {"y", t.x(1)}, {"keep", number("distance")}};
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
    if (driving_) deactivate("behaviour.approach_target", r.stamp);  // stop until seen again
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
