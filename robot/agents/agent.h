#pragma once
// Agent (multi-agent paper §2): a named unit offering services, running at its own rate, with
// a bounded inbox. Agents talk to each other only through messages delivered by the
// Facilitator, so any of them could run elsewhere. An AgentRunner calls runOnce(): it first
// hands every queued message to handle(), then calls tick() when the agent's period is due.
// Threading: post(), rate(), setRate() and the counters from any thread; handle() and tick()
// only from the runner's thread for this agent (never two at once).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "robot/agents/agent_message.h"

namespace heed::robot {

class Facilitator;

struct AgentCounters {
  std::uint64_t received = 0;  // messages accepted into the inbox
  std::uint64_t dropped = 0;   // refused because the inbox was full
  std::uint64_t ticks = 0;
  std::uint64_t errors = 0;  // exceptions caught around handle() / tick()
  std::string last_error;
};

class Agent {
 public:
  Agent(std::string name, std::vector<std::string> services, double rate_hz,
        std::size_t inbox_capacity = 64);
  virtual ~Agent() = default;
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  const std::string& name() const { return name_; }
  const std::vector<std::string>& services() const { return services_; }
  double rate() const { return rate_.load(); }
  core::Status setRate(double hz);  // > 0 and ≤ 1000 Hz

  // Queues a message; false = the inbox is full (the message is dropped and counted).
  bool post(AgentMessage m);
  AgentCounters counters() const;
  bool hasMail() const;

  // The runner's entry point at time `now` (s): messages first, then tick() when due.
  // Exceptions from handle()/tick() are caught, counted and kept as last_error.
  void runOnce(double now);
  double nextDue() const { return next_due_; }  // s, runner thread only
  // Blocks until a message arrives, `wake` is set, or `timeout_s` passes (threaded runner).
  void waitForMail(double timeout_s, const std::atomic<bool>& wake);
  void notify();

  void attach(Facilitator* f) { facilitator_ = f; }

 protected:
  virtual void handle(const AgentMessage& m) = 0;
  virtual void tick(double now) = 0;
  // Sends to every agent that offers `service`; returns how many accepted it.
  int sendTo(const std::string& service, AgentMessage m) const;
  AgentMessage message(const char* type, double stamp) const;

 private:
  std::string name_;
  std::vector<std::string> services_;
  std::atomic<double> rate_;
  std::size_t capacity_;
  Facilitator* facilitator_ = nullptr;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<AgentMessage> inbox_;
  AgentCounters counters_;
  double next_due_ = 0;
  std::vector<AgentMessage> batch_;
};

}  // namespace heed::robot
