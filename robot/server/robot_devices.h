#pragma once
// What a robot server runs on: a platform, a PTU and a camera (as a frame source), with the
// camera's mount and intrinsics, and — in the simulator — the world the caller steps.
// Made by simDevices() here and by the replay / real-device factories in robot/devices/.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "core/common/result.h"
#include "core/geometry/camera_model.h"
#include "core/geometry/frames.h"
#include "robot/behaviours/pdetector_tracker.h"
#include "robot/hw/ptu.h"
#include "robot/hw/robot_platform.h"
#include "robot/sim/scenario.h"

namespace heed::robot {

namespace sim {
class SimWorld;
}

struct RobotDevices {
  std::shared_ptr<RobotPlatform> platform;
  std::shared_ptr<Ptu> ptu;
  FrameSource camera;  // the next frame, stamped, with PTU angles and pose filled in
  core::CameraMount mount;
  core::PinholeIntrinsics intrinsics;               // of the reference (left / colour) image
  double camera_rate = 15;                          // Hz
  bool read_only = false;                           // a replay: the platform and PTU refuse motion
  std::string description;                          // "simulator: interest.scn", "replay: run.mcap"
  std::shared_ptr<sim::SimWorld> world;             // simulator only
  std::shared_ptr<void> keep_alive;                 // whatever the camera source needs to live
  std::function<bool()> ended;                      // the input has run out (a replay without loop)
  std::map<std::string, std::string> run_metadata;  // written to recordings as "heed.run"
};

// A scenario argument → file: an existing path, or NAME → <resources>/scenarios/NAME.scn.
// The message of a miss lists the shipped scenarios.
core::Result<std::string> resolveScenario(const std::string& arg, const std::string& resources_dir);

// The simulator's devices on a loaded scenario (seed 0 = the scenario's own); the people
// enter `people_delay` later than the scenario says (sim::delayPeople).
core::Result<RobotDevices> simDevices(const std::string& scenario_path,
                                      const sim::ScenarioParams& params = {}, uint64_t seed = 0,
                                      sim::PeopleDelay people_delay = {});

}  // namespace heed::robot
