// The console given bad input stays usable and says what is wrong in the window: no robot at
// the endpoint, a demo recording that is not one, a robot that speaks another protocol version.
#include <QtTest>

#include <QPushButton>

#include "app/console/console_bridge.h"
#include "app/console/main_window.h"
#include "net/codec/telemetry_codec.h"
#include "net/protocol.h"
#include "net/transport/telemetry_publisher.h"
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
    w.applyLayout("Tuning");                                          // the window still works
    QVERIFY(w.isVisible());
  }

  void robotOfAnotherProtocol_namedAsSuch_itsDataNotShown() {
    // A real publisher on tcp whose messages say protocol v2: a second Header (field 1) after
    // the message merges into the first, as protobuf merges repeated embedded messages.
    net::TelemetryPublisherOptions po;
    po.security.curve = false;
    po.security.allow_plaintext_on_loopback = true;
    auto pub = net::TelemetryPublisher::create(po);
    QVERIFY2(pub.ok(), pub.ok() ? "" : pub.message().c_str());
    net::RobotState state;
    state.pose = {1.0, 2.0, 0.5};
    const std::string v2 = net::encodeRobotState(state) + std::string("\x0a\x02\x08\x02", 4);
    app::console::RobotEndpoints ep;
    ep.telemetry = QString::fromStdString((*pub)->endpoint());
    ep.commands = "tcp://127.0.0.1:2";
    app::console::ConsoleBridge bridge(ep);
    app::console::MainWindow w(bridge);
    w.show();
    QTimer send;
    connect(&send, &QTimer::timeout, [&] { (*pub)->publish(net::topics::kRobotState, v2); });
    send.start(50);
    QTRY_VERIFY_WITH_TIMEOUT(w.linkText().contains("protocol v2"), 10000);
    QVERIFY2(w.linkText().contains("this console v1"), qPrintable(w.linkText()));
    QVERIFY(!w.lastState());  // its robot state was not taken for this console's
    w.applyLayout("Demo");    // still usable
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
