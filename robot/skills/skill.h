#pragma once
// Skill (multi-agent paper §3): a task made of behaviours, with the start / running / halted
// shape of a stateful action. Start (texts = parameters, validated against the skill's
// parameter list) → onStart; every period while running → onRunning; Stop or pre-emption →
// onHalted, which switches its behaviours off. A Stop counts only from whoever started the
// skill, or with texts force = 1 (the server), so that a composite skill stopping its
// sub-skill cannot stop the skill the operator has just started in its place. Every transition is
// an Event sent to the "events" service. Skills read the perception results they receive (service
// "perception"). Threading: as Agent; status(), parameters() and validate() from any thread.
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "robot/agents/agent.h"

namespace heed::robot {

enum class SkillStatus { Idle, Running, Succeeded, Failed, Halted };
const char* toString(SkillStatus s);

struct SkillParameter {
  std::string name;
  double value = 0;  // default
  double min = 0, max = 0;
  std::string unit, help;
};

using SkillArguments = std::map<std::string, double>;

class Skill : public Agent {
 public:
  // extra_services: more services to offer (Interact hears the "events" of its sub-skills).
  Skill(std::string name, std::string service, double rate_hz, std::vector<SkillParameter> params,
        std::vector<std::string> extra_services = {});
  SkillStatus status() const;
  std::string statusText() const;  // "running", "failed: lost the person", ...
  const std::vector<SkillParameter>& parameters() const { return params_; }
  // Names and numbers → every parameter with defaults filled in, or the reason it is refused.
  core::Result<SkillArguments> validate(const std::map<std::string, std::string>& given) const;

 protected:
  virtual void onStart(const SkillArguments& args, double now) = 0;
  virtual void onRunning(double now) = 0;
  virtual void onHalted(double now) = 0;
  // Perception results while running (the latest is also kept in latest()).
  virtual void onPerception(const core::PerceptionResult&) {}
  virtual void onOtherMessage(const AgentMessage&) {}

  void succeed(const std::string& text, double now);
  void failWith(const std::string& why, double now);
  void event(const std::string& type, const std::string& text, double now, int track_id = -1);
  void activate(const char* service, AgentMessage m);
  void deactivate(const char* service, double now);
  void update(const char* service, AgentMessage m);
  const std::shared_ptr<const core::PerceptionResult>& latest() const { return latest_; }
  double number(const char* name) const;  // the started value of a parameter

 private:
  void handle(const AgentMessage& m) final;
  void tick(double now) final;
  void finish(SkillStatus s, const std::string& type, const std::string& text, double now);
  std::vector<SkillParameter> params_;
  SkillArguments args_;
  std::string starter_;
  std::shared_ptr<const core::PerceptionResult> latest_;
  mutable std::mutex mu_;
  SkillStatus status_ = SkillStatus::Idle;
  std::string text_ = "idle";
};

}  // namespace heed::robot
