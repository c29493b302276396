// heed-bench soak: the robot server for N minutes of real time on the simulator — perception,
// behaviours, telemetry to a real console subscriber over tcp, and a recording rotated every
// minute (each finished file deleted) — sampling the process's resident memory, the loop's
// period and CPU time per cycle, and every drop (telemetry sequence gaps at the console,
// values the recorder refused, late cycles). Goals: no growth after warm-up (≤ 1 MiB) of the
// heap in use after each rotation (the leak measure) and of the RSS (which a backlog on a
// loaded machine also raises), no drift of the loop's CPU time per cycle, nothing dropped.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <thread>

#include <unistd.h>

#include "app/bench/sim_server.h"
#include "app/common/cli.h"
#include "app/common/command_registry.h"
#include "app/common/goals.h"
#include "app/common/host_info.h"
#include "app/common/json_output.h"
#include "app/common/report_table.h"
#include "app/common/resource_dir.h"
#include "app/common/statistics.h"
#include "app/common/stopwatch.h"
#include "net/codec/telemetry_codec.h"
#include "net/protocol.h"
#include "net/transport/telemetry_subscriber.h"
#include "robot/server/robot_server.h"
#include "robot/sim/sim_world.h"

namespace heed::app::bench {
namespace {

namespace fs = std::filesystem;
using app::formatNumber;
using app::Json;
using Clock = std::chrono::steady_clock;

struct SoakOptions {
  double minutes = 1;
  std::string scenario = "crowd";
  std::string skill;  // none: perception, telemetry and recording only
  std::string record_dir;
  double rotate_s = 60;  // a new recording every rotate_s seconds
  bool json = false;
};

// One sampling window of the run.
struct SoakWindow {
  double end_s = 0;          // wall seconds since the start
  double rss_mib = 0;        // at the window's end
  double heap_mib = 0;       // allocator bytes in use at the window's end
  double period_median = 0;  // ms
  double cpu_median = 0;     // ms of the loop thread per cycle
  int cycles = 0, late = 0;  // late: a cycle that started more than 1.5 periods after the last
  std::uint64_t gaps = 0;    // telemetry sequence gaps at the console, cumulative
  std::uint64_t recorder_dropped = 0;  // cumulative over all recordings
  std::uint64_t received = 0;          // messages at the console, cumulative
};

// The console: a real subscriber of every topic, counting what it got and the recorder's
// drops the robot reports on heed/stats.
class SoakConsole {
 public:
  core::Status start(const std::string& endpoint) {
    net::TelemetrySubscriberOptions o;
    o.endpoint = endpoint;
    o.security.curve = false;
    o.security.allow_plaintext_on_loopback = true;
    o.on_message = [this](const net::TelemetryMessage& m) {
      ++received_;
      if (m.topic != net::topics::kStats) return;
      if (auto s = net::decodeStats(m.payload)) recorder_dropped_now_ = s->recorder_dropped;
    };
    auto s = net::TelemetrySubscriber::create(std::move(o));
    if (!s) return s.error();
    sub_ = std::move(*s);
    return {};
  }
  std::uint64_t received() const { return received_.load(); }
  std::uint64_t gaps() const {
    std::uint64_t g = 0;
    for (const auto& [topic, t] : sub_->stats().topics) g += t.gaps;
    return g;
  }
  // The recording that just ended adds its drops to the total.
  void recordingRotated() { recorder_dropped_before_ += recorder_dropped_now_.exchange(0); }
  std::uint64_t recorderDropped() const {
    return recorder_dropped_before_ + recorder_dropped_now_.load();
  }

