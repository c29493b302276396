#pragma once
// Facilitator (multi-agent paper §2): the yellow pages of the agent society. Agents register
// under their name with the services they offer, are looked up by service, and receive
// messages addressed to a name or a service. A remote agent is registered through a proxy
// agent whose post() forwards over the network, so senders never know where an agent runs.
// Threading: every member is thread-safe; delivery happens outside the registry lock.
#include <mutex>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "robot/agents/agent.h"

namespace heed::robot {

class Facilitator {
 public:
  // The agent must outlive its registration. A second agent of the same name is refused.
  core::Status registerAgent(Agent& agent);
  void deregisterAgent(const std::string& name);
  std::vector<std::string> lookup(const std::string& service) const;  // names, registration order
  std::vector<std::string> agents() const;
  bool has(const std::string& name) const;
  // false if no such agent or its inbox is full.
  bool sendTo(const std::string& name, const AgentMessage& m) const;
  int sendToService(const std::string& service, const AgentMessage& m) const;

 private:
  std::vector<Agent*> snapshot() const;
  mutable std::mutex mu_;
  std::vector<Agent*> agents_;
};

}  // namespace heed::robot
