#pragma once
// The robot of demo mode: a RobotServer inside the console process, on the simulator (a
// shipped scenario, real time) or on a recording (looped), listening on loopback ports of
// its own. The console connects to it exactly as to a real robot.
// Threading: create and destroy on one thread; the robot runs on a thread of its own.
#include <QString>

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "app/console/console_bridge.h"
#include "core/common/result.h"

namespace heed::robot {
class RobotServer;
}

namespace heed::app::console {

class DemoRobot {
 public:
  // source: a scenario name / .scn file, or an .mcap recording.
  static core::Result<std::unique_ptr<DemoRobot>> start(const std::string& source,
                                                        const std::string& resources_dir);
  ~DemoRobot();
  RobotEndpoints endpoints() const;
  QString description() const;
  std::string error() const;  // what ended the robot's loop early, if anything

 private:
  DemoRobot() = default;
  std::unique_ptr<robot::RobotServer> server_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::string error_;
};

}  // namespace heed::app::console
