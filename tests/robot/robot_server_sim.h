#pragma once
// A RobotServer on a shipped simulator scenario without a network, stepped like heed-robot
// --fast, with the events and the last perception result collected for the assertions.
#include <QtGlobal>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "robot/server/robot_server.h"
#include "robot/sim/sim_world.h"
#include "support/resources.h"

namespace heed::test {

struct SimServer {
  std::unique_ptr<robot::RobotServer> server;
  std::shared_ptr<robot::sim::SimWorld> world;
  std::vector<net::EventMessage> events;
  core::PerceptionResult last;
  std::vector<robot::sim::WorldTruth> truths;  // at each processed frame
  long face_checks = 0;                        // cascade runs, summed over the frames

  // Steps the world and the server by one camera period until `until` returns true or
  // `seconds` of simulated time have passed; returns whether `until` became true.
  template <class F>
  bool runUntil(double seconds, F until) {
    const double end = world->time() + seconds;
    const double dt = 1.0 / server->devices().camera_rate;
    while (world->time() < end - 1e-9) {
      server->step(world->time());
      world->step(dt);
      if (until()) return true;
    }
    return until();
  }
  void run(double seconds) {
    runUntil(seconds, [] { return false; });
  }
  net::Reply command(net::CommandBody body) { return server->handle({1, "test", std::move(body)}); }
  bool sawEvent(const std::string& type) const {
    for (const auto& e : events)
      if (e.type == type) return true;
    return false;
  }
};

inline robot::RobotServerOptions simServerOptions() {
  robot::RobotServerOptions o;
  o.network = false;
  o.align_fll = std::string(HEED_SOURCE_DIR) + "/resources/fuzzy/align_robot_to_ptu.fll";
  o.perception.interest_file = interestFll();
  return o;
}

inline std::unique_ptr<SimServer> simServer(
    const std::string& scenario, const std::map<std::string, std::string>& params = {},
    uint64_t seed = 0, robot::RobotServerOptions options = simServerOptions()) {
  auto dev = robot::simDevices(
      std::string(HEED_SOURCE_DIR) + "/resources/scenarios/" + scenario + ".scn", params, seed);
  if (!dev) qFatal("%s", dev.message().c_str());
  auto s = std::make_unique<SimServer>();
  s->world = dev->world;
  auto server = robot::RobotServer::create(std::move(*dev), std::move(options));
  if (!server) qFatal("%s", server.message().c_str());
  s->server = std::move(*server);
  SimServer* self = s.get();
  s->server->onEvent([self](const net::EventMessage& e) { self->events.push_back(e); });
  s->server->onPerception([self](const core::SensorFrame&, const core::PerceptionResult& r) {
    self->last = r;
    self->face_checks += r.face_checks;
    self->truths.push_back(self->world->truth());
  });
  return s;
}

}  // namespace heed::test
