// heed-robot end to end, as an operator's console meets it: the real process on a simulator
// scenario, commands over a real DEALER socket and telemetry over a real SUB socket on
// 127.0.0.1. Look For Person finds someone, a membership-function edit shows up in the
// interest reports with its version, E-stop latches, bad commands are refused with a reason
// while the robot keeps running, SIGTERM closes the recording and exits 0.
#include <QtTest>

#include <csignal>
#include <mutex>
#include <thread>

#include "../net/net_wait.h"
#include "net/codec/perception_codec.h"
#include "net/codec/telemetry_codec.h"
#include "net/protocol.h"
#include "net/record/recording_reader.h"
#include "net/transport/command_client.h"
#include "net/transport/telemetry_subscriber.h"
#include "robot_process.h"
#include "tool_run.h"

using namespace heed;
using namespace std::chrono_literals;

namespace {

// Everything the console has heard, kept by topic.
struct Heard {
  std::mutex mu;
  std::vector<net::EventMessage> events;
  std::vector<core::PerceptionResult> perception;
  std::vector<net::RobotState> states;
  void take(const net::TelemetryMessage& m) {
    std::lock_guard lk(mu);
    if (m.topic == net::topics::kEvent) {
      if (auto e = net::decodeEvent(m.payload)) events.push_back(*e);
    } else if (m.topic == net::topics::kPerception) {
      if (auto p = net::decodePerception(m.payload)) perception.push_back(std::move(*p));
    } else if (m.topic == net::topics::kRobotState) {
      if (auto s = net::decodeRobotState(m.payload)) states.push_back(*s);
    }
  }
  bool event(const std::string& type) {
    std::lock_guard lk(mu);
    for (const auto& e : events)
      if (e.type == type) return true;
    return false;
  }
};

}  // namespace

class TestHeedRobot : public QObject {
  Q_OBJECT

  QProcess robot_;
  std::string telemetry_, commands_;
  QString record_;
  QTemporaryDir dir_;
  Heard heard_;
  std::unique_ptr<net::TelemetrySubscriber> sub_;
  std::unique_ptr<net::CommandClient> client_;

  net::Reply send(net::CommandBody body) {
    auto r = client_->send(std::move(body));
    if (!r) return net::Reply::failure(0, net::ErrorCode::Timeout, r.message());
    return *r;
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    record_ = dir_.filePath("session.mcap");
    const auto seen = test::startRobot(
        robot_, {"--sim", "interest", "--fast", "--duration", "600", "--telemetry",
                 "tcp://127.0.0.1:0", "--commands", "tcp://127.0.0.1:0", "--record", record_});
    QVERIFY2(!seen.commands.isEmpty(), seen.output.constData());
    telemetry_ = seen.telemetry.toStdString();
    commands_ = seen.commands.toStdString();
    QVERIFY(!telemetry_.empty() && !commands_.empty());
    net::TelemetrySubscriberOptions so;
    so.endpoint = telemetry_;
    so.security.curve = false;
    so.security.allow_plaintext_on_loopback = true;
    so.on_message = [this](const net::TelemetryMessage& m) { heard_.take(m); };
    auto sub = net::TelemetrySubscriber::create(so);
    QVERIFY2(sub.ok(), sub.ok() ? "" : sub.message().c_str());
    sub_ = std::move(*sub);
    net::CommandClientOptions co;
    co.endpoint = commands_;
    co.security.curve = false;
    co.security.allow_plaintext_on_loopback = true;
    co.timeout = 5000ms;
    auto c = net::CommandClient::create(co);
    QVERIFY(c.ok());
    client_ = std::move(*c);
  }

  void lookForPerson_overTheWire_personFoundAndTracksArrive() {
    const net::Reply r = send(net::StartSkill{"LookForPerson", {}});
    QVERIFY2(r.ok(), r.message.c_str());
    QVERIFY2(test::waitFor([&] { return heard_.event("PersonFound"); }, 120000ms),
             "no PersonFound");
    std::lock_guard lk(heard_.mu);
    bool tracks = false;
    for (const auto& p : heard_.perception) tracks |= !p.tracks.empty() && !p.interest.empty();
    QVERIFY(tracks);
    QVERIFY(!heard_.states.empty());
  }

