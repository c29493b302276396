#pragma once
// Behaviour (multi-agent paper §3): an agent that skills switch on and off. Active only
// between an Activate and a Deactivate message; Activate carries its parameters as numbers.
// The sender of the last Activate owns the behaviour: Deactivate and updates from other
// senders are ignored (a pre-empted skill cannot switch off its successor's behaviour).
// state() is what the robot state shows ("running", "idle", "failed: …").
// Threading: as Agent; state() from any thread.
#include <mutex>
#include <string>

#include "robot/agents/agent.h"

namespace heed::robot {

class Behaviour : public Agent {
 public:
  using Agent::Agent;
  bool active() const;
  std::string state() const;

 protected:
  // Activate's parameters (false = refused: the behaviour stays idle and says why in state()).
  virtual bool onActivate(const AgentMessage& m, double now) = 0;
  virtual void onDeactivate() {}
  // Messages other than Activate / Deactivate.
  virtual void onMessage(const AgentMessage&) {}
  // One period while active.
  virtual void onTick(double now) = 0;
  void fail(const std::string& why);

 private:
  void handle(const AgentMessage& m) final;
  void tick(double now) final;
  mutable std::mutex mu_;
  bool active_ = false;
  std::string state_ = "idle";
  std::string owner_;
  double last_now_ = 0;
};

}  // namespace heed::robot
