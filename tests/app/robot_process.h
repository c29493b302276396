#pragma once
// Starts heed-robot as a real process and reads the endpoints it prints, for the tests that
// talk to it over tcp like a console does.
#include <QElapsedTimer>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace heed::test {

// The value after `key` on the line of `out` that starts with it ("  commands  tcp://…").
inline QString lineValue(const QByteArray& out, const QString& key) {
  for (const QString& line : QString::fromUtf8(out).split('\n')) {
    const QString t = line.trimmed();
    if (t.startsWith(key + " ")) return t.mid(key.size()).trimmed();
  }
  return {};
}

struct RobotEndpointsSeen {
  QString telemetry, commands;
  QByteArray output;  // what it printed up to then
};

// Starts `HEED_BINARY_DIR/bin/heed-robot args` and waits (up to 60 s) until it says where it
// listens. Empty endpoints: it did not start; `output` says why. Its stderr goes to the
// test's own, so a robot that dies mid-test (a sanitizer report, an abort) says why in the log.
inline RobotEndpointsSeen startRobot(QProcess& p, const QStringList& args) {
  RobotEndpointsSeen seen;
  p.setProcessChannelMode(QProcess::ForwardedErrorChannel);
  p.start(QString(HEED_BINARY_DIR) + "/bin/heed-robot", args);
  if (!p.waitForStarted()) return seen;
  QElapsedTimer t;
  t.start();
  while (!seen.output.contains("commands  tcp://") && t.elapsed() < 60000 &&
         p.state() == QProcess::Running) {
    p.waitForReadyRead(100);
    seen.output += p.readAllStandardOutput();
  }
  seen.telemetry = lineValue(seen.output, "telemetry");
  seen.commands = lineValue(seen.output, "commands");
  return seen;
}

}  // namespace heed::test
