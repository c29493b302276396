// heed-robot with CURVE keys, as a real process on tcp, facing hostile peers: a console whose
// key is not authorised gets neither answers nor telemetry; from an authorised peer, malformed
// commands are refused with a reason and an oversized message is dropped. Through all of it
// the robot keeps running and keeps answering its own console.
#include <QtTest/QtTest>

#include <QProcess>
#include <QTemporaryDir>
#include <atomic>
#include <chrono>
#include <fstream>
#include <optional>
#include <thread>

#include <zmq.hpp>

#include "app/robot_process.h"
#include "net/codec/command_codec.h"
#include "net/command.h"
#include "net/net_wait.h"
#include "net/transport/command_client.h"
#include "net/transport/security.h"
#include "net/transport/telemetry_subscriber.h"
#include "support/curve_dealer.h"

using namespace heed;
using namespace std::chrono_literals;

class TestHeedRobotHostile : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  QProcess robot_;
  std::string telemetry_, commands_;
  net::CurveKeyPair robot_keys_, console_keys_, stranger_keys_;

  net::ClientSecurity securityOf(const net::CurveKeyPair& me) const {
    net::ClientSecurity s;
    s.server_public_key = robot_keys_.public_key;
    s.client = me;
    return s;
  }

  std::unique_ptr<net::CommandClient> clientAs(const net::CurveKeyPair& me,
                                               std::chrono::milliseconds timeout) {
    net::CommandClientOptions o;
    o.endpoint = commands_;
    o.security = securityOf(me);
    o.timeout = timeout;
    o.retries = 1;
    auto c = net::CommandClient::create(o);
    return c ? std::move(*c) : nullptr;
  }

  std::unique_ptr<net::TelemetrySubscriber> subscriberAs(const net::CurveKeyPair& me,
                                                         std::atomic<int>& heard) {
    net::TelemetrySubscriberOptions o;
    o.endpoint = telemetry_;
    o.security = securityOf(me);
    o.on_message = [&heard](const net::TelemetryMessage&) { ++heard; };
    auto s = net::TelemetrySubscriber::create(o);
    return s ? std::move(*s) : nullptr;
  }

  // A raw DEALER with the console's key, for what CommandClient would never send.
  zmq::socket_t rawDealer(zmq::context_t& ctx) const {
    return test::curveDealer(ctx, commands_, robot_keys_.public_key, console_keys_);
  }

  static std::optional<net::Reply> replyTo(zmq::socket_t& d) {
    zmq::pollitem_t item{d.handle(), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, 30s) <= 0) return std::nullopt;
    zmq::message_t m;
    if (!d.recv(m)) return std::nullopt;
    auto r = net::decodeReply(std::string_view(static_cast<const char*>(m.data()), m.size()));
    if (!r) return std::nullopt;
    return *r;
  }

  void robotStillServesItsConsole() {
    auto mine = clientAs(console_keys_, 5000ms);
    QVERIFY(mine);
    auto pong = mine->send(net::Ping{});
    QVERIFY2(pong.ok() && pong->ok(), pong.ok() ? pong->message.c_str() : pong.message().c_str());
    QCOMPARE(robot_.state(), QProcess::Running);
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    for (auto* k : {&robot_keys_, &console_keys_, &stranger_keys_}) {
      auto g = net::generateCurveKeyPair();
      QVERIFY(g.ok());
      *k = *g;
    }
    const std::string keys = dir_.filePath("robot.key").toStdString();
    QVERIFY(net::saveKeyPair(keys, robot_keys_).ok());
    const std::string authorized = dir_.filePath("authorized_keys").toStdString();
    std::ofstream(authorized) << "# the operator console\n"
                              << console_keys_.public_key << " console\n";
    const auto seen =
        test::startRobot(robot_, {"--sim", "interest", "--fast", "--duration", "600", "--keys",
                                  QString::fromStdString(keys), "--authorized-keys",
                                  QString::fromStdString(authorized), "--telemetry",
                                  "tcp://127.0.0.1:0", "--commands", "tcp://127.0.0.1:0"});
    QVERIFY2(!seen.commands.isEmpty(), seen.output.constData());
    telemetry_ = seen.telemetry.toStdString();
    commands_ = seen.commands.toStdString();
  }

  void cleanupTestCase() {
    robot_.terminate();
    QVERIFY(robot_.waitForFinished(60000));
    QCOMPARE(robot_.exitCode(), 0);
  }

  void unauthorisedConsole_getsNoAnswerAndNoTelemetry() {
    std::atomic<int> mine{0}, theirs{0};
    auto good = subscriberAs(console_keys_, mine);
    auto bad = subscriberAs(stranger_keys_, theirs);
    QVERIFY(good && bad);
    auto stranger = clientAs(stranger_keys_, 1500ms);
    QVERIFY(stranger);
    auto answer = stranger->send(net::Ping{});
    QVERIFY2(!answer.ok(), "a console with an unauthorised key got an answer");
    // By the time the authorised console has had plenty, the stranger has had nothing.
    QVERIFY(test::waitFor([&] { return mine.load() >= 100; }));
    QCOMPARE(theirs.load(), 0);
    robotStillServesItsConsole();
  }

  void malformedCommands_refusedWithAReason() {
    zmq::context_t ctx;
    zmq::socket_t d = rawDealer(ctx);
    d.send(zmq::buffer(std::string("\xff\xfe not a heed.v1.Command")));
    auto r = replyTo(d);
    QVERIFY2(r.has_value(), "no reply to a malformed command");
    QCOMPARE(r->code, net::ErrorCode::Malformed);
    d.send(zmq::buffer(std::string("one")), zmq::send_flags::sndmore);
    d.send(zmq::buffer(std::string("two")));
    r = replyTo(d);
    QVERIFY(r.has_value());
    QCOMPARE(r->code, net::ErrorCode::Malformed);
    QVERIFY2(QString::fromStdString(r->message).contains("one frame"), r->message.c_str());
    robotStillServesItsConsole();
  }

  void oversizedMessage_dropped_robotKeepsRunning() {
    zmq::context_t ctx;
    zmq::socket_t d = rawDealer(ctx);
    // Watch this peer's link: the robot must drop it on a message over its limit.
    zmq_socket_monitor(d.handle(), "inproc://hostile-dealer", ZMQ_EVENT_DISCONNECTED);
    zmq::socket_t mon(ctx, zmq::socket_type::pair);
    mon.connect("inproc://hostile-dealer");
    const std::string huge(20u << 20, 'x');  // over the 16 MiB limit of a command
    d.send(zmq::buffer(huge));
    zmq::pollitem_t item{mon.handle(), 0, ZMQ_POLLIN, 0};
    QVERIFY2(zmq::poll(&item, 1, 60s) > 0, "the robot kept the link of a peer that sent 20 MiB");
    robotStillServesItsConsole();
    // The same peer, reconnected, is served again.
    zmq::socket_t again = rawDealer(ctx);
    net::Command ping{42, "raw", net::Ping{}};
    again.send(zmq::buffer(net::encodeCommand(ping)));
    auto r = replyTo(again);
    QVERIFY2(r.has_value(), "no reply after an oversized message from the same key");
    QVERIFY(r->ok());
    QCOMPARE(r->id, std::uint64_t(42));
  }
};

QTEST_APPLESS_MAIN(TestHeedRobotHostile)
#include "tst_heed_robot_hostile.moc"
