// heed-console against heed-robot --detector background (simulator, real time, tcp on
// 127.0.0.1, offscreen): the status bar says how many frames the robot registered into its
// background; the "Register background" button reaches the robot, which registers again
// (the label turns to "registering"); against a likelihood robot neither is shown.
#include <QtTest>

#include <QToolButton>

#include "../app/robot_process.h"
#include "app/console/console_bridge.h"
#include "app/console/main_window.h"

using namespace heed;

class TestConsoleBackground : public QObject {
  Q_OBJECT

  struct Session {
    QProcess robot;
    std::unique_ptr<app::console::ConsoleBridge> bridge;
    std::unique_ptr<app::console::MainWindow> window;
    ~Session() {
      window.reset();
      bridge.reset();
      robot.terminate();
      robot.waitForFinished(10000);
    }
  };

  static bool open(Session& s, const QStringList& extra) {
    QStringList args{"--sim",      "interest",         "--telemetry", "tcp://127.0.0.1:0",
                     "--commands", "tcp://127.0.0.1:0"};
    args += extra;
    const auto seen = test::startRobot(s.robot, args);
    if (seen.commands.isEmpty()) return false;
    s.bridge = std::make_unique<app::console::ConsoleBridge>(
        app::console::RobotEndpoints{seen.telemetry, seen.commands});
    s.window = std::make_unique<app::console::MainWindow>(*s.bridge);
    s.window->resize(1600, 1000);
    s.window->show();
    return true;
  }

 private slots:
  void backgroundRobot_showsRegistration_andRegistersAgainFromTheButton() {
    Session s;
    QVERIFY(open(s, {"--detector", "background"}));
    QTRY_VERIFY_WITH_TIMEOUT(s.window->linkText().contains("connected to"), 10000);
    QTRY_VERIFY_WITH_TIMEOUT(s.window->backgroundText().contains("frames registered"), 15000);
    QVERIFY2(s.window->backgroundText().contains("20 frames"),
             qPrintable(s.window->backgroundText()));
    QToolButton* button = s.window->backgroundButton();
    QVERIFY(button->isVisible() && button->isEnabled());
    button->click();
    QTRY_VERIFY_WITH_TIMEOUT(s.window->backgroundText().contains("registering"), 10000);
    QVERIFY(!button->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(s.window->backgroundText().contains("20 frames registered"), 15000);
    QVERIFY(!s.window->eventsText().contains("refused"));
  }

  void likelihoodRobot_showsNoBackground() {
    Session s;
    QVERIFY(open(s, {}));
    QTRY_VERIFY_WITH_TIMEOUT(s.window->lastPerception().has_value(), 15000);
    QVERIFY(s.window->backgroundText().isEmpty());
    QVERIFY(!s.window->backgroundButton()->isVisible());
  }
};

QTEST_MAIN(TestConsoleBackground)
#include "tst_console_background.moc"
