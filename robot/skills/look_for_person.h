#pragma once
// Look For Person (multi-agent paper §3): Inspect Around sweeps the room while PDetector &
// Tracker runs; the first frame with a confirmed person nearer than `near` (d_l) ends the
// skill with PersonFound for the most interested of them (fuzzy interest). With `attend` on,
// the sweep pauses on people within attend_range: it keeps looking at a face-verified person
// (they may be coming closer), and looks at the head of a not yet verified candidate for up to
// attend_for seconds so that its face can be checked, then sweeps on.
#include <vector>

#include "robot/skills/skill.h"

namespace heed::robot {

class LookForPerson final : public Skill {
 public:
  explicit LookForPerson(double rate_hz = 15);
  int foundTrack() const { return found_; }  // agent thread; -1 until PersonFound

 private:
  void onStart(const SkillArguments& args, double now) override;
  void onRunning(double) override {}
  void onHalted(double now) override;
  void onPerception(const core::PerceptionResult& r) override;
  void attend(const core::PerceptionResult& r);
  void sweep(double now);
  void look(const core::Track& t, double now);
  int found_ = -1;
  int attending_ = -1;
  double attend_since_ = 0;
  bool sweeping_ = false, fixating_ = false;
  std::vector<int> done_;
};

}  // namespace heed::robot
