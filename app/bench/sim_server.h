#pragma once
// The robot server the robot benchmarks drive: a scenario's simulated devices, the shipped
// align rule base, plaintext telemetry on loopback (as heed-robot's default).
#include <memory>
#include <string>

#include "core/common/result.h"
#include "robot/server/robot_server.h"
#include "robot/sim/sim_world.h"

namespace heed::app::bench {

struct SimServer {
  std::shared_ptr<robot::sim::SimWorld> world;
  std::unique_ptr<robot::RobotServer> server;
};

core::Result<SimServer> startSimServer(const std::string& scenario_path);

}  // namespace heed::app::bench
