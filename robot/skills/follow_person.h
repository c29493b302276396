#pragma once
// Follow Person (multi-agent paper §3): Fixate Point on the person's head and Approach Target
// towards them, keeping `distance` (d_fp) from them. When the person is not seen in a frame the
// robot keeps its distance from the tracker's prediction for up to `coast` seconds, then stops
// and drives on when they are seen again; unseen for lost_timeout: PersonLost.
#include "robot/skills/person_skill.h"

namespace heed::robot {

class FollowPerson final : public PersonSkill {
 public:
  explicit FollowPerson(double rate_hz = 15);

 private:
  void onStart(const SkillArguments& args, double now) override;
  void onRunning(double) override {}
  void onHalted(double now) override;
  void onPerception(const core::PerceptionResult& r) override;
  AgentMessage approach(const core::Track& t, double now, bool with_limits) const;
  bool fixating_ = false, driving_ = false;
};

}  // namespace heed::robot
