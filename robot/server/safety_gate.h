#pragma once
// SafetyGate: what stands between the agents and the hardware. It hands out a RobotPlatform
// and a Ptu that forward to the real ones, except that
// - the emergency stop (engage) commands zero velocity at once with the platform's hard
//   brake, holds the PTU where it is, refuses every motion command and latches until
//   release();
// - the watchdog stops the platform when a loop it watches (perception, control) has not
//   reported within its timeout; motion resumes with the next command after it reports again;
// - velocity commands are clamped to the platform's limits (and must be finite).
// Threading: every member is thread-safe.
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "robot/hw/ptu.h"
#include "robot/hw/robot_platform.h"

namespace heed::robot {

class SafetyGate {
 public:
  SafetyGate(RobotPlatform& platform, Ptu& ptu, double watchdog_timeout = 0.5);
  ~SafetyGate();

  RobotPlatform& platform();  // the guarded interfaces the agents use
  Ptu& ptu();

  core::Status engage(const std::string& why);
  void release();
  bool engaged() const;
  std::string reason() const;  // why engaged, or why the watchdog tripped; empty if neither

  // The watchdog: `loop` reported at `now` (s). check() stops the platform when any watched
  // loop is older than the timeout; it returns the stalled loop's name ("" = all well).
  void report(const std::string& loop, double now);
  std::string check(double now);
  bool tripped() const;
  double watchdogTimeout() const { return timeout_.load(); }
  void setWatchdogTimeout(double s) { timeout_ = s; }

  class GuardedPlatform;
  class GuardedPtu;

 private:
  RobotPlatform& platform_;
  Ptu& ptu_;
  std::atomic<double> timeout_;
  mutable std::mutex mu_;
  bool engaged_ = false;
  std::string reason_;
  std::string tripped_;
  std::map<std::string, double> last_report_;
  std::unique_ptr<GuardedPlatform> guarded_platform_;
  std::unique_ptr<GuardedPtu> guarded_ptu_;
};

}  // namespace heed::robot
