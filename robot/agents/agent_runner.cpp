#include "robot/agents/agent_runner.h"

#include <algorithm>

namespace heed::robot {

void SteppedRunner::step(double now) {
  for (Agent* a : agents_) a->runOnce(now);
  // Messages sent during the step reach their receivers within it; a bound keeps two agents
  // that answer each other forever from hanging the step.
  for (int round = 0; round < 16; ++round) {
    bool any = false;
    for (Agent* a : agents_)
      if (a->hasMail()) {
        any = true;
        a->runOnce(now);
      }
    if (!any) break;
  }
}

ThreadedRunner::ThreadedRunner(Clock clock) : clock_(std::move(clock)) {}

ThreadedRunner::~ThreadedRunner() { stop(); }

void ThreadedRunner::start() {
  stopping_ = false;
  for (Agent* a : agents_) {
    threads_.emplace_back([this, a] {
      while (!stopping_) {
        const double now = clock_();
        a->runOnce(now);
        const double wait = std::clamp(a->nextDue() - clock_(), 0.0, 0.5);
        a->waitForMail(wait, stopping_);
      }
    });
  }
}

void ThreadedRunner::stop() {
  stopping_ = true;
  for (Agent* a : agents_) a->notify();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
  threads_.clear();
}

}  // namespace heed::robot
