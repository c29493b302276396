#include "robot/server/robot_devices.h"

#include <filesystem>

#include "robot/sim/sim_devices.h"
#include "robot/sim/sim_world.h"

namespace heed::robot {

namespace fs = std::filesystem;

core::Result<std::string> resolveScenario(const std::string& arg,
                                          const std::string& resources_dir) {
  std::error_code ec;
  if (fs::is_regular_file(arg, ec)) return arg;
  const fs::path dir = fs::path(resources_dir) / "scenarios";
  for (const std::string& name : {arg, arg + ".scn"}) {
    const fs::path p = dir / name;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  std::string known;
  if (fs::is_directory(dir, ec))
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".scn")
        known += (known.empty() ? "" : ", ") + e.path().stem().string();
  return core::makeError("scenario '" + arg + "' is neither a file nor one of the shipped " +
                         "scenarios (" + (known.empty() ? "none found in " + dir.string() : known) +
                         ")");
}

core::Result<RobotDevices> simDevices(const std::string& scenario_path,
                                      const sim::ScenarioParams& params, uint64_t seed,
                                      sim::PeopleDelay people_delay) {
  auto world = sim::SimWorld::load(scenario_path, params, seed, people_delay);
  if (!world) return world.error();
  std::shared_ptr<sim::SimWorld> w = *world;
  const sim::CameraSpec& spec = w->scenario().camera;
  RobotDevices d;
  d.world = w;
  d.platform = std::make_shared<sim::SimRobotPlatform>(w);
  d.ptu = std::make_shared<sim::SimPtu>(w);
  d.mount = spec.mount;
  d.camera_rate = spec.rate;
  d.description = "simulator: " + w->scenario().name;
  d.run_metadata = {{"scenario", w->scenario().name}, {"seed", std::to_string(w->seed())}};
  for (const auto& [k, v] : params) d.run_metadata["param." + k] = v;
  if (const double delay = people_delay.in(w->scenario()); delay > 0)
    d.run_metadata["people_delay"] = std::to_string(delay);
  if (spec.rgbd) {
    auto cam = std::make_shared<sim::SimRgbdCamera>(w);
    d.intrinsics = cam->calibration().intrinsics;
    d.camera = [cam] { return cam->grab(); };
    d.keep_alive = cam;
  } else {
    auto cam = std::make_shared<sim::SimStereoCamera>(w);
    d.intrinsics = cam->calibration().left;
    d.camera = [cam] { return cam->grab(); };
    d.keep_alive = cam;
  }
  return d;
}

}  // namespace heed::robot
