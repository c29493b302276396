// Commands over real ZeroMQ on 127.0.0.1 with CURVE: every command and reply, several
// consoles seeing who issued what, Lazy Pirate retries, heartbeats and the link estimate,
// malformed and oversized input, unknown keys, and shutdown in awkward moments.
#include <QtTest>

#include <atomic>
#include <fstream>
#include <future>

#include <zmq.hpp>

#include "net/codec/command_codec.h"
#include "net/codec/telemetry_codec.h"
#include "net/net_wait.h"
#include "net/protocol.h"
#include "net/transport/command_client.h"
#include "net/transport/command_server.h"
#include "net/transport/telemetry_publisher.h"
#include "net/transport/telemetry_subscriber.h"
#include "support/curve_dealer.h"

using namespace heed;
using namespace std::chrono_literals;

namespace {
// A robot stand-in: answers each command with what it understood.
net::Reply echoHandler(const net::Command& c) {
  if (const auto* s = std::get_if<net::StartSkill>(&c.body); s && s->name == "Dance")
    return net::Reply::failure(c.id, net::ErrorCode::NotFound, "no skill named 'Dance'");
  net::Reply r = net::Reply::success(c.id);
  r.message = net::describe(c.body);
  if (std::holds_alternative<net::GetConfig>(c.body))
    r.config = net::Config{{{"interest", "Engine: interest\n"}},
                           {{"tracker.gate", "0.5"}},
                           {300, 300, 160, 120, 320, 240}};
  return r;
}
}  // namespace

class TestCommands : public QObject {
  Q_OBJECT
  net::CurveKeyPair server_, a_, b_, stranger_;

  net::CommandServerOptions serverOptions() {
    net::CommandServerOptions o;
    o.security.server = server_;
    o.security.authorized_keys = {a_.public_key, b_.public_key};
    return o;
  }
  // A raw DEALER speaking CURVE as console A, for bytes no CommandClient would send.
  zmq::socket_t rawDealer(zmq::context_t& ctx, const std::string& endpoint) {
    return test::curveDealer(ctx, endpoint, server_.public_key, a_, 5000);
  }
  net::CommandClientOptions clientOptions(const std::string& ep, const char* name,
                                          const net::CurveKeyPair& me) {
    net::CommandClientOptions o;
    o.endpoint = ep;
    o.name = name;
    o.timeout = 2000ms;
    o.retries = 3;
    o.heartbeat_interval = 100ms;
    o.security.server_public_key = server_.public_key;
    o.security.client = me;
    return o;
  }

 private slots:
  void initTestCase() {
    for (auto* k : {&server_, &a_, &b_, &stranger_}) {
      auto p = net::generateCurveKeyPair();
      QVERIFY(p.ok());
      *k = *p;
    }
  }

  void everyCommand_getsItsReply_andEveryConsoleSeesWhoIssuedIt() {
    net::TelemetryPublisherOptions po;
    po.security = serverOptions().security;
    auto pub = net::TelemetryPublisher::create(po);
    QVERIFY(pub.ok());
    auto server = net::CommandServer::create(serverOptions(), echoHandler, pub->get());
    QVERIFY2(server.ok(), server.ok() ? "" : server.message().c_str());
    net::TelemetrySubscriberOptions so;
    so.endpoint = (*pub)->endpoint();
    so.topics = {net::topics::kCommandNotice};
    so.security.server_public_key = server_.public_key;
    so.security.client = b_;
    auto notices = net::TelemetrySubscriber::create(so);
    QVERIFY(notices.ok());
    auto a = net::CommandClient::create(clientOptions((*server)->endpoint(), "console-a", a_));
    auto b = net::CommandClient::create(clientOptions((*server)->endpoint(), "console-b", b_));
    QVERIFY(a.ok() && b.ok());
    // The notice subscriber joins late (PUB/SUB): ping until a notice of ours arrives.
    QVERIFY(test::waitFor([&] {
      (void)(*a)->send(net::SetParameter{"probe", "1"});
      return (*notices)->receive(20ms).has_value();
    }));
    while ((*notices)->receive(50ms)) {
    }

    const std::vector<net::CommandBody> bodies = {
        net::StartSkill{"LookForPerson", {{"d_l", "2.0"}}},
        net::StopSkill{},
        net::EmergencyStop{true},
        net::SetFuzzySystem{"interest", "Engine: interest\n"},
        net::SetTerm{"interest", "distance", "near", {0, 0.5, 1}},
        net::SetParameter{"tracker.gate", "0.4"},
        net::GetConfig{},
        net::StartRecording{"run.mcap"},
        net::StopRecording{}};
    for (const auto& body : bodies) {
      auto r = (*a)->send(body);
      QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
      QVERIFY(r->ok());
      QCOMPARE(r->message, net::describe(body));
    }
    auto cfg = (*b)->send(net::GetConfig{});
    QVERIFY(cfg.ok() && cfg->config);
    QCOMPARE(cfg->config->parameters.at("tracker.gate"), std::string("0.5"));
    auto dance = (*b)->send(net::StartSkill{"Dance", {}});
    QVERIFY(dance.ok());
    QCOMPARE(dance->code, net::ErrorCode::NotFound);
    QCOMPARE(dance->message, std::string("no skill named 'Dance'"));
    auto ping = (*a)->send(net::Ping{1.0});
    QVERIFY(ping.ok() && ping->pong);
    QCOMPARE(ping->pong->echo_send_time, 1.0);

    std::vector<net::CommandNotice> seen;
    QVERIFY(test::waitFor([&] {
      while (auto m = (*notices)->receive(5ms))
        seen.push_back(*net::decodeCommandNotice(m->payload));
      return seen.size() == bodies.size() + 2;
    }));
    QCOMPARE(seen.front().client, std::string("console-a"));
    QCOMPARE(seen.front().command, std::string("StartSkill LookForPerson"));
    QCOMPARE(seen.back().client, std::string("console-b"));
    QCOMPARE(seen.back().code, int(net::ErrorCode::NotFound));
    QVERIFY(test::waitFor([&] { return (*server)->clients().size() == 2; }));
  }

