#include "robot/skills/person_skill.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "robot/skills/person_target.h"

namespace heed::robot {

namespace {
// Another person, seen this frame, stands nearer on the bearing of t's predicted position
// (within their two half-widths, 0.25 m each): t is hidden behind them, not gone.
bool hiddenBehindAnother(const core::PerceptionResult& r, const core::Track& t) {
  const double d = t.base.norm();
  const double bearing = std::atan2(t.base.y(), t.base.x());
  for (const auto& o : r.tracks) {
    if (o.id == t.id || !o.matched) continue;
    const double od = o.base.norm();
    if (od < 0.3 || od > d - 0.2) continue;
    const double half = std::atan2(0.5, od);
    if (std::abs(std::remainder(std::atan2(o.base.y(), o.base.x()) - bearing,
                                2 * std::numbers::pi)) <= half)
      return true;
  }
  return false;
}
}  // namespace

std::vector<SkillParameter> personParameters(std::vector<SkillParameter> own) {
  own.insert(own.begin(),
             {{"track_id", -1, -1, 1e9, "", "the person (−1: the most interested confirmed one)"},
              {"lost_timeout", 2.0, 0.1, 30, "s", "unseen this long: PersonLost"},
              {"hidden_timeout", 5.0, 0.1, 30, "s",
               "unseen this long behind a nearer person: PersonLost"}});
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
  hidden_ = false;
  return true;
}

const core::Track* PersonSkill::seen(const core::PerceptionResult& r) {
  const core::Track* t = findTrack(r, person_);
  if (t && t->matched) {
    last_seen_ = r.stamp;
    hidden_ = false;
    return t;
  }
  // Once seen to pass behind a nearer person, the person is hidden until seen again: they
  // are lost only after hidden_timeout (walking behind someone takes longer than 2 s).
  hidden_ = hidden_ || (t && hiddenBehindAnother(r, *t));
  const double limit =
      hidden_ ? std::max(number("lost_timeout"), number("hidden_timeout")) : number("lost_timeout");
  if (r.stamp - last_seen_ > limit) {
    event("PersonLost",
          "person " + std::to_string(person_) + " unseen for " +
              std::to_string(r.stamp - last_seen_).substr(0, 4) + " s",
          r.stamp, person_);
    failWith("lost person " + std::to_string(person_), r.stamp);
  }
  return nullptr;
}

}  // namespace heed::robot
