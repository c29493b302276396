#pragma once
// Runs an experiment through the robot's own code: the scenario's simulated devices under a
// RobotServer (no network) — the agents, behaviours and skills heed-robot runs — with one
// skill started at t = 0, each processed frame handed to a scoring callback with its ground
// truth. There is no evaluator-only copy of a skill.
// Threading: like simulateRun, one call per thread; calls on different threads share nothing.
#include <functional>
#include <map>
#include <string>

#include "app/eval/experiments/eval_common.h"

namespace heed::app::eval {

core::Result<RunOutcome> skillRun(const std::string& path, const robot::sim::ScenarioParams& params,
                                  const RunSettings& settings, const std::string& skill,
                                  const std::map<std::string, std::string>& arguments,
                                  const std::function<bool(const FrameContext&)>& after,
                                  double quick_seconds = 2.0);

}  // namespace heed::app::eval
