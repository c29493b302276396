#pragma once
// Runs agents. Two ways, the same agent code:
// - SteppedRunner: the caller advances time (simulation, evaluation, --fast); every due agent
//   ticks once per step in registration order, and messages are passed on within the step
//   until every inbox is empty, so a run is deterministic.
// - ThreadedRunner: each agent on its own thread at its own rate on a clock, woken early by
//   mail; a slow agent delays only itself.
// Threading: SteppedRunner from one thread. ThreadedRunner: start()/stop() from one thread.
#include <atomic>
#include <functional>
#include <thread>
#include <vector>

#include "robot/agents/agent.h"

namespace heed::robot {

class SteppedRunner {
 public:
  void add(Agent& agent) { agents_.push_back(&agent); }
  // Runs every agent due at `now` (s) and delivers the messages this produces.
  void step(double now);

 private:
  std::vector<Agent*> agents_;
};

class ThreadedRunner {
 public:
  using Clock = std::function<double()>;  // s
  explicit ThreadedRunner(Clock clock);
  ~ThreadedRunner();  // stop()
  ThreadedRunner(const ThreadedRunner&) = delete;
  ThreadedRunner& operator=(const ThreadedRunner&) = delete;

  void add(Agent& agent) { agents_.push_back(&agent); }
  void start();
  void stop();  // wakes every agent and joins its thread; idempotent

 private:
  Clock clock_;
  std::vector<Agent*> agents_;
  std::vector<std::thread> threads_;
  std::atomic<bool> stopping_{false};
};

}  // namespace heed::robot
