#pragma once
// A shipped simulator scenario and a perception pipeline set up for its camera, for the
// pipeline tests on rendered frames. Failures end the test executable with the reason.
#include <QtGlobal>

#include <map>
#include <memory>
#include <string>

#include "core/pipeline/perception_pipeline.h"
#include "robot/sim/sim_world.h"
#include "support/resources.h"

namespace heed::test {

// resources/scenarios/<name>.scn with the given parameters and seed.
inline std::shared_ptr<robot::sim::SimWorld> loadScenario(
    const std::string& name, const std::map<std::string, std::string>& params, uint64_t seed) {
  auto world = robot::sim::SimWorld::load(
      std::string(HEED_SOURCE_DIR) + "/resources/scenarios/" + name + ".scn", params, seed);
  if (!world) qFatal("%s", world.message().c_str());
  return *world;
}

// Default options with the scenario camera's mount.
inline core::PerceptionOptions optionsFor(const robot::sim::SimWorld& world) {
  core::PerceptionOptions o;
  o.interest_file = resourcePath("fuzzy/interest.fll");
  o.mount = world.scenario().camera.mount;
  return o;
}

inline core::PerceptionPipeline makePipeline(const core::PerceptionOptions& o) {
  auto pipe = core::PerceptionPipeline::create(o);
  if (!pipe) qFatal("%s", pipe.message().c_str());
  return std::move(*pipe);
}

}  // namespace heed::test
