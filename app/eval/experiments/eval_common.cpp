#include "app/eval/experiments/eval_common.h"

#include "app/common/resource_dir.h"
#include "robot/server/robot_devices.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

#include "app/common/cli.h"
#include "core/common/cpu_clock.h"
#include "core/pipeline/perception_pipeline.h"
#include "net/record/session_recorder.h"

namespace heed::app::eval {

namespace fs = std::filesystem;

using core::makeError;
using robot::sim::ScenarioParams;

void addSharedRunOptions(CLI::App& cmd, RunSettings& settings, bool& json) {
  cmd.add_flag("--json", json, "print one JSON object with every table instead of text");
  cmd.add_flag("--quick", settings.quick, "smoke test: a few simulated seconds per run, few runs");
  cmd.add_flag("--verbose", settings.verbose, "progress on stderr");
  cmd.add_option("--jobs", settings.jobs, "independent runs in N threads")
      ->check(CLI::Range(1, 64));
  cmd.add_option("--seed", settings.seed, "seed of every run (default: each scenario's own)")
      ->check(CLI::Range(uint64_t{1}, std::numeric_limits<uint64_t>::max()))
      ->default_str("");
  cmd.add_option("--seconds", settings.seconds, "cap on the simulated seconds of each run")
      ->check(positive())
      ->default_str("");
  cmd.add_option(
         "--set",
         [&settings](const CLI::results_t& values) {
           for (const auto& v : values) {
             const auto eq = v.find('=');
             settings.set[v.substr(0, eq)] = v.substr(eq + 1);
           }
           return true;
         },
         "fix a scenario parameter (e.g. --set d=2.5); it is no longer swept")
      ->type_name("NAME=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(nameEqualsValue());
}

core::Result<std::vector<std::pair<std::string, robot::sim::Scenario>>> loadScenarios(
    const std::vector<std::string>& names, const robot::sim::ScenarioParams& set) {
  std::vector<std::pair<std::string, robot::sim::Scenario>> loaded;
  for (const auto& n : names) {
    auto path = resolveScenario(n);
    if (!path) return path.error();
    auto sc = robot::sim::loadScenario(*path, set);
    if (!sc) return sc.error();
    loaded.emplace_back(*path, std::move(*sc));
  }
  return loaded;
}

core::Result<std::string> resolveScenario(const std::string& arg) {
  return robot::resolveScenario(arg, resourcesDir());
}

std::vector<ScenarioParams> plannedRuns(const robot::sim::Scenario& scenario,
                                        const RunSettings& settings) {
  std::vector<ScenarioParams> out{settings.set};
  bool first = true;
  for (const auto& sweep : scenario.sweeps) {
    if (settings.set.count(sweep.param) || sweep.values.empty()) continue;
    std::vector<std::string> values = sweep.values;
    if (settings.quick) {
      if (first && values.size() > 1)
        values = {values.front(), values.back()};
      else
        values = {values.front()};
    }
    first = false;
    std::vector<ScenarioParams> next;
    for (const auto& base : out)
      for (const auto& v : values) {
        ScenarioParams p = base;
        p[sweep.param] = v;
        next.push_back(std::move(p));
      }
    out = std::move(next);
  }
  return out;
}

core::PerceptionOptions perceptionOptionsFor(const robot::sim::Scenario& scenario,
                                             const RunSettings& settings) {
  core::PerceptionOptions o;
  o.interest_file = interestFile(settings.interest);
  o.mount = scenario.camera.mount;
  const core::StereoCalibration calib = robot::sim::SimWorld::stereoCalibration(scenario.camera);
  // Disparity search wide enough for someone 0.6 m from the camera.
  const double d_max = calib.left.fx * calib.baseline / 0.6;
  const int needed = static_cast<int>(std::ceil(d_max / 16.0)) * 16;
  o.stereo.num_disparities = std::max(o.stereo.num_disparities, std::min(needed, 256));
  // Table II scores the face detector on every frame, so the cascade must run on every frame
  // (a confirmed person is otherwise re-checked only every face_schedule.recheck_interval).
  if (scenario.experiment == "table2") o.face_schedule.recheck_interval = 0;
  auto& lk = o.candidates.likelihood;
  if (settings.mu_o > 0) lk.mu_o = settings.mu_o;
  if (settings.sigma_o > 0) lk.sigma_o = settings.sigma_o;
  if (settings.theta_min > 0) o.candidates.theta_min = settings.theta_min;
  core::parseCandidateSource(settings.detector, o.detector);  // CLI-checked; else likelihood
  return o;
}

core::Result<RunOutcome> simulateRun(const std::string& path, const ScenarioParams& params,
                                     const RunSettings& settings, const RunHooks& hooks, int stride,
                                     double quick_seconds, net::SessionRecorder* recorder,
                                     const core::PerceptionOptions* options) {
  auto loaded = robot::sim::loadScenario(path, params, settings.seed);
  if (!loaded) return loaded.error();
  const core::PerceptionOptions opts = options ? *options : perceptionOptionsFor(*loaded, settings);
  const double dt = std::max(1, stride) / loaded->camera.rate;
  // Background source: its registration frames see the empty room.
  const double registration = opts.detector == core::CandidateSource::Background
                                  ? (opts.background.registration_frames + 1) * dt
                                  : 0.0;
  if (registration > 0) robot::sim::delayPeople(*loaded, registration);
  auto world_r = robot::sim::SimWorld::create(*loaded, settings.seed);
  if (!world_r) return world_r.error();
  robot::sim::SimWorld& world = **world_r;
  const auto& sc = world.scenario();
  auto pipe_r = core::PerceptionPipeline::create(opts);
  if (!pipe_r) return makeError("perception: " + pipe_r.message());
  core::PerceptionPipeline& pipeline = *pipe_r;

  double end = sc.duration;
  if (settings.seconds > 0) end = std::min(end, settings.seconds + registration);
  if (settings.quick) end = std::min(end, quick_seconds + registration);

  if (!recorder && settings.recorder && settings.record_taken &&
      !settings.record_taken->exchange(true))
    recorder = settings.recorder.get();

  RunOutcome out;
  core::PerceptionResult result;
  long index = 0;
  while (world.time() < end - 1e-9) {
    if (hooks.before) hooks.before(world, world.truth());
    auto rendered = world.render();
    if (!rendered)
      return makeError("render at t = " + formatNumber(world.time(), 2) +
                       " s: " + rendered.message());
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = core::threadCpuMs();
    if (auto st = pipeline.process(rendered->frame, result); !st)
      return makeError("perception at t = " + formatNumber(world.time(), 2) +
                       " s: " + st.message());
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const double cpu_ms = core::threadCpuMs() - cpu0;
    if (recorder) {
      // An offline run may wait for the recorder rather than drop frames.
      for (int i = 0; i < 2000 && !recorder->writeSensorFrame(rendered->frame); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      for (int i = 0; i < 2000 && !recorder->writePerception(result); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ++out.frames;
    bool go_on = true;
    if (hooks.after) {
      FrameContext ctx{rendered->truth, rendered->frame, result, world, index, ms, cpu_ms};
      go_on = hooks.after(ctx);
    }
    ++index;
    if (!go_on) break;
    world.step(dt);
  }
  out.sim_seconds = world.time();
  return out;
}

core::PtuAngles fixateAngles(const robot::sim::Scenario& scenario,
                             const robot::sim::PersonTruth& p) {
  const auto& m = scenario.camera.mount;
  const Eigen::Vector2d rel = p.pos_base - Eigen::Vector2d(m.forward_offset, m.lateral_offset);
  const double d = std::max(0.3, rel.norm());
  core::PtuAngles a;
  a.pan = std::atan2(rel.y(), rel.x());
  const double cam_z = m.height + m.camera_up;
  const core::PinholeIntrinsics k = robot::sim::SimWorld::stereoCalibration(scenario.camera).left;
  const double half_v = std::atan(0.5 * k.height / k.fy);
  const double top = std::atan2(p.height - cam_z, d), bottom = std::atan2(0.5 - cam_z, d);
  const double head = std::atan2(p.height + 0.15 - cam_z, d) - half_v;
  a.tilt = std::max(0.5 * (top + bottom), head);
  const core::PtuLimits lim;
  a.pan = std::clamp(a.pan, lim.pan_min, lim.pan_max);
  a.tilt = std::clamp(a.tilt, lim.tilt_min + 1e-3, lim.tilt_max - 1e-3);
  return a;
}

int nearestWithin(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& pts, double gate) {
  int best = -1;
  double best_d = gate;
  for (size_t i = 0; i < pts.size(); ++i) {
    const double d = (pts[i] - p).norm();
    if (d <= best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::vector<std::string> runParallel(int jobs, const std::vector<std::function<void()>>& tasks) {
  std::vector<std::string> errors(tasks.size());
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < tasks.size(); i = next++) {
      try {
        tasks[i]();
      } catch (const std::exception& e) {
        errors[i] = e.what();
      } catch (...) {
        errors[i] = "unknown exception";
      }
    }
  };
  const int n = std::clamp(jobs, 1, std::max(1, static_cast<int>(tasks.size())));
  std::vector<std::thread> threads;
  for (int i = 1; i < n; ++i) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  return errors;
}

double paramNumber(const ScenarioParams& p, const std::string& key) {
  auto it = p.find(key);
  if (it == p.end()) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  return end == it->second.c_str() ? std::nan("") : v;
}

std::string paramText(const ScenarioParams& p, const std::string& key) {
  auto it = p.find(key);
  return it == p.end() ? std::string() : it->second;
}

}  // namespace heed::app::eval
