#include "robot/skills/person_skill.h"

#include "robot/skills/person_target.h"

namespace heed::robot {

std::vector<SkillParameter> personParameters(std::vector<SkillParameter> own) {
  own.insert(own.begin(),
             {{"track_id", -1, -1, 1e9, "", "the person (−1: the most interested confirmed one)"},
              {"lost_timeout", 2.0, 0.1, 30, "s", "unseen this long: PersonLost"}});
  return own;
}

bool PersonSkill::pickPerson(double now) {
  person_ = static_cast<int>(number("track_id"));
  const auto& r = latest();
  if (person_ < 0) {
    const core::Track* t = r ? mostInterested(*r, 1e9) : nullptr;
    if (!t) {
      failWith("no confirmed person to serve", now);
      return false;
    }
    person_ = t->id;
  } else if (!r || !findTrack(*r, person_)) {
    failWith("no track " + std::to_string(person_), now);
    return false;
  }
  last_seen_ = now;
  return true;
}

const core::Track* PersonSkill::seen(const core::PerceptionResult& r) {
  const core::Track* t = findTrack(r, person_);
  if (t && t->matched) {
    last_seen_ = r.stamp;
    return t;
  }
  if (r.stamp - last_seen_ > number("lost_timeout")) {
    event("PersonLost",
          "person " + std::to_string(person_) + " unseen for " +
              std::to_string(r.stamp - last_seen_).substr(0, 4) + " s",
          r.stamp, person_);
    failWith("lost person " + std::to_string(person_), r.stamp);
  }
  return nullptr;
}

}  // namespace heed::robot
