#include "robot/behaviours/behaviour.h"

namespace heed::robot {

bool Behaviour::active() const {
  std::lock_guard lk(mu_);
  return active_;
}

std::string Behaviour::state() const {
  std::lock_guard lk(mu_);
  return state_;
}

void Behaviour::fail(const std::string& why) {
  std::lock_guard lk(mu_);
  active_ = false;
  state_ = "failed: " + why;
}

void Behaviour::handle(const AgentMessage& m) {
  if (m.type == msg::kActivate) {
    const bool ok = onActivate(m, m.stamp > 0 ? m.stamp : last_now_);
    std::lock_guard lk(mu_);
    if (ok) {
      active_ = true;
      state_ = "running";
      owner_ = m.sender;
    }
  } else if (m.type == msg::kDeactivate) {
    bool was = false;
    {
      std::lock_guard lk(mu_);
      // A skill that was pre-empted may say Deactivate after its successor's Activate.
      if (!owner_.empty() && m.sender != owner_ && m.text("force") != "1") return;
      was = active_;
      owner_.clear();
      active_ = false;
      state_ = "idle";
    }
    if (was) onDeactivate();
  } else {
    {
      std::lock_guard lk(mu_);
      if (!owner_.empty() && m.sender != owner_) return;  // updates from the owner only
    }
    onMessage(m);
  }
}

void Behaviour::tick(double now) {
  last_now_ = now;
  if (active()) onTick(now);
}

}  // namespace heed::robot