  void setTerm_membershipEdit_interestReportsCarryTheNewVersion() {
    const net::Reply cfg = send(net::GetConfig{});
    QVERIFY(cfg.ok() && cfg.config);
    std::uint64_t before = 0;
    for (const auto& s : cfg.config->systems)
      if (s.name == "interest") before = s.version;
    QVERIFY(!cfg.config->parameter_info.empty());
    QCOMPARE(cfg.config->skills.size(), size_t(4));
    QCOMPARE(cfg.config->sonar_poses.size(), size_t(16));
    // Distance "Low" made wider (the shipped term is Trapezoid 0 0 1 2 in interest.fll).
    const net::Reply r = send(net::SetTerm{"interest", "Distance", "Low", {0, 0, 1.2, 2.2}});
    QVERIFY2(r.ok(), r.message.c_str());
    QCOMPARE(r.system_version, before + 1);
    QVERIFY2(test::waitFor(
                 [&] {
                   std::lock_guard lk(heard_.mu);
                   for (const auto& p : heard_.perception)
                     for (const auto& i : p.interest)
                       if (i.system_version == r.system_version) return true;
                   return false;
                 },
                 60000ms),
             "no interest report with the new version");
  }

  void badCommands_refusedWithReason_robotKeepsRunning_data() {
    QTest::addColumn<int>("which");
    QTest::addColumn<QString>("says");
    QTest::newRow("unknown skill") << 0 << "skills:";
    QTest::newRow("parameter out of range") << 1 << "outside";
    QTest::newRow("SetTerm breaking the engine") << 2 << "unchanged";
    QTest::newRow("unknown SetParameter key") << 3 << "no parameter";
    QTest::newRow("SetParameter out of range") << 4 << "outside its range";
    QTest::newRow("SetFuzzySystem with errors") << 5 << "unchanged";
  }

  void badCommands_refusedWithReason_robotKeepsRunning() {
    QFETCH(int, which);
    QFETCH(QString, says);
    const net::CommandBody bodies[] = {
        net::StartSkill{"Dance", {}},
        net::StartSkill{"FollowPerson", {{"distance", "0.1"}}},
        net::SetTerm{"interest", "Distance", "Low", {2, 1, 0, -1}},
        net::SetParameter{"stream.colour_hz", "5"},
        net::SetParameter{"stream.maps_hz", "1000"},
        net::SetFuzzySystem{"interest", "Engine: broken\nInputVariable: Distance\n  range: 5 1\n"}};
    const net::Reply r = send(bodies[which]);
    QVERIFY(!r.ok());
    QVERIFY(r.code != net::ErrorCode::Timeout);
    QVERIFY2(QString::fromStdString(r.message).contains(says), r.message.c_str());
    QVERIFY(send(net::Ping{}).ok());  // still answering
    QCOMPARE(robot_.state(), QProcess::Running);
  }

  void emergencyStop_overTheWire_latchesUntilReleased() {
    QVERIFY(send(net::StartSkill{"Interact", {}}).ok());
    const net::Reply e = send(net::EmergencyStop{true});
    QVERIFY2(e.ok(), e.message.c_str());
    QVERIFY2(test::waitFor(
                 [&] {
                   std::lock_guard lk(heard_.mu);
                   return !heard_.states.empty() && heard_.states.back().emergency_stop &&
                          heard_.states.back().linear_velocity == 0 &&
                          heard_.states.back().active_skill.empty();
                 },
                 30000ms),
             "the robot state never showed the latched stop");
    const net::Reply refused = send(net::StartSkill{"LookForPerson", {}});
    QCOMPARE(refused.code, net::ErrorCode::Busy);
    QVERIFY(QString::fromStdString(refused.message).contains("emergency stop"));
    QVERIFY(heard_.event("EmergencyStopEngaged"));
    QVERIFY(send(net::EmergencyStop{false}).ok());
    QVERIFY(test::waitFor(
        [&] {
          std::lock_guard lk(heard_.mu);
          return !heard_.states.back().emergency_stop;
        },
        30000ms));
    QVERIFY(send(net::StartSkill{"LookForPerson", {}}).ok());
    QVERIFY(send(net::StopSkill{}).ok());
  }

