// heed-bench robot: the robot server's loop (perception + behaviours + skills + telemetry) on
// the simulator, paced to real time, with no console, one, four, one that stops reading, and
// one that reconnects every second — real subscribers on real tcp sockets. A console must not
// slow the robot down: the loop's CPU time per cycle (this thread only, unaffected by the
// consoles' own threads) and its period stay within 5 % of the no-console figures.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

#include "app/bench/sim_server.h"
#include "app/common/cli.h"
#include "app/common/command_registry.h"
#include "app/common/goals.h"
#include "app/common/json_output.h"
#include "app/common/report_table.h"
#include "app/common/resource_dir.h"
#include "app/common/statistics.h"
#include "app/common/stopwatch.h"
#include "net/transport/telemetry_subscriber.h"
#include "robot/server/robot_server.h"
#include "robot/sim/sim_world.h"

namespace heed::app::bench {
namespace {

using app::formatNumber;
using app::Json;
using Clock = std::chrono::steady_clock;

struct RobotBenchOptions {
  std::string scenario = "interact";
  std::string skill = "Interact";
  double seconds = 20;
  int rounds = 3;
  bool quick = false, json = false;
};

enum class Consoles { None, One, Four, Stalled, Reconnecting };
const Consoles kConditions[] = {Consoles::None, Consoles::One, Consoles::Four, Consoles::Stalled,
                                Consoles::Reconnecting};

const char* conditionName(Consoles c) {
  switch (c) {
    case Consoles::None:
      return "no console";
    case Consoles::One:
      return "1 console";
    case Consoles::Four:
      return "4 consoles";
    case Consoles::Stalled:
      return "1 console that stops reading";
    case Consoles::Reconnecting:
      return "1 console reconnecting every 1 s";
  }
  return "?";
}

struct LoopSamples {
  std::vector<double> period, cpu;  // ms per cycle
  std::uint64_t received = 0;       // messages the consoles got
};

struct LoopFigures {
  std::string condition;
  app::SampleStats period, cpu;
  std::uint64_t received = 0;
};

// Subscribers that stand for consoles; they live until stop().
class ConsoleLoad {
 public:
  ConsoleLoad(Consoles kind, std::string endpoint) : kind_(kind), endpoint_(std::move(endpoint)) {}
  ~ConsoleLoad() { stop(); }

  core::Status start() {
    const int n = kind_ == Consoles::None ? 0 : kind_ == Consoles::Four ? 4 : 1;
    if (kind_ == Consoles::Reconnecting) {
      reconnector_ = std::thread([this] { reconnectLoop(); });
      return {};
    }
    for (int i = 0; i < n; ++i) {
      auto s = subscribe(kind_ == Consoles::Stalled);
      if (!s) return s.error();
      subs_.push_back(std::move(*s));
    }
    return {};
  }

  void stop() {
    {
      std::lock_guard lk(mu_);
      stopping_ = true;
    }
    cv_.notify_all();
    if (reconnector_.joinable()) reconnector_.join();
    subs_.clear();
  }

  std::uint64_t received() const { return received_.load(); }

 private:
  core::Result<std::unique_ptr<net::TelemetrySubscriber>> subscribe(bool stall) {
    net::TelemetrySubscriberOptions o;
    o.endpoint = endpoint_;
    o.security.curve = false;
    o.security.allow_plaintext_on_loopback = true;
    o.on_message = [this, stall](const net::TelemetryMessage&) {
      ++received_;
      if (!stall) return;
      // Stops reading after its first message: the socket's queue fills, and ZeroMQ drops
      // for this peer at the publisher's high-water mark.
      std::unique_lock lk(mu_);
      cv_.wait(lk, [this] { return stopping_; });
    };
    return net::TelemetrySubscriber::create(std::move(o));
  }

  void reconnectLoop() {
    std::unique_lock lk(mu_);
    while (!stopping_) {
      lk.unlock();
      auto s = subscribe(false);
      lk.lock();
      cv_.wait_for(lk, std::chrono::seconds(1), [this] { return stopping_; });
      lk.unlock();
      s = core::makeError("closed");  // destroys the subscriber: its socket disconnects
      lk.lock();
    }
  }

