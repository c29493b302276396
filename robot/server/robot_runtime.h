#pragma once
// The loops that keep a RobotServer going until a stop flag, a duration or the end of its
// input: the simulator stepped on simulated time (paced to real time unless fast), and the
// threaded loop for replayed or real devices on the wall clock.
// Threading: runs on the calling thread; `stop` may be set from any thread or a signal handler.
#include <atomic>

#include "core/common/result.h"
#include "robot/server/robot_server.h"

namespace heed::robot {

struct RunLoopOptions {
  bool fast = false;    // simulator: no real-time pacing
  double duration = 0;  // s of device time; 0 = until stopped
  const std::atomic<bool>* stop = nullptr;
};

struct RunLoopSummary {
  double device_seconds = 0;
  double wall_seconds = 0;
  long steps = 0;
};

core::Result<RunLoopSummary> runSimulation(RobotServer& server, const RunLoopOptions& options);
core::Result<RunLoopSummary> runThreaded(RobotServer& server, const RunLoopOptions& options);

}  // namespace heed::robot
