// heed-bench console: the operator console's own speed. A robot stand-in publishes 640×480
// plan-view maps, a 640×480 camera image and perception with four people at 30 Hz over real
// ZeroMQ tcp on loopback, and goes away for a second every few seconds (the link drops and
// comes back); the real MainWindow (Operator layout, 1920×1080, offscreen without a display)
// shows it. Measured on the GUI thread: the frame time (the queued telemetry work since the
// last paint plus the paint itself) and the event-loop latency (how late a 20 ms timer fires).
#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>

#include <atomic>
#include <chrono>
#include <iostream>
#include <thread>

#include "app/bench/synthetic_telemetry.h"
#include "app/common/cli.h"
#include "app/common/command_registry.h"
#include "app/common/goals.h"
#include "app/common/json_output.h"
#include "app/common/report_table.h"
#include "app/common/statistics.h"
#include "app/console/console_bridge.h"
#include "app/console/main_window.h"
#include "core/common/cpu_clock.h"
#include "net/codec/perception_codec.h"
#include "net/codec/sensor_codec.h"
#include "net/protocol.h"
#include "net/transport/telemetry_publisher.h"

namespace heed::app::bench {
namespace {

using app::formatNumber;
using app::Json;

struct ConsoleBenchOptions {
  double seconds = 20;
  double up_seconds = 4, down_seconds = 1;  // the robot's link: up this long, then gone
  bool quick = false, json = false;
};

// Times the GUI thread's work: queued calls (telemetry reaching the views) and paints.
class TimedApplication : public QApplication {
 public:
  using QApplication::QApplication;
  std::vector<double> frames_ms, frames_cpu_ms;
  bool notify(QObject* receiver, QEvent* e) override {
    const QEvent::Type type = e->type();
    if (depth_ > 0 || (type != QEvent::UpdateRequest && type != QEvent::MetaCall))
      return QApplication::notify(receiver, e);
    ++depth_;
    QElapsedTimer t;
    t.start();
    const double cpu0 = core::threadCpuMs();
    const bool done = QApplication::notify(receiver, e);
    const double ms = static_cast<double>(t.nsecsElapsed()) / 1e6, cpu = core::threadCpuMs() - cpu0;
    --depth_;
    pending_ms_ += ms;
    pending_cpu_ms_ += cpu;
    if (type == QEvent::UpdateRequest) {
      frames_ms.push_back(pending_ms_);
      frames_cpu_ms.push_back(pending_cpu_ms_);
      pending_ms_ = pending_cpu_ms_ = 0;
    }
    return done;
  }

 private:
  int depth_ = 0;
  double pending_ms_ = 0, pending_cpu_ms_ = 0;
};

// The robot stand-in: publishes at 30 Hz on one endpoint, dropping off now and then.
class RobotStandIn {
 public:
  explicit RobotStandIn(const ConsoleBenchOptions& o) : o_(o) {}
  ~RobotStandIn() { stop(); }
  core::Result<std::string> start() {
    auto pub = make("tcp://127.0.0.1:0");
    if (!pub) return pub.error();
    endpoint_ = (*pub)->endpoint();
    thread_ = std::thread([this, p = std::move(*pub)]() mutable { run(std::move(p)); });
    return endpoint_;
  }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  int drops() const { return drops_.load(); }
  long frames() const { return frames_.load(); }

