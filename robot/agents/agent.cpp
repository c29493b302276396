#include "robot/agents/agent.h"

#include <chrono>
#include <cmath>
#include <exception>

#include "robot/agents/facilitator.h"

namespace heed::robot {

Agent::Agent(std::string name, std::vector<std::string> services, double rate_hz,
             std::size_t inbox_capacity)
    : name_(std::move(name)),
      services_(std::move(services)),
      rate_(rate_hz),
      capacity_(inbox_capacity == 0 ? 1 : inbox_capacity) {}

core::Status Agent::setRate(double hz) {
  if (!std::isfinite(hz) || hz <= 0 || hz > 1000)
    return core::makeError(name_ + ": rate " + std::to_string(hz) + " Hz is outside (0, 1000] Hz");
  rate_ = hz;
  return {};
}

bool Agent::post(AgentMessage m) {
  {
    std::lock_guard lk(mu_);
    if (inbox_.size() >= capacity_) {
      ++counters_.dropped;
      return false;
    }
    inbox_.push_back(std::move(m));
    ++counters_.received;
  }
  cv_.notify_one();
  return true;
}

AgentCounters Agent::counters() const {
  std::lock_guard lk(mu_);
  return counters_;
}

bool Agent::hasMail() const {
  std::lock_guard lk(mu_);
  return !inbox_.empty();
}

void Agent::runOnce(double now) {
  {
    std::lock_guard lk(mu_);
    batch_.assign(std::make_move_iterator(inbox_.begin()), std::make_move_iterator(inbox_.end()));
    inbox_.clear();
  }
  auto guarded = [&](auto&& fn) {
    try {
      fn();
    } catch (const std::exception& e) {
      std::lock_guard lk(mu_);
      ++counters_.errors;
      counters_.last_error = e.what();
    }
  };
  for (const auto& m : batch_) guarded([&] { handle(m); });
  batch_.clear();
  if (now + 1e-9 >= next_due_) {
    guarded([&] { tick(now); });
    const double period = 1.0 / rate_.load();
    // Keep the phase, but never queue up missed periods after a stall.
    next_due_ = (now - next_due_ > period) ? now + period : next_due_ + period;
    if (next_due_ <= now) next_due_ = now + period;
    std::lock_guard lk(mu_);
    ++counters_.ticks;
  }
}

void Agent::waitForMail(double timeout_s, const std::atomic<bool>& wake) {
  std::unique_lock lk(mu_);
  cv_.wait_for(lk, std::chrono::duration<double>(timeout_s > 0 ? timeout_s : 0),
               [&] { return !inbox_.empty() || wake.load(); });
}

void Agent::notify() {
  std::lock_guard lk(mu_);
  cv_.notify_all();
}

int Agent::sendTo(const std::string& service, AgentMessage m) const {
  if (!facilitator_) return 0;
  if (m.sender.empty()) m.sender = name_;
  return facilitator_->sendToService(service, m);
}

AgentMessage Agent::message(const char* type, double stamp) const {
  AgentMessage m;
  m.type = type;
  m.sender = name_;
  m.stamp = stamp;
  return m;
}

}  // namespace heed::robot
