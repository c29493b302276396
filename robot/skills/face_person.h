#pragma once
// Face Person (multi-agent paper §3): keeps the camera on one person (Fixate Point on their
// head) and turns the robot towards them (Align Robot To PTU), until stopped or the person
// is lost for lost_timeout.
#include "robot/skills/person_skill.h"

namespace heed::robot {

class FacePerson final : public PersonSkill {
 public:
  explicit FacePerson(double rate_hz = 15);

 private:
  void onStart(const SkillArguments& args, double now) override;
  void onRunning(double) override {}
  void onHalted(double now) override;
  void onPerception(const core::PerceptionResult& r) override;
  bool on_ = false;
};

}  // namespace heed::robot
