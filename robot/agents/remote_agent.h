#pragma once
// Agents in another process (multi-agent paper §2: an agent may run anywhere; the Facilitator
// hides where). Both ends hold one ZeroMQ PAIR socket over tcp, owned by an I/O thread of
// their own; what crosses is AgentMessage's byte form (encode / decodeAgentMessage), never a
// shared perception result.
// - RemoteAgentProxy, on the robot: a local agent under the remote agent's name and services.
//   What it is sent goes to the remote process; what the remote process sends back (its
//   agents' messages to a service here) is delivered through this process's Facilitator.
// - RemoteAgentHost, in the other process: binds the socket, posts what arrives to its own
//   Facilitator by the addressed name, and offers `uplink` agents: registered there under a
//   service of the robot's ("events", …), they forward what they receive to the robot.
// A link that is down or slow drops and counts instead of blocking an agent (the bounded
// queue of kQueue messages per direction), like a full inbox.
// Threading: as Agent; constructors and destructors from one thread. The link's I/O thread
// delivers into the Facilitator until the proxy or host is destroyed: the Facilitator and the
// agents it may deliver to must outlive it.
#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/common/result.h"
#include "robot/agents/agent.h"
#include "robot/agents/facilitator.h"

namespace heed::robot {

struct RemoteLinkCounters {
  std::uint64_t sent = 0, received = 0;
  std::uint64_t dropped = 0;    // the outgoing queue was full
  std::uint64_t malformed = 0;  // bytes that did not decode, or an address that is neither
                                // "name:…" nor "service:…"
  // Decoded and well addressed, but no agent here took it: no agent of that name or offering
  // that service (yet: one registered after the link opened misses what came before), or its
  // inbox was full.
  std::uint64_t undelivered = 0;
};

// One end of the link: the socket and its I/O thread (private to this file's classes).
class RemoteLink;

class RemoteAgentProxy final : public Agent {
 public:
  // Connects to the host's endpoint ("tcp://127.0.0.1:5555"); messages from it are delivered
  // through `here`.
  static core::Result<std::unique_ptr<RemoteAgentProxy>> connect(std::string name,
                                                                 std::vector<std::string> services,
                                                                 const std::string& endpoint,
                                                                 Facilitator& here);
  ~RemoteAgentProxy() override;
  RemoteLinkCounters linkCounters() const;

 private:
  RemoteAgentProxy(std::string name, std::vector<std::string> services);
  void handle(const AgentMessage& m) override;
  void tick(double) override {}
  std::unique_ptr<RemoteLink> link_;
};

class RemoteAgentHost {
 public:
  // Binds `endpoint` (tcp://127.0.0.1:0 picks a port: see endpoint()); delivers through `here`.
  static core::Result<std::unique_ptr<RemoteAgentHost>> bind(const std::string& endpoint,
                                                             Facilitator& here);
  ~RemoteAgentHost();
  std::string endpoint() const;
  // An agent that forwards what it receives to the robot's `service`; register it in this
  // process's Facilitator.
  std::unique_ptr<Agent> uplink(const std::string& service);
  RemoteLinkCounters linkCounters() const;

 private:
  RemoteAgentHost() = default;
  std::unique_ptr<RemoteLink> link_;
};

}  // namespace heed::robot
