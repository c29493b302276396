#pragma once
// Interact — the multi-agent paper's application (its Fig. 7), composed of the three skills
// through the Facilitator: Look For Person until someone is found nearer `look_near`
// (0.8 m) → Face Person; when that person goes beyond `far` (1 m) → Follow Person to
// `near` (0.8 m) → Face Person again; a person lost for lost_timeout (2 s) → Look For Person.
// Every phase change is an InteractPhase event ("Look -> Face").
#include <string>

#include "robot/skills/skill.h"

namespace heed::robot {

class Interact final : public Skill {
 public:
  explicit Interact(double rate_hz = 15);
  enum class Phase { None, Look, Face, Follow };
  static const char* toString(Phase p);
  Phase phase() const { return phase_; }  // agent thread

 private:
  void onStart(const SkillArguments& args, double now) override;
  void onRunning(double) override {}
  void onHalted(double now) override;
  void onPerception(const core::PerceptionResult& r) override;
  void onOtherMessage(const AgentMessage& m) override;
  void enter(Phase p, double now, const std::string& why);
  void stopChild(double now);
  Phase phase_ = Phase::None;
  int person_ = -1;
  double last_seen_ = 0;
};

}  // namespace heed::robot
