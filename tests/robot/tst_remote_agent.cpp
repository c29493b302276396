// An agent in a second process (multi-agent paper §2): the real Face Person skill runs here
// and sends its Activate / Fixate messages to "behaviour.fixate_point" as always; a proxy
// carries them over ZeroMQ (tcp, 127.0.0.1) to another process, where a Fixate Point
// behaviour drives that process's own simulated PTU and reports it back to "events". The
// PTU ends up where Fixate Point's own geometry says it must look at the person; the skill
// code is unchanged. Also: a host that is not there gives a link that counts, never blocks;
// a peer that sends bad bytes or bad addresses has them counted apart from messages for an
// agent that is not here.
#include <QtTest>

#include <QProcess>

#include <zmq.hpp>

#include <chrono>
#include <thread>

#include "../app/robot_process.h"
#include "core/geometry/frames.h"
#include "robot/agents/agent_runner.h"
#include "robot/agents/remote_agent.h"
#include "robot/behaviours/fixate_point.h"
#include "robot/skills/face_person.h"

using namespace heed;
using namespace heed::robot;

namespace {

// Keeps what it is sent (the uplinked reports and the skill's events).
class Collector final : public Agent {
 public:
  Collector() : Agent("Collector", {"events"}, 100.0, 1024) {}
  std::vector<AgentMessage> got;

 private:
  void handle(const AgentMessage& m) override { got.push_back(m); }
  void tick(double) override {}
};

// One confirmed person at (2, 1) in odom, head at 1.7 m.
std::shared_ptr<const core::PerceptionResult> personAt(double stamp) {
  auto r = std::make_shared<core::PerceptionResult>();
  r->stamp = stamp;
  core::Track t;
  t.id = 7;
  t.state = core::TrackState::Confirmed;
  t.x = Eigen::Vector4d(2.0, 1.0, 0, 0);
  t.base = {2.0, 1.0};
  t.height = 1.7;
  t.matched = true;
  r->tracks.push_back(t);
  return r;
}

}  // namespace

class TestRemoteAgent : public QObject {
  Q_OBJECT

 private slots:
  void faceSkill_drivesAFixateBehaviourInAnotherProcess() {
    QProcess host;
    host.start(QString(HEED_BINARY_DIR) + "/tests/robot_remote_agent_host",
               {QString(HEED_SOURCE_DIR) + "/resources/scenarios/face-person.scn"});
    QVERIFY(host.waitForStarted());
    QByteArray out;
    for (int i = 0; i < 300 && !out.contains("\n"); ++i) {
      host.waitForReadyRead(100);
      out += host.readAllStandardOutput();
    }
    const QString endpoint = test::lineValue(out, "agents");
    QVERIFY2(!endpoint.isEmpty(), (out + host.readAllStandardError()).constData());

    // The agents the link delivers to are made before the proxy, so that they outlive its
    // I/O thread (destroyed first, with the proxy).
    // They are registered before the link opens too: the host reports to "events" every
    // 50 ms from the start, and a report that comes before anyone offers the service is
    // counted undelivered.
    Facilitator here;
    FacePerson face;
    Collector events;
    SteppedRunner runner;
    for (Agent* a : {static_cast<Agent*>(&face), static_cast<Agent*>(&events)}) {
      QVERIFY(here.registerAgent(*a).ok());
      runner.add(*a);
    }
    auto proxy = RemoteAgentProxy::connect("FixatePoint", {"behaviour.fixate_point"},
                                           endpoint.toStdString(), here);
    QVERIFY2(proxy.ok(), proxy.ok() ? "" : proxy.message().c_str());
    QVERIFY(here.registerAgent(**proxy).ok());
    runner.add(**proxy);
    const auto t0 = std::chrono::steady_clock::now();
    auto now = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    AgentMessage seen;
    seen.type = msg::kPerception;
    seen.perception = personAt(now());
    QVERIFY(here.sendTo("FacePerson", seen));
    AgentMessage start;
    start.type = "Start";
    start.sender = "test";
    start.stamp = now();
    start.texts = {{"track_id", "7"}};
    QVERIFY(here.sendTo("FacePerson", start));

    // Expected: where Fixate Point looks at the head from the other process's robot pose.
    double error = 1e9;
    core::PtuAngles want, got;
    for (int i = 0; i < 1000 && error > 0.01; ++i) {  // up to 10 s
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (i % 6 == 0) {
        seen.perception = personAt(now());
        here.sendTo("FacePerson", seen);
      }
      runner.step(now());
      for (const AgentMessage& m : events.got) {
        if (m.text("type") != "PtuState") continue;
        const core::Pose2D pose{m.number("x", 0), m.number("y", 0), m.number("theta", 0)};
        const Eigen::Vector2d b = core::odomToBase2D(pose, {2.0, 1.0});
        want = fixateAngles(FixateGeometry{}, {b.x(), b.y(), 1.7}, 0.5, core::PtuLimits{});
        got = {m.number("pan", 0), m.number("tilt", 0)};
        error = std::abs(got.pan - want.pan);
      }
      events.got.clear();
    }
    qInfo("remote PTU pan %.4f rad, Fixate Point's own geometry %.4f rad", got.pan, want.pan);
    QCOMPARE(face.status(), SkillStatus::Running);
    QVERIFY2(error <= 0.01, qPrintable(QString("the remote PTU pans %1 rad, Fixate Point wants %2")
                                           .arg(got.pan)
                                           .arg(want.pan)));
    QVERIFY(std::abs(want.pan) > 0.3);  // it really turned (the person is 27° to the left)
    const auto link = (*proxy)->linkCounters();
    QVERIFY(link.sent >= 2);  // Activate and Fixate messages went over the link
    QVERIFY(link.received > 0);
    QCOMPARE(link.malformed, std::uint64_t(0));
    QCOMPARE(link.undelivered, std::uint64_t(0));
    host.kill();
    host.waitForFinished();
  }

