#include "app/bench/sim_server.h"

#include "app/common/resource_dir.h"

namespace heed::app::bench {

core::Result<SimServer> startSimServer(const std::string& scenario_path) {
  auto dev = robot::simDevices(scenario_path);
  if (!dev) return dev.error();
  SimServer s;
  s.world = dev->world;
  robot::RobotServerOptions so;
  so.align_fll = app::resourcePath("fuzzy/align_robot_to_ptu.fll");
  so.perception.interest_file = app::interestFile();
  so.security.curve = false;  // loopback, as heed-robot's default
  so.security.allow_plaintext_on_loopback = true;
  auto server = robot::RobotServer::create(std::move(*dev), so);
  if (!server) return server.error();
  s.server = std::move(*server);
  return s;
}

}  // namespace heed::app::bench
