#pragma once
// Runs an experiment through the robot's own code: the scenario's simulated devices under a
// RobotServer (no network) — the agents, behaviours and skills heed-robot runs — with one
// skill started at t = 0, each processed frame handed to a scoring callback with its ground
// truth, and each robot event (skills, tracker) handed to the script, which may answer with
// commands as an operator or a console would (start Face Person once Look For Person has
// found someone). There is no evaluator-only copy of a skill.
// Threading: like simulateRun, one call per thread; calls on different threads share nothing.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "app/eval/experiments/eval_common.h"
#include "net/command.h"
#include "net/telemetry_messages.h"

namespace heed::app::eval {

struct SkillScript {
  std::string skill;  // started at t = 0
  std::map<std::string, std::string> arguments;
  // Each processed frame with its truth; false ends the run.
  std::function<bool(const FrameContext&)> after;
  // Each event, after the control step that raised it; the commands are sent in order (a
  // refused one ends the run with its reason).
  std::function<std::vector<net::CommandBody>(const net::EventMessage&)> on_event;
  double quick_seconds = 2.0;  // run length under --quick
};

core::Result<RunOutcome> skillRun(const std::string& path, const robot::sim::ScenarioParams& params,
                                  const RunSettings& settings, const SkillScript& script);

// Look For Person's arguments for the sweep the settings describe, taking people nearer
// than `near` (m).
std::map<std::string, std::string> lookArguments(const RunSettings& settings, double near);

// The commands that start a skill with arguments (for SkillScript::on_event).
std::vector<net::CommandBody> startSkill(const std::string& skill,
                                         std::map<std::string, std::string> arguments);

}  // namespace heed::app::eval