 private:
  static core::Result<std::unique_ptr<net::TelemetryPublisher>> make(const std::string& endpoint) {
    net::TelemetryPublisherOptions po;
    po.endpoint = endpoint;
    po.security.curve = false;
    po.security.allow_plaintext_on_loopback = true;
    return net::TelemetryPublisher::create(po);
  }
  void run(std::unique_ptr<net::TelemetryPublisher> pub) {
    std::vector<std::string> images, maps, people;
    for (int i = 0; i < 8; ++i) {
      const auto r = syntheticPerception(i, i / 30.0, i, 640, 480);
      maps.push_back(net::encodePlanViewMaps(r.maps, r.stamp, r.frame));
      people.push_back(net::encodePerception(r));
      images.push_back(
          net::encodeCameraImage(syntheticCameraImage(i), r.stamp, r.frame, 80).value());
    }
    using Clock = std::chrono::steady_clock;
    auto next = Clock::now(), went_up = next;
    for (long f = 0; !stop_; ++f) {
      if (pub && Clock::now() - went_up > std::chrono::duration<double>(o_.up_seconds)) {
        pub.reset();  // the robot goes away: the console's link drops
        ++drops_;
        std::this_thread::sleep_for(std::chrono::duration<double>(o_.down_seconds));
        for (int tries = 0; !pub && tries < 50 && !stop_; ++tries) {
          if (auto p = make(endpoint_))
            pub = std::move(*p);
          else
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        went_up = next = Clock::now();
      }
      if (pub) {
        pub->publish(net::topics::kMaps, maps[f % 8]);
        pub->publish(net::topics::kImage, images[f % 8]);
        pub->publish(net::topics::kPerception, people[f % 8]);
        ++frames_;
      }
      next += std::chrono::microseconds(33333);
      std::this_thread::sleep_until(next);
    }
  }
  ConsoleBenchOptions o_;
  std::string endpoint_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<int> drops_{0};
  std::atomic<long> frames_{0};
};

int runConsole(ConsoleBenchOptions& o) {
  if (o.quick) o.seconds = std::min(o.seconds, 6.0);
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  int argc = 1;
  char name[] = "heed-bench";
  char* argv[] = {name, nullptr};
  TimedApplication qapp(argc, argv);
  RobotStandIn robot(o);
  auto endpoint = robot.start();
  if (!endpoint) {
    std::cerr << "heed-bench console: " << endpoint.message() << "\n";
    return 1;
  }
  app::console::RobotEndpoints ep;
  ep.telemetry = QString::fromStdString(*endpoint);
  ep.commands = "tcp://127.0.0.1:1";  // no command server: the command link stays down
  app::console::ConsoleBridge bridge(ep);
  app::console::MainWindow window(bridge);
  window.resize(1920, 1080);
  window.applyLayout("Operator");
  window.show();
  std::vector<double> latency_ms;
  QElapsedTimer clock;
  clock.start();
  double expected = 20;
  QTimer tick;
  tick.setTimerType(Qt::PreciseTimer);
  QObject::connect(&tick, &QTimer::timeout, [&] {
    const double now = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    if (now > 2000) latency_ms.push_back(std::max(0.0, now - expected));  // after 2 s of warm-up
    expected = now + 20;
  });
  tick.start(20);
  const std::size_t warm_frames = 30;
  QTimer::singleShot(static_cast<int>(o.seconds * 1000), &qapp, &QApplication::quit);
  qapp.exec();
  robot.stop();
  const std::size_t skip = std::min(warm_frames, qapp.frames_ms.size());
  const std::vector<double> frames(qapp.frames_ms.begin() + skip, qapp.frames_ms.end());
  const std::vector<double> frames_cpu(qapp.frames_cpu_ms.begin() + skip, qapp.frames_cpu_ms.end());
  const app::SampleStats fs = app::summarize(frames), fc = app::summarize(frames_cpu),
                         ls = app::summarize(latency_ms);
  app::Goal frame_goal{"frame time p95", fs.p95, 16, "ms"};
  frame_goal.measured_cpu = fc.p95;
  std::vector<app::Goal> goals = {frame_goal, {"event-loop latency p95", ls.p95, 50, "ms"}};
  if (o.json) {
    app::printJson(
        std::cout,
        Json{{"command", "heed-bench console"},
             {"seconds", o.seconds},
             {"robot_frames", robot.frames()},
             {"link_drops", robot.drops()},
             {"frame_ms",
              {{"count", fs.count}, {"median", fs.median}, {"p95", fs.p95}, {"max", fs.max}}},
             {"frame_cpu_ms", {{"median", fc.median}, {"p95", fc.p95}, {"max", fc.max}}},
             {"latency_ms",
              {{"count", ls.count}, {"median", ls.median}, {"p95", ls.p95}, {"max", ls.max}}},
             {"goals", app::toJson(goals)}});
    return 0;
  }
  app::ReportTable t({"measure", "samples", "median ms", "p95 ms", "max ms"},
                     "Operator console (Operator layout 1920x1080), robot publishing 640x480 maps "
                     "+ image at 30 Hz");
  t.addRow({"frame time (telemetry work + paint)", std::to_string(fs.count),
            formatNumber(fs.median, 1), formatNumber(fs.p95, 1), formatNumber(fs.max, 1)});
  t.addRow({"frame time, GUI thread CPU", std::to_string(fc.count), formatNumber(fc.median, 1),
            formatNumber(fc.p95, 1), formatNumber(fc.max, 1)});
  t.addRow({"event-loop latency (20 ms timer)", std::to_string(ls.count),
            formatNumber(ls.median, 1), formatNumber(ls.p95, 1), formatNumber(ls.max, 1)});
  std::cout << formatNumber(o.seconds, 0) << " s; the robot published " << robot.frames()
            << " frames and dropped the link " << robot.drops() << " times ("
            << formatNumber(o.up_seconds, 0) << " s up, " << formatNumber(o.down_seconds, 0)
            << " s gone)\n\n";
  t.print(std::cout);
  std::cout << "\n";
  app::printGoals(std::cout, goals, "Goals (console issue)");
  return 0;
}

app::CommandAction defineConsole(CLI::App& cmd) {
  auto o = std::make_shared<ConsoleBenchOptions>();
  cmd.add_option("--seconds", o->seconds, "how long (default 20)")->check(CLI::Range(3.0, 3600.0));
  cmd.add_flag("--quick", o->quick, "6 s");
  cmd.add_flag("--json", o->json, "print one JSON object instead of the tables");
  cmd.footer(
      "Shows the operator console (offscreen without a display) on a robot stand-in publishing\n"
      "640x480 maps and image at 30 Hz over tcp that drops off for 1 s every 4 s; prints the\n"
      "GUI thread's frame time and event-loop latency.");
  return [o] { return runConsole(*o); };
}

}  // namespace
}  // namespace heed::app::bench

HEED_COMMAND("console",
             "operator console frame time and event-loop latency at 30 Hz of 640x480 maps + image",
             heed::app::bench::defineConsole);