  void heartbeats_bringTheLinkUp_withRttAndClockOffset() {
    auto server = net::CommandServer::create(serverOptions(), echoHandler);
    QVERIFY(server.ok());
    auto c = net::CommandClient::create(clientOptions((*server)->endpoint(), "console-a", a_));
    QVERIFY(c.ok());
    QVERIFY(
        test::waitFor([&] { return (*c)->link().up && (*c)->link().heartbeats_answered >= 3; }));
    const auto l = (*c)->link();
    QVERIFY(l.rtt_ms >= 0);
    QVERIFY2(std::abs(l.clock_offset_s) < 0.05, qPrintable(QString::number(l.clock_offset_s)));
    QVERIFY((*server)->stats().heartbeats >= 3);
    QVERIFY(test::waitFor([&] { return (*c)->link().server_heartbeats >= 2; }));  // both ways
    QVERIFY((*server)->stats().heartbeats_sent >= 2);
    server->reset();  // the robot goes away
    QVERIFY(test::waitFor([&] { return !(*c)->link().up; }));
  }

  void lazyPirate_retriesOnAFreshSocket_andGivesUpWithAMessage() {
    // Nothing listens on this port until later: the first try times out, a retry succeeds.
    auto probe = net::CommandServer::create(serverOptions(), echoHandler);
    QVERIFY(probe.ok());
    const std::string ep = (*probe)->endpoint();
    probe->reset();
    auto o = clientOptions(ep, "console-a", a_);
    o.timeout = 300ms;
    o.retries = 20;
    auto c = net::CommandClient::create(o);
    QVERIFY(c.ok());
    auto pending = std::async(std::launch::async, [&] { return (*c)->send(net::StopSkill{}); });
    QVERIFY(test::waitFor([&] { return (*c)->link().timeouts >= 1; }));
    auto o2 = serverOptions();
    o2.endpoint = ep;
    std::atomic<int> runs{0};
    auto server = net::CommandServer::create(o2, [&](const net::Command& cmd) {
      ++runs;
      return echoHandler(cmd);
    });
    QVERIFY2(server.ok(), server.ok() ? "" : server.message().c_str());
    auto r = pending.get();
    QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
    QVERIFY(r->ok());
    QVERIFY((*c)->link().reconnects >= 1);
    QCOMPARE(runs.load(), 1);

    auto o3 = clientOptions(ep, "console-b", b_);
    server->reset();
    o3.timeout = 100ms;
    o3.retries = 2;
    auto lonely = net::CommandClient::create(o3);
    auto fail = (*lonely)->send(net::Ping{});
    QVERIFY(!fail.ok());
    QVERIFY2(QString::fromStdString(fail.message()).contains("after 2 tries"),
             fail.message().c_str());
  }

