#include "robot/server/safety_gate.h"

#include <algorithm>
#include <cmath>

namespace heed::robot {

class SafetyGate::GuardedPlatform final : public RobotPlatform {
 public:
  explicit GuardedPlatform(SafetyGate& g) : g_(g) {}
  core::Status setVelocity(double v, double omega) override {
    if (!std::isfinite(v) || !std::isfinite(omega))
      return core::makeError("velocity command must be finite");
    {
      std::lock_guard lk(g_.mu_);
      if (g_.engaged_) return core::makeError("emergency stop engaged: " + g_.reason_);
      if (!g_.tripped_.empty())
        return core::makeError("watchdog: the " + g_.tripped_ + " loop stalled; platform stopped");
    }
    const PlatformLimits lim = g_.platform_.limits();
    return g_.platform_.setVelocity(std::clamp(v, -lim.max_v, lim.max_v),
                                    std::clamp(omega, -lim.max_omega, lim.max_omega));
  }
  core::Status emergencyStop() override { return g_.platform_.emergencyStop(); }
  core::Result<Odometry> odometry() const override { return g_.platform_.odometry(); }
  core::Result<SonarScan> sonars() const override { return g_.platform_.sonars(); }
  const std::vector<SonarPose>& sonarPoses() const override { return g_.platform_.sonarPoses(); }
  PlatformLimits limits() const override { return g_.platform_.limits(); }
  std::string name() const override { return g_.platform_.name(); }

 private:
  SafetyGate& g_;
};

class SafetyGate::GuardedPtu final : public Ptu {
 public:
  explicit GuardedPtu(SafetyGate& g) : g_(g) {}
  core::Status setTarget(const core::PtuAngles& target) override {
    if (g_.engaged()) return core::makeError("emergency stop engaged: the PTU is held");
    return g_.ptu_.setTarget(target);
  }
  core::Status setSpeed(const PtuSpeed& speed) override { return g_.ptu_.setSpeed(speed); }
  core::Result<PtuState> state() const override { return g_.ptu_.state(); }
  core::PtuLimits limits() const override { return g_.ptu_.limits(); }
  PtuSpeed maxSpeed() const override { return g_.ptu_.maxSpeed(); }
  std::string name() const override { return g_.ptu_.name(); }

 private:
  SafetyGate& g_;
};

SafetyGate::SafetyGate(RobotPlatform& platform, Ptu& ptu, double watchdog_timeout)
    : platform_(platform),
      ptu_(ptu),
      timeout_(watchdog_timeout),
      guarded_platform_(std::make_unique<GuardedPlatform>(*this)),
      guarded_ptu_(std::make_unique<GuardedPtu>(*this)) {}

SafetyGate::~SafetyGate() = default;

RobotPlatform& SafetyGate::platform() { return *guarded_platform_; }
Ptu& SafetyGate::ptu() { return *guarded_ptu_; }

core::Status SafetyGate::engage(const std::string& why) {
  {
    std::lock_guard lk(mu_);
    engaged_ = true;
    reason_ = why.empty() ? "by command" : why;
  }
  core::Status brake = platform_.emergencyStop();
  // Hold the PTU: its target becomes where it is now.
  if (auto s = ptu_.state(); s.ok()) (void)ptu_.setTarget(s->angles);
  if (!brake)
    return core::makeError("emergency stop: the platform did not take the stop: " +
                           brake.message());
  return {};
}

void SafetyGate::release() {
  std::lock_guard lk(mu_);
  engaged_ = false;
  reason_.clear();
}

bool SafetyGate::engaged() const {
  std::lock_guard lk(mu_);
  return engaged_;
}

std::string SafetyGate::reason() const {
  std::lock_guard lk(mu_);
  if (engaged_) return reason_;
  return tripped_.empty() ? "" : "watchdog: " + tripped_ + " loop stalled";
}

bool SafetyGate::tripped() const {
  std::lock_guard lk(mu_);
  return !tripped_.empty();
}

void SafetyGate::report(const std::string& loop, double now) {
  std::lock_guard lk(mu_);
  last_report_[loop] = now;
  if (tripped_ == loop) tripped_.clear();
}

std::string SafetyGate::check(double now) {
  std::string stalled;
  {
    std::lock_guard lk(mu_);
    for (const auto& [loop, t] : last_report_)
      if (now - t > timeout_.load()) stalled = loop;
    if (stalled.empty() || tripped_ == stalled) return stalled;
    tripped_ = stalled;
  }
  (void)platform_.setVelocity(0, 0);
  return stalled;
}

}  // namespace heed::robot
