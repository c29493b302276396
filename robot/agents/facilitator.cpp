#include "robot/agents/facilitator.h"

#include <algorithm>

namespace heed::robot {

core::Status Facilitator::registerAgent(Agent& agent) {
  std::lock_guard lk(mu_);
  for (Agent* a : agents_)
    if (a->name() == agent.name())
      return core::makeError("an agent named '" + agent.name() + "' is already registered");
  agents_.push_back(&agent);
  agent.attach(this);
  return {};
}

void Facilitator::deregisterAgent(const std::string& name) {
  std::lock_guard lk(mu_);
  agents_.erase(std::remove_if(agents_.begin(), agents_.end(),
                               [&](Agent* a) {
                                 if (a->name() != name) return false;
                                 a->attach(nullptr);
                                 return true;
                               }),
                agents_.end());
}

std::vector<Agent*> Facilitator::snapshot() const {
  std::lock_guard lk(mu_);
  return agents_;
}

std::vector<std::string> Facilitator::lookup(const std::string& service) const {
  std::vector<std::string> out;
  for (Agent* a : snapshot())
    if (std::find(a->services().begin(), a->services().end(), service) != a->services().end())
      out.push_back(a->name());
  return out;
}

std::vector<std::string> Facilitator::agents() const {
  std::vector<std::string> out;
  for (Agent* a : snapshot()) out.push_back(a->name());
  return out;
}

bool Facilitator::has(const std::string& name) const {
  for (Agent* a : snapshot())
    if (a->name() == name) return true;
  return false;
}

bool Facilitator::sendTo(const std::string& name, const AgentMessage& m) const {
  for (Agent* a : snapshot())
    if (a->name() == name) return a->post(m);
  return false;
}

int Facilitator::sendToService(const std::string& service, const AgentMessage& m) const {
  int n = 0;
  for (Agent* a : snapshot())
    if (std::find(a->services().begin(), a->services().end(), service) != a->services().end())
      n += a->post(m) ? 1 : 0;
  return n;
}

}  // namespace heed::robot
