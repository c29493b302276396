// The console given bad input stays usable and says what is wrong in the window: no robot at
// the endpoint, a demo recording that is not one.
#include <QtTest>

#include <QPushButton>

#include "app/console/console_bridge.h"
#include "app/console/main_window.h"
#include "widgets/skills_panel.h"

using namespace heed;

class TestConsoleBadInput : public QObject {
  Q_OBJECT

 private slots:
  void unreachableEndpoint_saysNoRobotAnswers_andStaysUsable() {
    app::console::RobotEndpoints ep;
    ep.telemetry = "tcp://127.0.0.1:1";
    ep.commands = "tcp://127.0.0.1:2";
    app::console::ConsoleBridge bridge(ep);
    app::console::MainWindow w(bridge);
    w.show();
    QTRY_VERIFY_WITH_TIMEOUT(w.linkText().contains("no robot answers"), 10000);
    QVERIFY(w.linkText().contains("tcp://127.0.0.1:2"));
    QVERIFY(!w.skills()->skillButton("LookForPerson")->isEnabled());  // nothing to command
    w.applyLayout("Tuning");  // the window still works
    QVERIFY(w.isVisible());
  }

  void demoOnACorruptRecording_windowSaysWhy() {
    QTemporaryDir dir;
    const QString bad = dir.filePath("cut.mcap");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("\x89MCAP0\r\n not a recording");
    f.close();
    const QString shot = dir.filePath("shot.png");
    QProcess p;
    p.start(QString(HEED_BINARY_DIR) + "/bin/heed-console",
            {"--demo", bad, "--screenshot", shot, "--quit-after", "2"});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitCode(), 0);  // the console ran; the demo did not
    const QByteArray err = p.readAllStandardError();
    QVERIFY2(err.contains("cut.mcap"), err.constData());
    QVERIFY(QImage(shot).width() > 0);
  }
};

QTEST_MAIN(TestConsoleBadInput)
#include "tst_console_bad_input.moc"