  void sigterm_closesTheRecordingAndExitsZero() {
    client_->shutdown();
    client_.reset();
    sub_.reset();
    ::kill(static_cast<pid_t>(robot_.processId()), SIGTERM);
    QVERIFY(robot_.waitForFinished(60000));
    QCOMPARE(robot_.exitStatus(), QProcess::NormalExit);
    QCOMPARE(robot_.exitCode(), 0);
    auto rec = net::RecordingReader::open(record_.toStdString());
    QVERIFY2(rec.ok(), rec.ok() ? "" : rec.message().c_str());
    QVERIFY((*rec)->sensorFrameCount() > 10);
    QVERIFY((*rec)->count(net::topics::kEvent) > 0);
    QVERIFY((*rec)->warnings().empty());
  }

  void startUp_badInput_clearErrorNonZeroExit_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("says");
    QTest::newRow("missing scenario")
        << QStringList{"--sim", "no-such-room"} << "shipped scenarios";
    QTest::newRow("nothing to run on") << QStringList{} << "--sim SCENARIO, --replay";
    QTest::newRow("absent stereo camera")
        << QStringList{"--stereo-camera", "/dev/video-none", "--calib",
                       QString(HEED_SOURCE_DIR) + "/CMakeLists.txt"}
        << "stereo camera /dev/video-none: no such device";
    QTest::newRow("stereo camera without calibration")
        << QStringList{"--stereo-camera", "0"} << "--calib";
    QTest::newRow("RGB-D folder without frames")
        << QStringList{"--rgbd-folder", QString(HEED_SOURCE_DIR) + "/resources", "--camera",
                       QString(HEED_SOURCE_DIR) + "/CMakeLists.txt"}
        << "camera file";
    QTest::newRow("two inputs") << QStringList{"--sim", "interest", "--rgbd-folder",
                                               QString(HEED_SOURCE_DIR)}
                                << "excludes";
    QTest::newRow("config file missing")
        << QStringList{"--config", "no-such.toml"} << "no-such.toml";
    QTest::newRow("plaintext off loopback")
        << QStringList{"--sim", "interest", "--telemetry", "tcp://0.0.0.0:0"}
        << "heed-robot keygen";
    QTest::newRow("unknown flag") << QStringList{"--sim", "interest", "--colour"} << "--colour";
    QTest::newRow("bad number") << QStringList{"--sim", "interest", "--control-rate", "fast"}
                                << "--control-rate";
    QTest::newRow("unknown skill at launch")
        << QStringList{"--sim",       "interest",          "--skill",    "Dance",
                       "--telemetry", "tcp://127.0.0.1:0", "--commands", "tcp://127.0.0.1:0"}
        << "no skill 'Dance'";
  }

  void startUp_badInput_clearErrorNonZeroExit() {
    QFETCH(QStringList, args);
    QFETCH(QString, says);
    const auto r = test::runTool("heed-robot", args, 60000);
    QVERIFY(r.exit_code > 0);
    QVERIFY2(QString::fromUtf8(r.err + r.out).contains(says), (r.err + r.out).constData());
  }

  // Every option may come from a --config file (TOML), so a deployment keeps its settings in one
  // place.
  void configFile_givesTheOptions() {
    const QString cfg = dir_.filePath("robot.toml");
    QFile f(cfg);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(
        "sim = \"interest\"\nfast = true\nduration = 1\ntelemetry = \"tcp://127.0.0.1:0\"\n"
        "commands = \"tcp://127.0.0.1:0\"\nmaps-rate = 2\n");
    f.close();
    const auto r = test::runTool("heed-robot", {"--config", cfg}, 60000);
    QVERIFY2(r.exit_code == 0, (r.err + r.out).constData());
    QVERIFY2(
        r.out.contains("simulator") && r.out.contains("interest") && r.out.contains("maps 2 Hz"),
        r.out.constData());
  }

  void replay_corruptFile_clearErrorNonZeroExit() {
    const QString bad = dir_.filePath("cut.mcap");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("\x89MCAP0\r\n garbage that is no recording");
    f.close();
    const auto r = test::runTool("heed-robot", {"--replay", bad}, 60000);
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.contains("replay"), r.err.constData());
  }
};

QTEST_GUILESS_MAIN(TestHeedRobot)
#include "tst_heed_robot.moc"
