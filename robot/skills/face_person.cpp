#include "robot/skills/face_person.h"

#include "robot/skills/person_target.h"

namespace heed::robot {

FacePerson::FacePerson(double rate_hz)
    : PersonSkill("FacePerson", "skill.face_person", rate_hz, personParameters({})) {}

void FacePerson::onStart(const SkillArguments&, double now) {
  on_ = false;
  if (!pickPerson(now)) return;
  const core::Track* t = findTrack(*latest(), person());
  activate("behaviour.fixate_point", fixateMessage(*t, now));
  activate("behaviour.align_robot_to_ptu", message(msg::kActivate, now));
  on_ = true;
}

void FacePerson::onHalted(double now) {
  if (!on_) return;
  deactivate("behaviour.fixate_point", now);
  deactivate("behaviour.align_robot_to_ptu", now);
  on_ = false;
}

void FacePerson::onPerception(const core::PerceptionResult& r) {
  if (const core::Track* t = seen(r)) update("behaviour.fixate_point", fixateMessage(*t, r.stamp));
}

}  // namespace heed::robot
