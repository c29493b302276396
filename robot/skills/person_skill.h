#pragma once
// What Face Person and Follow Person share: the person they serve (given by track id, or the
// most interested confirmed person when the id is −1), the time it was last seen, and the
// PersonLost failure after lost_timeout seconds unseen (hidden_timeout when they went out of
// sight behind a nearer person).
#include "robot/skills/skill.h"

namespace heed::robot {

class PersonSkill : public Skill {
 public:
  using Skill::Skill;
  int person() const { return person_; }  // agent thread

 protected:
  // Picks the person at start; false = nobody to serve (the skill has failed).
  bool pickPerson(double now);
  // The person's track in `r` when it was matched this frame; nullptr otherwise. Fails the
  // skill with PersonLost when the person has not been seen for lost_timeout.
  const core::Track* seen(const core::PerceptionResult& r);
  double lastSeen() const { return last_seen_; }  // when the person was last matched

 private:
  int person_ = -1;
  double last_seen_ = 0;
  bool hidden_ = false;  // unseen since passing behind a nearer person
};

// Parameters every person skill takes.
std::vector<SkillParameter> personParameters(std::vector<SkillParameter> own);

}  // namespace heed::robot
