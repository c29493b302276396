#pragma once
// RobotServer: the robot side of heed (multi-agent paper §2–5). It builds the agent society on
// a set of devices — PDetector & Tracker, the five behaviours, the four skills, a monitor that
// forwards events — registers it with a Facilitator, guards the hardware with a SafetyGate,
// and serves consoles: telemetry on a PUB socket and commands on a ROUTER socket (both
// optional: heed-eval runs it without a network).
// Two ways to run the same agents: step(now) from the caller's loop (the simulator, with
// the world stepped by the caller; deterministic), or start()/stop() with each agent on its
// own thread on the wall clock (real devices, replay).
// Threading: handle() and the accessors from any thread; step() from one thread.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/pipeline/perception_options.h"
#include "net/command.h"
#include "net/transport/security.h"
#include "robot/server/robot_devices.h"
#include "robot/server/telemetry_streams.h"

namespace heed::robot {

class Facilitator;
class SafetyGate;
class Skill;
class ParameterRegistry;

struct RobotServerOptions {
  bool network = true;  // false: no sockets at all (in-process use)
  std::string telemetry_endpoint = "tcp://127.0.0.1:0";
  std::string command_endpoint = "tcp://127.0.0.1:0";
  net::ServerSecurity security;        // CURVE keys; plaintext only on loopback
  core::PerceptionOptions perception;  // the mount comes from the devices
  std::string align_fll;               // Align Robot To PTU rule base (file)
  double control_rate = 15;            // Hz, behaviours and skills
  double watchdog_timeout = 0.5;       // s
  StreamRates rates;
  std::string record_path;  // record from the start (empty = not)
  core::Status validate() const;
};

class RobotServer {
 public:
  static core::Result<std::unique_ptr<RobotServer>> create(RobotDevices devices,
                                                           RobotServerOptions options);
  ~RobotServer();
  RobotServer(const RobotServer&) = delete;
  RobotServer& operator=(const RobotServer&) = delete;

  std::string telemetryEndpoint() const;
  std::string commandEndpoint() const;
  const RobotDevices& devices() const;

  // Stepped: every agent due at `now` (s, the devices' clock), then the state stream and the
  // watchdog. The caller advances a simulated world itself.
  void step(double now);
  // Threaded: agents on their own threads; a supervisor publishes state and runs the
  // watchdog. `clock` gives the devices' time in seconds.
  void start(std::function<double()> clock);
  void stop();

  // A command as the command socket delivers it (also usable in-process).
  net::Reply handle(const net::Command& command);

  // Observers, called on the perception agent's thread (before the result goes out).
  void onPerception(std::function<void(const core::SensorFrame&, const core::PerceptionResult&)> f);
  void onEvent(std::function<void(const net::EventMessage&)> f);

  Skill* skill(const std::string& name);  // nullptr if unknown
  std::string activeSkill() const;
  net::RobotState robotState(double now) const;
  SafetyGate& safety();
  Facilitator& facilitator();
  ParameterRegistry& parameters();
  TelemetryStreams& streams();
  // Problems that leave the robot running with less: "perception: <last error>", …
  std::vector<std::string> degraded() const;

 private:
  RobotServer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heed::robot
