#include "app/eval/experiments/skill_runs.h"

#include <chrono>
#include <thread>

#include "app/common/resource_dir.h"
#include "net/record/session_recorder.h"
#include "robot/server/robot_server.h"

namespace heed::app::eval {

namespace {

// An offline run may wait for the recorder rather than drop frames.
void record(net::SessionRecorder* rec, const core::SensorFrame& f,
            const core::PerceptionResult& r) {
  if (!rec) return;
  for (int i = 0; i < 2000 && !rec->writeSensorFrame(f); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  for (int i = 0; i < 2000 && !rec->writePerception(r); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

}  // namespace

std::map<std::string, std::string> lookArguments(const RunSettings& settings, double near) {
  return {{"near", std::to_string(near)},
          {"amplitude_deg", std::to_string(settings.sweep_amplitude_deg)},
          {"speed_deg_s", std::to_string(settings.sweep_speed_deg_s)},
          {"tilt_deg", std::to_string(settings.sweep_tilt_deg)},
          {"attend", settings.sweep_mode == "attend" ? "1" : "0"}};
}

std::vector<net::CommandBody> startSkill(const std::string& skill,
                                         std::map<std::string, std::string> arguments) {
  return {net::StartSkill{skill, std::move(arguments)}};
}

core::Result<RunOutcome> skillRun(const std::string& path, const robot::sim::ScenarioParams& params,
                                  const RunSettings& settings, const SkillScript& script) {
  auto dev = robot::simDevices(path, params, settings.seed);
  if (!dev) return dev.error();
  std::shared_ptr<robot::sim::SimWorld> world = dev->world;
  const auto& sc = world->scenario();
  robot::RobotServerOptions o;
  o.network = false;
  o.perception = perceptionOptionsFor(sc, settings);
  o.align_fll = resourcesDir() + "/fuzzy/align_robot_to_ptu.fll";
  auto server = robot::RobotServer::create(std::move(*dev), o);
  if (!server) return server.error();

  double end = sc.duration;
  if (settings.seconds > 0) end = std::min(end, settings.seconds);
  if (settings.quick) end = std::min(end, script.quick_seconds);
  net::SessionRecorder* recorder = nullptr;
  if (settings.recorder && settings.record_taken && !settings.record_taken->exchange(true))
    recorder = settings.recorder.get();

  RunOutcome out;
  bool go_on = true;
  std::string error;
  (*server)->onPerception([&](const core::SensorFrame& f, const core::PerceptionResult& r) {
    record(recorder, f, r);
    auto truth = world->frameTruth(f.stamp);
    if (!truth) {
      error = "no ground truth for the frame at " + std::to_string(f.stamp) + " s";
      go_on = false;
      return;
    }
    FrameContext ctx{*truth, f, r, *world, out.frames++, r.timings.total, r.timings.cpu.total};
    if (script.after && !script.after(ctx)) go_on = false;
  });
  std::vector<net::EventMessage> events;  // raised during one step, answered after it
  (*server)->onEvent([&](const net::EventMessage& e) { events.push_back(e); });
  std::uint64_t id = 0;
  auto send = [&](const net::CommandBody& body) -> core::Status {
    const net::Reply r = (*server)->handle({++id, "heed-eval", body});
    if (!r.ok()) return core::makeError(net::describe(body) + ": " + r.message);
    return {};
  };
  if (auto s = send(net::StartSkill{script.skill, script.arguments}); !s) return s.error();
  const double dt = 1.0 / sc.camera.rate;
  while (go_on && world->time() < end - 1e-9) {
    (*server)->step(world->time());
    std::vector<net::EventMessage> raised;
    raised.swap(events);
    for (const auto& e : raised) {
      if (!script.on_event) break;
      for (const auto& body : script.on_event(e))
        if (auto s = send(body); !s) return s.error();
    }
    if (!go_on) break;
    world->step(dt);
  }
  for (const auto& d : (*server)->degraded())
    if (d.rfind("perception:", 0) == 0) return core::makeError(d);
  if (!error.empty()) return core::makeError(error);
  out.sim_seconds = world->time();
  return out;
}

}  // namespace heed::app::eval
