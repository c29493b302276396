// The robot server recording onto a disk that fills (RLIMIT_FSIZE, see support/file_size_limit.h):
// the operator is told once — a RecordingFailed event and an error log naming the file and the
// cause — the failure stays listed among what is degraded, the robot goes on perceiving, and a
// new recording elsewhere clears it.
#include <QtTest>

#include <QTemporaryDir>

#include "robot/robot_server_sim.h"
#include "support/file_size_limit.h"

using namespace heed;

class TestServerRecordingFaults : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  static int countEvents(const test::SimServer& s, const std::string& type) {
    int n = 0;
    for (const auto& e : s.events) n += e.type == type;
    return n;
  }
  static bool degradedMentions(const robot::RobotServer& server, const QString& what) {
    for (const auto& d : server.degraded())
      if (QString::fromStdString(d).contains(what)) return true;
    return false;
  }

 private slots:
  void fullDisk_operatorToldOnce_robotGoesOn() {
    auto s = test::simServer("interest");
    const std::string full = (dir_.path() + "/full.mcap").toStdString();
    {
      test::FileSizeLimit limit(16 << 20);  // the "disk" holds 16 MiB: a few seconds of frames
      QVERIFY(limit.ok());
      const net::Reply started = s->command(net::StartRecording{full});
      QVERIFY2(started.ok(), started.message.c_str());
      QVERIFY2(s->runUntil(30, [&] { return s->sawEvent("RecordingFailed"); }),
               "30 s of frames into a 16 MiB disk and no RecordingFailed event");
      const auto frames_at_failure = s->truths.size();
      s->run(3);  // the robot goes on, and says it only once
      QVERIFY(s->truths.size() > frames_at_failure + 30);
      QCOMPARE(countEvents(*s, "RecordingFailed"), 1);
    }
    const net::EventMessage* failed = nullptr;
    for (const auto& e : s->events)
      if (e.type == "RecordingFailed") failed = &e;
    const QString text = QString::fromStdString(failed->text);
    qInfo("%s", qPrintable(text));
    QVERIFY2(text.contains(QString::fromStdString(full)) && text.contains("File too large"),
             qPrintable(text));
    QCOMPARE(QString::fromStdString(failed->source), QString("server"));
    QVERIFY(degradedMentions(*s->server, "is failing"));
    QVERIFY(s->command(net::Ping{}).ok());
    // A new recording on a disk with room clears it.
    const net::Reply again =
        s->command(net::StartRecording{(dir_.path() + "/after.mcap").toStdString()});
    QVERIFY2(again.ok(), again.message.c_str());
    s->run(2);
    QVERIFY(!degradedMentions(*s->server, "is failing"));
    QCOMPARE(countEvents(*s, "RecordingFailed"), 1);
    QVERIFY(s->command(net::StopRecording{}).ok());
  }
};

QTEST_APPLESS_MAIN(TestServerRecordingFaults)
#include "tst_server_recording_faults.moc"
