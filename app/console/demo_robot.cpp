#include "app/console/demo_robot.h"

#include "app/common/resource_dir.h"

#include "robot/devices/replay_devices.h"
#include "robot/server/robot_runtime.h"
#include "robot/server/robot_server.h"

namespace heed::app::console {

core::Result<std::unique_ptr<DemoRobot>> DemoRobot::start(const std::string& source,
                                                          const std::string& res) {
  const bool recording = source.size() > 5 && source.substr(source.size() - 5) == ".mcap";
  core::Result<robot::RobotDevices> dev = core::makeError("");
  if (recording) {
    robot::ReplayDeviceOptions o;
    o.loop = true;
    o.resources_dir = res;
    dev = robot::replayDevices(source, o);
  } else {
    auto file = robot::resolveScenario(source, res);
    if (!file) return file.error();
    dev = robot::simDevices(*file);
  }
  if (!dev) return core::makeError("demo: " + dev.message());
  robot::RobotServerOptions o;
  o.security.curve = false;
  o.security.allow_plaintext_on_loopback = true;
  o.perception.interest_file = app::interestFile("", res);
  o.align_fll = res + "/fuzzy/align_robot_to_ptu.fll";
  const bool sim = dev->world != nullptr;
  auto server = robot::RobotServer::create(std::move(*dev), o);
  if (!server) return core::makeError("demo: " + server.message());
  std::unique_ptr<DemoRobot> d(new DemoRobot());
  d->server_ = std::move(*server);
  d->thread_ = std::thread([p = d.get(), sim] {
    robot::RunLoopOptions lo;
    lo.stop = &p->stop_;
    auto r = sim ? robot::runSimulation(*p->server_, lo) : robot::runThreaded(*p->server_, lo);
    if (!r) p->error_ = r.message();
  });
  return d;
}

DemoRobot::~DemoRobot() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

RobotEndpoints DemoRobot::endpoints() const {
  return {QString::fromStdString(server_->telemetryEndpoint()),
          QString::fromStdString(server_->commandEndpoint())};
}

QString DemoRobot::description() const {
  return QString::fromStdString(server_->devices().description);
}

std::string DemoRobot::error() const { return error_; }

}  // namespace heed::app::console