 private:
  std::unique_ptr<net::TelemetrySubscriber> sub_;
  std::atomic<std::uint64_t> received_{0}, recorder_dropped_now_{0};
  std::uint64_t recorder_dropped_before_ = 0;
};

// Starts recording file `index` in `dir`, deletes the one before (closed by the start).
core::Status rotateRecording(robot::RobotServer& server, const fs::path& dir, int index) {
  const fs::path file = dir / ("soak-" + std::to_string(index) + ".mcap");
  const net::Reply r = server.handle(
      {static_cast<std::uint64_t>(1000 + index), "heed-bench", net::StartRecording{file.string()}});
  if (!r.ok()) return core::makeError("StartRecording " + file.string() + ": " + r.message);
  std::error_code ec;
  if (index > 0) fs::remove(dir / ("soak-" + std::to_string(index - 1) + ".mcap"), ec);
  return {};
}

struct SoakRun {
  std::vector<SoakWindow> windows;
  // Allocator bytes in use right after each rotation: the old recording closed, its queue
  // drained, so what a backlog held is back — a leak shows here, load does not.
  std::vector<std::pair<double, double>> heap_after_rotation;  // (wall s, MiB)
  double warmup_s = 0;
  std::uint64_t recordings = 0;
};

core::Status soak(const SoakOptions& o, const std::string& scenario_path, const fs::path& dir,
                  SoakRun& run) {
  auto sim = startSimServer(scenario_path);
  if (!sim) return sim.error();
  std::shared_ptr<robot::sim::SimWorld> world = sim->world;
  auto& server = sim->server;
  SoakConsole console;
  if (auto s = console.start(server->telemetryEndpoint()); !s) return s;
  if (!o.skill.empty()) {
    const net::Reply started = server->handle({1, "heed-bench", net::StartSkill{o.skill, {}}});
    if (!started.ok()) return core::makeError(o.skill + ": " + started.message);
  }
  const double total_s = o.minutes * 60, dt = 1.0 / std::max(1.0, world->scenario().camera.rate);
  const double window_s = std::clamp(total_s / 30, 5.0, 60.0);
  // The warm-up covers the first rotation: while the new recording starts, the old one still
  // holds its buffers, and the allocator's heap keeps that size (measured: +4 to +6 MiB once).
  run.warmup_s = std::max(std::min(60.0, total_s / 4), o.rotate_s + window_s);
  std::vector<double> period, cpu;
  SoakWindow w;
  const auto t0 = Clock::now();
  auto last = t0;
  double next_window = window_s, next_rotation = 0;
  for (double wall = 0; wall < total_s;) {
    if (wall >= next_rotation) {
      if (run.recordings > 0) console.recordingRotated();
      if (auto s = rotateRecording(*server, dir, static_cast<int>(run.recordings++)); !s) return s;
      run.heap_after_rotation.emplace_back(wall, app::heapInUseMb());
      next_rotation += o.rotate_s;
    }
    const auto begin = Clock::now();
    app::CpuStopwatch cw;
    server->step(world->time());
    world->step(dt);
    cpu.push_back(cw.elapsedMs());
    const double p = std::chrono::duration<double, std::milli>(begin - last).count();
    if (last != t0) {
      period.push_back(p);
      w.late += p > 1.5 * dt * 1e3;
    }
    last = begin;
    std::this_thread::sleep_until(t0 + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(world->time())));
    wall = std::chrono::duration<double>(Clock::now() - t0).count();
    if (wall < next_window && wall < total_s) continue;
    w.end_s = wall;
    w.rss_mib = app::currentRssMb();
    w.heap_mib = app::heapInUseMb();
    w.cycles = static_cast<int>(cpu.size());
    w.period_median = app::median(period);
    w.cpu_median = app::median(cpu);
    w.gaps = console.gaps();
    w.recorder_dropped = console.recorderDropped();
    w.received = console.received();
    run.windows.push_back(w);
    w = SoakWindow{};
    period.clear();
    cpu.clear();
    next_window += window_s;
  }
  (void)server->handle({2, "heed-bench", net::StopRecording{}});
  run.heap_after_rotation.emplace_back(std::chrono::duration<double>(Clock::now() - t0).count(),
                                       app::heapInUseMb());
  console.recordingRotated();
  run.windows.back().recorder_dropped = console.recorderDropped();
  for (const auto& d : server->degraded())
    if (d.rfind("perception:", 0) == 0) return core::makeError(d);
  return {};
}

// First window after the warm-up, and the last one.
std::pair<const SoakWindow*, const SoakWindow*> steadyEnds(const SoakRun& r) {
  const SoakWindow* first = &r.windows.back();
  for (const auto& w : r.windows)
    if (w.end_s > r.warmup_s) {
      first = &w;
      break;
    }
  return {first, &r.windows.back()};
}

std::vector<app::Goal> soakGoals(const SoakRun& r) {
  const auto [first, last] = steadyEnds(r);
  // A run too short to have two samples after its warm-up measures no growth (NaN: not met),
  // rather than a growth of 0.
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  const bool steady = first != last;
  // Heap after the first rotation past the warm-up → after the last rotation.
  double heap_growth = kNone;
  const auto& h = r.heap_after_rotation;
  for (std::size_t i = 0; i + 1 < h.size(); ++i)
    if (h[i].first >= r.warmup_s) {
      heap_growth = h.back().second - h[i].second;
      break;
    }
  std::vector<app::Goal> g = {
      {"heap in use after rotation, growth after warm-up", heap_growth, 1.0, "MiB"},
      {"RSS growth after warm-up", steady ? last->rss_mib - first->rss_mib : kNone, 1.0, "MiB"},
      {"loop CPU per cycle, last window / first after warm-up",
       steady ? last->cpu_median / std::max(1e-9, first->cpu_median) : kNone, 1.05, "x"},
      {"telemetry sequence gaps at the console", static_cast<double>(last->gaps), 0, ""},
      {"values the recorder dropped", static_cast<double>(last->recorder_dropped), 0, ""},
  };
  g[2].decimals = 3;
  return g;
}

void printSoak(const SoakOptions& o, const SoakRun& r, const std::vector<app::Goal>& goals) {
  app::ReportTable t({"until s", "RSS MiB", "heap MiB", "cycles", "late", "period median ms",
                      "CPU median ms", "console msgs", "gaps", "recorder dropped"},
                     "Soak: robot server on the simulator, real time, console + rotated recording");
  for (const auto& w : r.windows)
    t.addRow({formatNumber(w.end_s, 0), formatNumber(w.rss_mib, 2), formatNumber(w.heap_mib, 2),
              std::to_string(w.cycles), std::to_string(w.late), formatNumber(w.period_median, 1),
              formatNumber(w.cpu_median, 2), std::to_string(w.received), std::to_string(w.gaps),
              std::to_string(w.recorder_dropped)});
  std::cout << "scenario " << o.scenario << (o.skill.empty() ? "" : ", skill " + o.skill) << ", "
            << formatNumber(o.minutes, 1) << " min, warm-up " << formatNumber(r.warmup_s, 0)
            << " s, " << r.recordings << " recordings (rotated every "
            << formatNumber(o.rotate_s, 0) << " s)\n\n";
  t.print(std::cout);
  std::cout << "\n";
  app::printGoals(std::cout, goals, "Goals (reliability issue)");
}

Json soakJson(const SoakOptions& o, const SoakRun& r, const std::vector<app::Goal>& goals) {
  Json windows = Json::array();
  for (const auto& w : r.windows)
    windows.push_back({{"end_s", w.end_s},
                       {"rss_mib", w.rss_mib},
                       {"heap_mib", w.heap_mib},
                       {"cycles", w.cycles},
                       {"late", w.late},
                       {"period_median_ms", w.period_median},
                       {"cpu_median_ms", w.cpu_median},
                       {"received", w.received},
                       {"gaps", w.gaps},
                       {"recorder_dropped", w.recorder_dropped}});
  Json rotations = Json::array();
  for (const auto& [t, mib] : r.heap_after_rotation)
    rotations.push_back({{"at_s", t}, {"heap_mib", mib}});
  return Json{{"command", "heed-bench soak"},  {"scenario", o.scenario},
              {"minutes", o.minutes},          {"heap_after_rotation", std::move(rotations)},
              {"warmup_s", r.warmup_s},        {"recordings", r.recordings},
              {"windows", std::move(windows)}, {"goals", app::toJson(goals)}};
}

int runSoak(const SoakOptions& o) {
  auto path = robot::resolveScenario(o.scenario, app::resourcesDir());
  if (!path) {
    std::cerr << "heed-bench soak: " << path.message() << "\n";
    return 2;
  }
  std::error_code ec;
  const fs::path dir = o.record_dir.empty() ? fs::temp_directory_path(ec) /
                                                  ("heed-soak-" + std::to_string(::getpid()))
                                            : fs::path(o.record_dir);
  fs::create_directories(dir, ec);
  if (ec) {
    std::cerr << "heed-bench soak: cannot create " << dir.string() << ": " << ec.message() << "\n";
    return 2;
  }
  SoakRun run;
  const core::Status st = soak(o, *path, dir, run);
  if (o.record_dir.empty()) fs::remove_all(dir, ec);
  if (!st) {
    std::cerr << "heed-bench soak: " << st.message() << "\n";
    return 1;
  }
  const auto goals = soakGoals(run);
  if (o.json)
    app::printJson(std::cout, soakJson(o, run, goals));
  else
    printSoak(o, run, goals);
  return 0;
}

app::CommandAction defineSoak(CLI::App& cmd) {
  auto o = std::make_shared<SoakOptions>();
  cmd.add_option("--minutes", o->minutes, "wall minutes to run (default 1)")
      ->check(CLI::Range(0.2, 1440.0));
  cmd.add_option("--scenario", o->scenario,
                 "scenario name or .scn file (default crowd: people walk for ever)");
  cmd.add_option("--skill", o->skill, "skill started at t = 0 (default none)");
  cmd.add_option("--record-dir", o->record_dir,
                 "where the rotated recordings go (default a temporary folder, removed)");
  cmd.add_option("--rotate", o->rotate_s, "seconds between recordings (default 60)")
      ->check(CLI::Range(5.0, 86400.0));
  cmd.add_flag("--json", o->json, "print one JSON object instead of the tables");
  cmd.footer(
      "Runs the robot server on the simulator in real time with one console subscriber and a\n"
      "recording started anew every --rotate seconds, and reports per window the resident memory,\n"
      "the heap in use, the loop's period and CPU time per cycle, late cycles and every drop.");
  return [o] { return runSoak(*o); };
}

}  // namespace
}  // namespace heed::app::bench

HEED_COMMAND("soak",
             "robot server + console + rotated recording for N minutes: RSS, loop drift, drops",
             heed::app::bench::defineSoak);
