#include "robot/server/robot_runtime.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "robot/sim/sim_world.h"

namespace heed::robot {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
bool stopped(const RunLoopOptions& o) { return o.stop && o.stop->load(); }
}  // namespace

core::Result<RunLoopSummary> runSimulation(RobotServer& server, const RunLoopOptions& o) {
  sim::SimWorld* world = server.devices().world.get();
  if (!world) return core::makeError("runSimulation: the server does not run on the simulator");
  const double rate = std::max(server.devices().camera_rate, 1.0);
  const double dt = 1.0 / rate;
  RunLoopSummary s;
  const auto t0 = Clock::now();
  const double start = world->time();
  while (!stopped(o) && !(o.duration > 0 && world->time() - start >= o.duration - 1e-9)) {
    server.step(world->time());
    world->step(dt);
    ++s.steps;
    if (!o.fast) {
      // Real time: wait until the wall clock catches up with the simulated one.
      const double ahead = (world->time() - start) - since(t0);
      if (ahead > 0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    }
  }
  s.device_seconds = world->time() - start;
  s.wall_seconds = since(t0);
  return s;
}

core::Result<RunLoopSummary> runThreaded(RobotServer& server, const RunLoopOptions& o) {
  const auto t0 = Clock::now();
  server.start([t0] { return since(t0); });
  RunLoopSummary s;
  const auto& ended = server.devices().ended;
  while (!stopped(o) && !(o.duration > 0 && since(t0) >= o.duration) && !(ended && ended())) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ++s.steps;
  }
  server.stop();
  s.device_seconds = s.wall_seconds = since(t0);
  return s;
}

}  // namespace heed::robot