  // A peer that sends bytes that do not decode, an address of no known form, and a good
  // message for an agent not here: two malformed and one undelivered, the good one delivered,
  // the link still up.
  void badPeer_malformedAndUndeliveredCountedApart() {
    zmq::context_t ctx(1);
    zmq::socket_t peer(ctx, zmq::socket_type::pair);
    peer.set(zmq::sockopt::linger, 0);
    peer.bind("tcp://127.0.0.1:*");
    Facilitator here;
    Collector events;
    QVERIFY(here.registerAgent(events).ok());
    auto proxy =
        RemoteAgentProxy::connect("FixatePoint", {}, peer.get(zmq::sockopt::last_endpoint), here);
    QVERIFY(proxy.ok());
    AgentMessage m;
    m.type = msg::kEvent;
    m.texts["type"] = "PtuState";
    const std::string good = encode(m);
    const std::pair<std::string, std::string> frames[] = {
        {"service:events", std::string("\xff\x01 not a message")},
        {"nowhere", good},
        {"name:NoSuchAgent", good},
        {"service:events", good}};
    for (const auto& [address, bytes] : frames) {
      peer.send(zmq::buffer(address), zmq::send_flags::sndmore);
      peer.send(zmq::buffer(bytes), zmq::send_flags::none);
    }
    QTRY_VERIFY_WITH_TIMEOUT((*proxy)->linkCounters().received == 1, 5000);
    const auto c = (*proxy)->linkCounters();
    QCOMPARE(c.malformed, std::uint64_t(2));
    QCOMPARE(c.undelivered, std::uint64_t(1));
    events.runOnce(0);
    QCOMPARE(int(events.got.size()), 1);
    QCOMPARE(events.got[0].text("type"), std::string("PtuState"));
  }

  void noHost_sendsAreQueuedAndCounted_neverBlock() {
    Facilitator here;
    auto proxy = RemoteAgentProxy::connect("FixatePoint", {"behaviour.fixate_point"},
                                           "tcp://127.0.0.1:1", here);
    QVERIFY(proxy.ok());  // ZeroMQ connects lazily: no peer is not an error yet
    QVERIFY(here.registerAgent(**proxy).ok());
    AgentMessage m;
    m.type = msg::kFixate;
    for (int i = 0; i < 600; ++i) {
      (void)here.sendTo("FixatePoint", m);  // the proxy's own inbox may fill: counted there
      (*proxy)->runOnce(0.01 * i);
    }
    QTRY_VERIFY_WITH_TIMEOUT((*proxy)->linkCounters().dropped > 0, 5000);
    QCOMPARE((*proxy)->linkCounters().sent, std::uint64_t(0));
    auto bad = RemoteAgentProxy::connect("X", {}, "not-an-endpoint", here);
    QVERIFY(!bad.ok());
    QVERIFY2(QString::fromStdString(bad.message()).contains("not-an-endpoint"),
             bad.message().c_str());
  }
};

QTEST_MAIN(TestRemoteAgent)
#include "tst_remote_agent.moc"