  Consoles kind_;
  std::string endpoint_;
  std::vector<std::unique_ptr<net::TelemetrySubscriber>> subs_;
  std::thread reconnector_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool stopping_ = false;
  std::atomic<std::uint64_t> received_{0};
};

core::Status measure(const RobotBenchOptions& o, const std::string& scenario_path, Consoles kind,
                     LoopSamples& out) {
  auto sim = startSimServer(scenario_path);
  if (!sim) return sim.error();
  std::shared_ptr<robot::sim::SimWorld> world = sim->world;
  auto& server = sim->server;
  ConsoleLoad consoles(kind, server->telemetryEndpoint());
  if (auto s = consoles.start(); !s) return s.error();
  const net::Reply started = server->handle({1, "heed-bench", net::StartSkill{o.skill, {}}});
  if (!started.ok()) return core::makeError(o.skill + ": " + started.message);
  const double dt = 1.0 / std::max(1.0, world->scenario().camera.rate);
  const int warmup = 15;
  std::vector<double>& period = out.period;
  std::vector<double>& cpu = out.cpu;
  const auto t0 = Clock::now();
  auto last = t0;
  for (int i = 0; world->time() < o.seconds; ++i) {
    const auto begin = Clock::now();
    app::CpuStopwatch cw;
    server->step(world->time());
    world->step(dt);
    if (i > warmup) {
      cpu.push_back(cw.elapsedMs());
      period.push_back(std::chrono::duration<double, std::milli>(begin - last).count());
    }
    last = begin;
    // Real time: the loop waits for the wall clock, as heed-robot --sim does.
    const auto due = t0 + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(world->time()));
    std::this_thread::sleep_until(due);
  }
  for (const auto& d : server->degraded())
    if (d.rfind("perception:", 0) == 0) return core::makeError(d);
  consoles.stop();
  out.received += consoles.received();
  return {};
}

Json statsJson(const app::SampleStats& s) {
  return {
      {"count", s.count}, {"median", s.median}, {"p95", s.p95}, {"mean", s.mean}, {"max", s.max}};
}

std::vector<app::Goal> robotGoals(const std::vector<LoopFigures>& f) {
  std::vector<app::Goal> goals;
  const double base_cpu = f.front().cpu.p95, base_period = f.front().period.p95;
  for (std::size_t i = 1; i < f.size(); ++i) {
    goals.push_back(
        {"loop CPU p95 vs no console, " + f[i].condition, f[i].cpu.p95 / base_cpu, 1.05, "x"});
    goals.push_back({"loop period p95 vs no console, " + f[i].condition,
                     f[i].period.p95 / base_period, 1.05, "x"});
  }
  for (auto& g : goals) g.decimals = 3;
  return goals;
}

int runRobot(RobotBenchOptions& o) {
  if (o.quick) {
    o.seconds = std::min(o.seconds, 6.0);
    o.rounds = 1;
  }
  auto path = robot::resolveScenario(o.scenario, app::resourcesDir());
  if (!path) {
    std::cerr << "heed-bench robot: " << path.message() << "\n";
    return 2;
  }
  // The conditions take turns, round after round, so that a change of the machine's speed
  // spreads over all of them instead of falling on one.
  std::vector<LoopSamples> samples(std::size(kConditions));
  for (int round = 0; round < o.rounds; ++round)
    for (std::size_t i = 0; i < samples.size(); ++i)
      if (auto s = measure(o, *path, kConditions[i], samples[i]); !s) {
        std::cerr << "heed-bench robot: " << conditionName(kConditions[i]) << ": " << s.message()
                  << "\n";
        return 1;
      }
  std::vector<LoopFigures> figures;
  for (std::size_t i = 0; i < samples.size(); ++i)
    figures.push_back({conditionName(kConditions[i]), app::summarize(samples[i].period),
                       app::summarize(samples[i].cpu), samples[i].received});
  const auto goals = robotGoals(figures);
  if (o.json) {
    Json rows = Json::array();
    for (const auto& f : figures)
      rows.push_back({{"condition", f.condition},
                      {"period_ms", statsJson(f.period)},
                      {"cpu_ms", statsJson(f.cpu)},
                      {"messages_received", f.received}});
    app::printJson(std::cout, Json{{"command", "heed-bench robot"},
                                   {"scenario", o.scenario},
                                   {"skill", o.skill},
                                   {"seconds", o.seconds},
                                   {"rounds", o.rounds},
                                   {"conditions", std::move(rows)},
                                   {"goals", app::toJson(goals)}});
    return 0;
  }
  app::ReportTable t(
      {"consoles", "cycles", "period median ms", "period p95 ms", "CPU median ms", "CPU p95 ms",
       "CPU p95 ratio", "messages to consoles"},
      "Robot loop on the simulator, real time (perception + behaviours + skills + telemetry)");
  for (const auto& f : figures)
    t.addRow({f.condition, std::to_string(f.cpu.count), formatNumber(f.period.median, 1),
              formatNumber(f.period.p95, 1), formatNumber(f.cpu.median, 1),
              formatNumber(f.cpu.p95, 1), formatNumber(f.cpu.p95 / figures.front().cpu.p95, 3),
              std::to_string(f.received)});
  std::cout
      << "scenario " << o.scenario << ", skill " << o.skill << ", " << o.rounds << " round(s) of "
      << formatNumber(o.seconds, 0)
      << " s per condition, conditions in turn; CPU = the loop thread's own CPU time per cycle\n\n";
  t.print(std::cout);
  std::cout << "\n";
  app::printGoals(std::cout, goals, "Goals (robot server issue)");
  return 0;
}

app::CommandAction defineRobot(CLI::App& cmd) {
  auto o = std::make_shared<RobotBenchOptions>();
  cmd.add_option("--scenario", o->scenario, "scenario name or .scn file (default interact)");
  cmd.add_option("--skill", o->skill, "skill started at t = 0 (default Interact)");
  cmd.add_option("--seconds", o->seconds, "simulated (= wall) seconds per condition (default 20)")
      ->check(CLI::Range(2.0, 3600.0));
  cmd.add_option("--rounds", o->rounds, "rounds over all conditions (default 3)")
      ->check(CLI::Range(1, 100));
  cmd.add_flag("--quick", o->quick, "one round of 6 s per condition");
  cmd.add_flag("--json", o->json, "print one JSON object instead of the tables");
  cmd.footer(
      "Runs the robot server on the simulator in real time five times: with no console, one,\n"
      "four, one that stops reading and one that reconnects every second (real ZeroMQ\n"
      "subscribers on loopback tcp), and compares the loop's period and CPU time per cycle.");
  return [o] { return runRobot(*o); };
}

}  // namespace
}  // namespace heed::app::bench

HEED_COMMAND("robot",
             "robot server loop period and CPU with 0, 1, 4, stalled and reconnecting consoles",
             heed::app::bench::defineRobot);