  void retriedCommand_runsOnce() {
    std::atomic<int> runs{0};
    auto server = net::CommandServer::create(serverOptions(), [&](const net::Command& c) {
      ++runs;
      return echoHandler(c);
    });
    QVERIFY(server.ok());
    zmq::context_t ctx;
    zmq::socket_t d(ctx, zmq::socket_type::dealer);
    d.set(zmq::sockopt::linger, 0);
    d.set(zmq::sockopt::curve_serverkey, server_.public_key);
    d.set(zmq::sockopt::curve_publickey, a_.public_key);
    d.set(zmq::sockopt::curve_secretkey, a_.secret_key);
    d.connect((*server)->endpoint());
    const std::string cmd = net::encodeCommand({77, "raw", net::EmergencyStop{true}});
    for (int i = 0; i < 2; ++i) {
      d.send(zmq::buffer(cmd));
      std::optional<net::Reply> r;
      while (!r || r->heartbeat) {  // the server's own heartbeats may come in between
        zmq::message_t m;
        QVERIFY(d.recv(m));
        auto d2 = net::decodeReply(m.to_string());
        QVERIFY(d2.ok());
        r = *d2;
      }
      QCOMPARE(r->id, std::uint64_t(77));
    }
    QCOMPARE(runs.load(), 1);
    QCOMPARE((*server)->stats().duplicates, std::uint64_t(1));
  }

  void malformedCommand_isAnsweredWithAnError_andOversizedIsRefused() {
    auto server = net::CommandServer::create(serverOptions(), echoHandler);
    QVERIFY(server.ok());
    zmq::context_t ctx;
    auto dealer = [&] { return rawDealer(ctx, (*server)->endpoint()); };
    auto d = dealer();
    d.send(zmq::buffer(std::string("\x08\x01 this is not a command")));
    zmq::message_t m;
    QVERIFY(d.recv(m));
    auto r = net::decodeReply(m.to_string());
    QVERIFY(r.ok());
    QVERIFY(r->code == net::ErrorCode::Malformed || r->code == net::ErrorCode::VersionMismatch);
    QVERIFY(!r->message.empty());
    QCOMPARE((*server)->stats().malformed, std::uint64_t(1));

    // 100 MB: the client refuses to send it...
    auto c = net::CommandClient::create(clientOptions((*server)->endpoint(), "console-a", a_));
    QVERIFY(c.ok());
    const std::string huge(100u << 20, 'x');
    auto big = (*c)->send(net::SetFuzzySystem{"interest", huge});
    QVERIFY(!big.ok());
    QVERIFY2(QString::fromStdString(big.message()).contains("exceeds"), big.message().c_str());
    // ...and the server drops a peer that sends it anyway (ZMQ_MAXMSGSIZE), then goes on.
    auto raw = dealer();
    raw.set(zmq::sockopt::rcvtimeo, 300);
    raw.send(zmq::buffer(net::encodeCommand({1, "raw", net::SetFuzzySystem{"x", huge}})));
    zmq::message_t none;
    QVERIFY(!raw.recv(none));
    auto ok = (*c)->send(net::Ping{2.0});
    QVERIFY2(ok.ok() && ok->ok(), ok.ok() ? "" : ok.message().c_str());
  }

  // A console of another protocol version gets an explicit VersionMismatch naming both
  // versions, not a timeout; the server goes on serving the others.
  void otherProtocolVersion_getsVersionMismatch() {
    auto server = net::CommandServer::create(serverOptions(), echoHandler);
    QVERIFY(server.ok());
    zmq::context_t ctx;
    zmq::socket_t d = rawDealer(ctx, (*server)->endpoint());
    // Command{protocol_version = kProtocolVersion + 1, id = 1, client = "old", get_config = {}}.
    const char version = static_cast<char>(net::kProtocolVersion + 1);
    const std::string cmd{'\x08', version, '\x10', '\x01', '\x1a', '\x03',
                          'o',    'l',     'd',    '\x82', '\x01', '\x00'};
    d.send(zmq::buffer(cmd));
    zmq::message_t m;
    QVERIFY(d.recv(m));
    auto r = net::decodeReply(m.to_string());
    QVERIFY(r.ok());
    QCOMPARE(r->code, net::ErrorCode::VersionMismatch);
    QVERIFY2(r->message.find(std::to_string(net::kProtocolVersion + 1)) != std::string::npos,
             r->message.c_str());
    auto c = net::CommandClient::create(clientOptions((*server)->endpoint(), "console-a", a_));
    QVERIFY(c.ok());
    auto ok = (*c)->send(net::Ping{2.0});
    QVERIFY2(ok.ok() && ok->ok(), ok.ok() ? "" : ok.message().c_str());
  }

