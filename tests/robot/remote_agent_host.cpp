// The second process of robot.tst_remote_agent: a Fixate Point behaviour on a simulated PTU
// of its own, hosted for a robot elsewhere over the agent link. Prints "agents ENDPOINT",
// then runs the world and its agents in real time; every 50 ms it reports the PTU and the
// odometry to the robot's "events" service. Runs until killed (at most 120 s).
#include <chrono>
#include <iostream>
#include <thread>

#include "robot/agents/agent_runner.h"
#include "robot/agents/remote_agent.h"
#include "robot/behaviours/fixate_point.h"
#include "robot/sim/sim_devices.h"
#include "robot/sim/sim_world.h"

using namespace heed::robot;

namespace {
class Reporter final : public Agent {
 public:
  Reporter(const Ptu& ptu, const RobotPlatform& platform)
      : Agent("Reporter", {}, 20.0), ptu_(ptu), platform_(platform) {}

 private:
  void handle(const AgentMessage&) override {}
  void tick(double now) override {
    AgentMessage m = message(msg::kEvent, now);
    m.texts["type"] = "PtuState";
    if (auto s = ptu_.state(); s.ok())
      m.numbers = {{"pan", s->angles.pan}, {"tilt", s->angles.tilt}};
    if (auto o = platform_.odometry(); o.ok()) {
      m.numbers["x"] = o->pose.x;
      m.numbers["y"] = o->pose.y;
      m.numbers["theta"] = o->pose.theta;
    }
    sendTo("events", std::move(m));
  }
  const Ptu& ptu_;
  const RobotPlatform& platform_;
};
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: robot_remote_agent_host SCENARIO.scn\n";
    return 2;
  }
  auto world = sim::SimWorld::load(argv[1]);
  if (!world) {
    std::cerr << world.message() << "\n";
    return 1;
  }
  sim::SimPtu ptu(*world);
  sim::SimRobotPlatform platform(*world);
  FixatePoint fixate(ptu, platform, FixateGeometry{}, 20.0);
  Reporter reporter(ptu, platform);
  Facilitator here;
  auto host = RemoteAgentHost::bind("tcp://127.0.0.1:0", here);
  if (!host) {
    std::cerr << host.message() << "\n";
    return 1;
  }
  auto events = (*host)->uplink("events");
  SteppedRunner runner;
  for (Agent* a : {static_cast<Agent*>(&fixate), events.get(), static_cast<Agent*>(&reporter)}) {
    (void)here.registerAgent(*a);
    runner.add(*a);
  }
  std::cout << "agents " << (*host)->endpoint() << std::endl;
  for (int i = 0; i < 12000; ++i) {  // 10 ms steps
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    (*world)->step(0.01);
    runner.step((*world)->time());
  }
  return 0;
}
