#include "app/console/console_launch.h"

#include <QApplication>
#include <QScreen>
#include <QTimer>

#include <iostream>

#include <CLI/CLI.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "app/common/resource_dir.h"
#include "app/console/demo_robot.h"
#include "app/console/main_window.h"

namespace heed::app::console {

namespace {

struct ConsoleCommandLine {
  std::string robot = "127.0.0.1";
  std::string telemetry, commands;
  std::string demo;  // scenario name, .scn or .mcap; empty = no demo
  bool demo_on = false;
  std::string layout = "Operator";
  std::string screenshot;
  double quit_after = 0;
  std::string size;          // WxH
  std::string play, record;  // .mcap files
};

void define(CLI::App& app, ConsoleCommandLine& cl) {
  app.description(
      "heed-console: watch and steer a heed robot — live maps, people, interest "
      "and its fuzzy reasoning, skills and the emergency stop.");
  app.add_option("--robot", cl.robot, "the robot's host (ports 7701 telemetry, 7702 commands)")
      ->capture_default_str();
  app.add_option("--telemetry", cl.telemetry, "telemetry endpoint, e.g. tcp://10.0.0.5:7701");
  app.add_option("--commands", cl.commands, "command endpoint, e.g. tcp://10.0.0.5:7702");
  app.add_option("--demo", cl.demo,
                 "no robot needed: run one in this process on a simulator scenario (default: "
                 "interest) or a recording (.mcap)")
      ->expected(0, 1)
      ->default_str("interest");
  app.add_option("--layout", cl.layout, "Operator, Tuning or Demo")
      ->check(CLI::IsMember({"Operator", "Tuning", "Demo"}))
      ->capture_default_str();
  app.add_option("--screenshot", cl.screenshot,
                 "write a PNG of the main window (see --quit-after)");
  app.add_option("--quit-after", cl.quit_after, "quit after this many seconds (0 = stay)")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--size", cl.size, "window size WxH, e.g. 1920x1080");
  app.add_option("--play", cl.play, "open this recording (.mcap) on the playback timeline");
  app.add_option("--record", cl.record, "record what arrives from the robot to this .mcap file");
}

RobotEndpoints endpointsOf(const ConsoleCommandLine& cl) {
  RobotEndpoints e;
  e.telemetry = QString::fromStdString("tcp://" + cl.robot + ":7701");
  e.commands = QString::fromStdString("tcp://" + cl.robot + ":7702");
  if (!cl.telemetry.empty()) e.telemetry = QString::fromStdString(cl.telemetry);
  if (!cl.commands.empty()) e.commands = QString::fromStdString(cl.commands);
  return e;
}

void scheduleScreenshot(MainWindow& w, const ConsoleCommandLine& cl) {
  if (cl.quit_after <= 0 && cl.screenshot.empty()) return;
  const double after = cl.quit_after > 0 ? cl.quit_after : 5.0;
  QTimer::singleShot(static_cast<int>(after * 1000), &w, [&w, cl] {
    if (!cl.screenshot.empty()) {
      const bool ok = w.grab().save(QString::fromStdString(cl.screenshot));
      if (ok)
        std::cout << "heed-console: screenshot written to " << cl.screenshot << std::endl;
      else
        std::cerr << "heed-console: cannot write the screenshot to " << cl.screenshot << std::endl;
    }
    if (cl.quit_after > 0) QApplication::quit();
  });
}

}  // namespace

int launch(int argc, char** argv) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  CLI::App cli{"heed-console"};
  ConsoleCommandLine cl;
  define(cli, cl);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  cl.demo_on = cli.count("--demo") > 0;
  if (cl.demo_on && cl.demo.empty()) cl.demo = "interest";
  int qargc = 1;
  QApplication app(qargc, argv);
  app.setApplicationName("heed-console");
  std::unique_ptr<DemoRobot> demo;
  RobotEndpoints endpoints = endpointsOf(cl);
  QString demo_error;
  if (cl.demo_on) {
    auto d = DemoRobot::start(cl.demo, resourcesDir());
    if (d) {
      demo = std::move(*d);
      endpoints = demo->endpoints();
    } else {  // the window still opens and says why; the operator may connect elsewhere
      demo_error = QString::fromStdString(d.message());
      std::cerr << "heed-console: " << d.message() << "\n";
    }
  }
  ConsoleBridge bridge(endpoints);
  MainWindow window(bridge);
  if (demo)
    window.setBanner(
        QObject::tr("DEMO — no robot: %1, running inside this console").arg(demo->description()));
  if (!demo_error.isEmpty())
    window.setBanner(QObject::tr("The demo could not start: %1").arg(demo_error));
  // An asked-for layout wins; otherwise the docks come back as the operator left them.
  if (cli.count("--layout") > 0 || !window.restoreSavedLayout())
    window.applyLayout(QString::fromStdString(cl.layout));
  int w = 1600, h = 1000;
  if (!cl.size.empty() && std::sscanf(cl.size.c_str(), "%dx%d", &w, &h) != 2) {
    std::cerr << "heed-console: --size takes WxH, e.g. 1920x1080, not '" << cl.size << "'\n";
    return 2;
  }
  window.resize(w, h);
  window.show();
  if (!cl.record.empty()) window.startRecording(QString::fromStdString(cl.record));
  if (!cl.play.empty()) window.openRecording(QString::fromStdString(cl.play));
  scheduleScreenshot(window, cl);
  const int rc = app.exec();
  return rc;
}

}  // namespace heed::app::console