  void unknownClientKey_isRejected() {
    auto server = net::CommandServer::create(serverOptions(), echoHandler);
    QVERIFY(server.ok());
    auto o = clientOptions((*server)->endpoint(), "intruder", stranger_);
    o.timeout = 200ms;
    o.retries = 2;
    auto c = net::CommandClient::create(o);
    QVERIFY(c.ok());
    auto r = (*c)->send(net::EmergencyStop{false});
    QVERIFY(!r.ok());
    QVERIFY((*server)->stats().rejected_clients >= 1);
    QCOMPARE((*server)->stats().commands, std::uint64_t(0));
    QVERIFY(!(*c)->link().up);
  }

  void authorizedKeysFile_isRead_andBadLinesNamed() {
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/clients").toStdString();
    {
      std::ofstream f(path);
      f << "# consoles\n" << a_.public_key << " console-a\n";
    }
    auto keys = net::loadAuthorizedKeys(path);
    QVERIFY(keys.ok());
    QCOMPARE(keys->size(), std::size_t(1));
    auto o = serverOptions();
    o.security.authorized_keys.clear();
    o.security.authorized_keys_file = path;
    auto server = net::CommandServer::create(o, echoHandler);
    QVERIFY(server.ok());
    auto c = net::CommandClient::create(clientOptions((*server)->endpoint(), "console-a", a_));
    auto r = (*c)->send(net::Ping{});
    QVERIFY(r.ok() && r->ok());
    {
      std::ofstream f(path, std::ios::app);
      f << "not-a-key\n";
    }
    auto bad = net::loadAuthorizedKeys(path);
    QVERIFY(!bad.ok());
    QVERIFY2(QString::fromStdString(bad.message()).contains(":3:"), bad.message().c_str());
    const std::string kp = (dir.path() + "/robot.key").toStdString();
    QVERIFY(net::saveKeyPair(kp, server_).ok());
    auto loaded = net::loadKeyPair(kp);
    QVERIFY(loaded.ok());
    QCOMPARE(loaded->secret_key, server_.secret_key);
    QCOMPARE(net::loadAuthorizedKeys(kp + ".pub")->front(), server_.public_key);
  }

  void handlerThatThrows_isAnInternalError_andDestroyAfterwardsIsClean() {
    auto server = net::CommandServer::create(
        serverOptions(),
        [](const net::Command&) -> net::Reply { throw std::runtime_error("motor driver gone"); });
    QVERIFY(server.ok());
    auto c = net::CommandClient::create(clientOptions((*server)->endpoint(), "console-a", a_));
    auto r = (*c)->send(net::StartSkill{"FacePerson", {}});
    QVERIFY(r.ok());
    QCOMPARE(r->code, net::ErrorCode::Internal);
    QVERIFY(QString::fromStdString(r->message).contains("motor driver gone"));
    c->reset();
    server->reset();
  }

  // Issue 13: the client used to be destroyed under a running send(); now it is shut down
  // while the send waits, and destroyed only after that send has returned.
  void shutdown_whileASendWaits_sendReturnsShutDown() {
    auto probe = net::CommandServer::create(serverOptions(), echoHandler);
    const std::string ep = (*probe)->endpoint();
    probe->reset();  // nobody answers: the send below waits for its 60 s timeout
    auto o = clientOptions(ep, "console-a", a_);
    o.timeout = 60000ms;
    auto c = net::CommandClient::create(o);
    QVERIFY(c.ok());
    net::CommandClient& client = **c;
    auto pending = std::async(std::launch::async, [&] { return client.send(net::Ping{}); });
    // The command is on the wire, so the send is waiting for its reply.
    QVERIFY(test::waitFor([&] { return client.link().commands_sent >= 1; }));
    std::thread stopper([&] { client.shutdown(); });
    auto r = pending.get();
    stopper.join();
    QVERIFY(!r.ok());
    QVERIFY2(QString::fromStdString(r.message()).contains("shut down"), r.message().c_str());
    auto after = client.send(net::Ping{});
    QVERIFY(!after.ok());
    QVERIFY2(QString::fromStdString(after.message()).contains("shut down"),
             after.message().c_str());
    client.shutdown();  // idempotent
    c->reset();         // no call is inside the client any more
  }

  void createDestroy_thousandCycles() {
    for (int i = 0; i < 1000; ++i) {
      auto server = net::CommandServer::create(serverOptions(), echoHandler);
      QVERIFY(server.ok());
      auto c = net::CommandClient::create(clientOptions((*server)->endpoint(), "console-a", a_));
      QVERIFY(c.ok());
      if (i % 100 == 0) QVERIFY((*c)->send(net::Ping{}).ok());
    }
  }
};

QTEST_APPLESS_MAIN(TestCommands)
#include "tst_commands.moc"
