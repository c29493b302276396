// Telemetry over real ZeroMQ on 127.0.0.1 with CURVE: every telemetry message arrives intact,
// sequence gaps are counted, unknown client keys are refused, plaintext only on loopback.
#include <QtTest>

#include <atomic>
#include <future>
#include <thread>

#include <zmq.hpp>

#include "net/codec/perception_codec.h"
#include "net/codec/sensor_codec.h"
#include "net/codec/telemetry_codec.h"
#include "net/net_fixtures.h"
#include "net/net_wait.h"
#include "net/protocol.h"
#include "net/transport/telemetry_publisher.h"
#include "net/transport/telemetry_subscriber.h"

using namespace heed;
using namespace std::chrono_literals;

namespace {

// A publisher that is not heed's (plaintext, loopback), for bytes heed would never send.
zmq::socket_t foreignPublisher(zmq::context_t& ctx) {
  zmq::socket_t raw(ctx, zmq::socket_type::pub);
  raw.set(zmq::sockopt::linger, 0);
  raw.bind("tcp://127.0.0.1:*");
  return raw;
}

net::TelemetrySubscriberOptions plaintextSubscriber(zmq::socket_t& publisher) {
  net::TelemetrySubscriberOptions so;
  so.endpoint = publisher.get(zmq::sockopt::last_endpoint);
  so.security.curve = false;
  so.security.allow_plaintext_on_loopback = true;
  return so;
}

}  // namespace

class TestTelemetry : public QObject {
  Q_OBJECT
  net::CurveKeyPair server_, client_, stranger_;

  net::TelemetryPublisherOptions pubOptions() {
    net::TelemetryPublisherOptions o;
    o.security.server = server_;
    o.security.authorized_keys = {client_.public_key};
    return o;
  }
  net::TelemetrySubscriberOptions subOptions(const std::string& endpoint,
                                             const net::CurveKeyPair& me) {
    net::TelemetrySubscriberOptions o;
    o.endpoint = endpoint;
    o.security.server_public_key = server_.public_key;
    o.security.client = me;
    return o;
  }
  // Publishes heartbeats until the subscriber has one (PUB/SUB joins late), then drains.
  static bool join(net::TelemetryPublisher& p, net::TelemetrySubscriber& s) {
    const bool ok = test::waitFor([&] {
      p.publish(net::topics::kHeartbeat, net::encodeHeartbeat({"robot", 1, 0, 0}, 1));
      return s.receive(5ms).has_value();
    });
    while (s.receive(50ms)) {
    }
    return ok;
  }

 private slots:
  void initTestCase() {
    auto a = net::generateCurveKeyPair(), b = net::generateCurveKeyPair(),
         c = net::generateCurveKeyPair();
    QVERIFY2(a.ok() && b.ok() && c.ok(), "CURVE not available");
    server_ = *a;
    client_ = *b;
    stranger_ = *c;
  }

  void everyTelemetryMessage_arrivesIntact_overCurveTcp() {
    auto pub = net::TelemetryPublisher::create(pubOptions());
    QVERIFY2(pub.ok(), pub.ok() ? "" : pub.message().c_str());
    QVERIFY(QString::fromStdString((*pub)->endpoint()).startsWith("tcp://127.0.0.1:"));
    auto sub = net::TelemetrySubscriber::create(subOptions((*pub)->endpoint(), client_));
    QVERIFY2(sub.ok(), sub.ok() ? "" : sub.message().c_str());
    QVERIFY(join(**pub, **sub));

    const auto frame = test::stereoFrame(5.0);
    const auto result = test::perceptionResult(3, 5.0);
    net::RobotState rs;
    rs.active_skill = "FacePerson";
    rs.sonar = {1, 2};
    const std::vector<std::pair<const char*, std::string>> sent = {
        {net::topics::kSensorFrame, *net::encodeSensorFrame(frame)},
        {net::topics::kPerception, net::encodePerception(result)},
        {net::topics::kMaps, net::encodePlanViewMaps(result.maps, 5.0, 3)},
        {net::topics::kFaces, net::encodeFaceCrops(result.faces, 5.0, 3)},
        {net::topics::kImage, *net::encodeCameraImage(frame.left, 5.0, 3)},
        {net::topics::kRobotState, net::encodeRobotState(rs)},
        {net::topics::kEvent, net::encodeEvent({5, "tracker", "PersonLost", "lost 11", 11, {}})},
        {net::topics::kLog, net::encodeLog({5, net::LogLevel::Error, "boom", "x", "", 0})},
        {net::topics::kHeartbeat, net::encodeHeartbeat({"robot", 5, 0, 0}, 5)},
        {net::topics::kStats,
         net::encodeStats({5, {{"heed/maps", 15, 1, 2, 3, 4, 5, 6}}, 30, 1, 2, 0, 0})},
        {net::topics::kCommandNotice,
         net::encodeCommandNotice({5, "console-b", 4, "StopSkill", 0, ""})}};
    for (const auto& [topic, bytes] : sent) QVERIFY((*pub)->publish(topic, bytes));
    std::map<std::string, net::TelemetryMessage> got;
    QVERIFY(test::waitFor([&] {
      while (auto m = (*sub)->receive(5ms)) got[m->topic] = *m;
      return got.size() == sent.size();
    }));
    for (const auto& [topic, m] : got) {
      QVERIFY2(m.info.sequence >= 1, topic.c_str());
      QVERIFY(m.info.publish_time > 0);
      QCOMPARE(m.info.protocol_version, net::kProtocolVersion);
    }
    auto f = net::decodeSensorFrame(got[net::topics::kSensorFrame].payload);
    QVERIFY(f.ok());
    QCOMPARE(cv::norm(f->left, frame.left, cv::NORM_INF), 0.0);
    auto p = net::decodePerception(got[net::topics::kPerception].payload);
    QVERIFY(p.ok());
    QCOMPARE(p->frame, 3L);
    QVERIFY(p->tracks[1].P == result.tracks[1].P);
    QCOMPARE(got[net::topics::kPerception].info.frame, 3L);
    QVERIFY(net::decodePlanViewMaps(got[net::topics::kMaps].payload).ok());
    QCOMPARE(net::decodeFaceCrops(got[net::topics::kFaces].payload)->size(), std::size_t(1));
    QCOMPARE(net::decodeCameraImage(got[net::topics::kImage].payload)->bgr.cols, 160);
    QCOMPARE(net::decodeRobotState(got[net::topics::kRobotState].payload)->active_skill,
             std::string("FacePerson"));
    QCOMPARE(net::decodeEvent(got[net::topics::kEvent].payload)->track_id, 11);
    QCOMPARE(net::decodeLog(got[net::topics::kLog].payload)->message, std::string("boom"));
    QCOMPARE(net::decodeHeartbeat(got[net::topics::kHeartbeat].payload)->sender,
             std::string("robot"));
    QCOMPARE(net::decodeStats(got[net::topics::kStats].payload)->streams[0].sequence_gaps,
             std::uint64_t(4));
    QCOMPARE(net::decodeCommandNotice(got[net::topics::kCommandNotice].payload)->client,
             std::string("console-b"));
    const auto st = (*pub)->stats();
    QCOMPARE(st.topics.at(net::topics::kPerception).sent, std::uint64_t(1));
  }

  void slowSubscriber_losesMessages_andCountsTheGaps() {
    auto o = pubOptions();
    o.send_hwm = 1;
    auto pub = net::TelemetryPublisher::create(o);
    QVERIFY(pub.ok());
    std::promise<void> release;
    std::shared_future<void> released = release.get_future().share();
    struct Releaser {  // the subscriber's thread must never stay blocked, even on failure
      std::promise<void>& p;
      bool done = false;
      void operator()() {
        if (!done) {
          done = true;
          p.set_value();
        }
      }
      ~Releaser() { (*this)(); }
    } releaser{release};
    std::atomic<bool> blocked{false};
    auto so = subOptions((*pub)->endpoint(), client_);
    so.receive_hwm = 1;
    so.topics = {net::topics::kLog};
    std::atomic<std::uint64_t> last_seq{0}, first_seq{0};
    so.on_message = [&](const net::TelemetryMessage& m) {
      last_seq = m.info.sequence;
      if (!first_seq) first_seq = m.info.sequence;
      if (!blocked.exchange(true)) released.wait();  // a stalled console
    };
    auto sub = net::TelemetrySubscriber::create(so);
    QVERIFY(sub.ok());
    const std::string big =
        net::encodeLog({1, net::LogLevel::Info, std::string(20000, 'x'), "", "", 0});
    QVERIFY(test::waitFor([&] {
      (*pub)->publish(net::topics::kLog, big);
      return blocked.load();
    }));
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 2000; ++i) (*pub)->publish(net::topics::kLog, big);  // never blocks
    const double publish_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    releaser();
    const std::uint64_t sent = (*pub)->stats().topics.at(net::topics::kLog).sent;
    const auto t1 = std::chrono::steady_clock::now();
    QVERIFY(test::waitFor([&] {
      (*pub)->publish(net::topics::kLog, big);
      return last_seq > sent;
    }));
    const auto s = (*sub)->stats().topics.at(net::topics::kLog);
    QVERIFY2(s.gaps > 0, "a stalled subscriber with HWM 1 should have lost messages");
    QCOMPARE(s.received + s.gaps + first_seq - 1, std::uint64_t(last_seq.load()));
    const double recover_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    qInfo(
        "2000 publishes to a stalled console took %.1f ms; a fresh message arrived %.2f s "
        "after the release",
        publish_s * 1e3, recover_s);
  }

  void unknownClientKey_isRefused() {
    auto pub = net::TelemetryPublisher::create(pubOptions());
    QVERIFY(pub.ok());
    auto good = net::TelemetrySubscriber::create(subOptions((*pub)->endpoint(), client_));
    auto bad = net::TelemetrySubscriber::create(subOptions((*pub)->endpoint(), stranger_));
    QVERIFY(good.ok() && bad.ok());
    QVERIFY(join(**pub, **good));
    QVERIFY(test::waitFor([&] { return (*pub)->stats().rejected_clients > 0; }));
    for (int i = 0; i < 20; ++i) (*pub)->publish(net::topics::kLog, net::encodeLog({}));
    QVERIFY(test::waitFor([&] {
      return (*good)->stats().topics.count(net::topics::kLog) &&
             (*good)->stats().topics.at(net::topics::kLog).received == 20;
    }));
    QVERIFY(!(*bad)->receive(0ms).has_value());
    QVERIFY((*bad)->stats().topics.empty());
  }

  void plaintext_onlyOnLoopbackAndWhenAsked() {
    net::TelemetryPublisherOptions o;
    o.security.curve = false;
    auto refused = net::TelemetryPublisher::create(o);
    QVERIFY(!refused.ok());
    QVERIFY2(QString::fromStdString(refused.message()).contains("plaintext was not asked for"),
             refused.message().c_str());
    o.security.allow_plaintext_on_loopback = true;
    o.endpoint = "tcp://0.0.0.0:0";
    auto wide = net::TelemetryPublisher::create(o);
    QVERIFY(!wide.ok());
    QVERIFY(QString::fromStdString(wide.message()).contains("only allowed on loopback"));
    o.endpoint = "tcp://127.0.0.1:0";
    auto pub = net::TelemetryPublisher::create(o);
    QVERIFY2(pub.ok(), pub.ok() ? "" : pub.message().c_str());
    net::TelemetrySubscriberOptions so;
    so.endpoint = (*pub)->endpoint();
    so.security.curve = false;
    so.security.allow_plaintext_on_loopback = true;
    auto sub = net::TelemetrySubscriber::create(so);
    QVERIFY(sub.ok());
    QVERIFY(join(**pub, **sub));
  }

  void malformedAndOversizedMessages_areCountedAndSkipped() {
    // A foreign publisher (plaintext, loopback) sends junk; the subscriber counts and goes on.
    zmq::context_t ctx;
    zmq::socket_t raw = foreignPublisher(ctx);
    net::TelemetrySubscriberOptions so = plaintextSubscriber(raw);
    so.max_message_size = 1 << 20;
    auto sub = net::TelemetrySubscriber::create(so);
    QVERIFY(sub.ok());
    const std::string good = net::encodeLog({1, net::LogLevel::Info, "fine", "", "", 0});
    QVERIFY(test::waitFor([&] {
      raw.send(zmq::buffer(std::string("heed/log")), zmq::send_flags::sndmore);
      raw.send(zmq::buffer(good));
      return (*sub)->receive(5ms).has_value();
    }));
    raw.send(zmq::buffer(std::string("heed/log")));  // no payload frame
    raw.send(zmq::buffer(std::string("heed/log")), zmq::send_flags::sndmore);
    raw.send(zmq::buffer(std::string("\xff\xff\xff not protobuf")));
    raw.send(zmq::buffer(std::string("heed/log")), zmq::send_flags::sndmore);
    raw.send(zmq::buffer(good), zmq::send_flags::sndmore);
    raw.send(zmq::buffer(std::string("extra")));
    QVERIFY(test::waitFor([&] { return (*sub)->stats().malformed >= 3; }));
    // 100 MB is over the subscriber's limit: ZeroMQ drops that link, which then reconnects.
    const std::string huge(100u << 20, 'x');
    raw.send(zmq::buffer(std::string("heed/log")), zmq::send_flags::sndmore);
    raw.send(zmq::buffer(huge));
    bool got_good = false, got_huge = false;
    QVERIFY(test::waitFor([&] {
      raw.send(zmq::buffer(std::string("heed/log")), zmq::send_flags::sndmore);
      raw.send(zmq::buffer(good));
      while (auto m = (*sub)->receive(5ms)) {
        got_huge = got_huge || m->payload.size() >= huge.size();
        got_good = true;
      }
      return got_good;
    }));
    QVERIFY(!got_huge);
    // The drop is seen through ZeroMQ's socket monitor, which may report it after the first
    // good message of the new link has arrived (issue 13: this failed about once in 30 runs).
    QVERIFY(test::waitFor([&] { return (*sub)->stats().links_dropped >= 1; }));
  }

  // A robot of another protocol version: the subscriber says so explicitly (its stats carry
  // the publisher's version), instead of the client seeing nothing or garbage.
  void otherProtocolVersion_isReportedAsAMismatch() {
    zmq::context_t ctx;
    zmq::socket_t raw = foreignPublisher(ctx);
    net::TelemetrySubscriberOptions so = plaintextSubscriber(raw);
    auto sub = net::TelemetrySubscriber::create(so);
    QVERIFY(sub.ok());
    // A Log whose Header (field 1) says protocol_version (field 1) = kProtocolVersion + 1.
    const std::string future{'\x0a', '\x02', '\x08', static_cast<char>(net::kProtocolVersion + 1)};
    QVERIFY(test::waitFor([&] {
      raw.send(zmq::buffer(std::string("heed/log")), zmq::send_flags::sndmore);
      raw.send(zmq::buffer(future));
      return (*sub)->receive(5ms).has_value();
    }));
    const auto st = (*sub)->stats();
    QVERIFY(st.versionMismatch());
    QCOMPARE(st.publisher_protocol, net::kProtocolVersion + 1);
    QCOMPARE(st.malformed, std::uint64_t(0));
    // Messages of this client's own version count as no mismatch.
    auto same = net::TelemetrySubscriber::create(so);
    QVERIFY(same.ok());
    const std::string good = net::encodeLog({1, net::LogLevel::Info, "fine", "", "", 0});
    QVERIFY(test::waitFor([&] {
      raw.send(zmq::buffer(std::string("heed/log")), zmq::send_flags::sndmore);
      raw.send(zmq::buffer(good));
      return (*same)->receive(5ms).has_value();
    }));
    QCOMPARE((*same)->stats().publisher_protocol, net::kProtocolVersion);
  }

  void serverWithoutKeys_saysWhy() {
    net::TelemetryPublisherOptions o;
    o.security.server = server_;
    auto p = net::TelemetryPublisher::create(o);
    QVERIFY(!p.ok());
    QVERIFY(QString::fromStdString(p.message()).contains("no authorized client keys"));
  }

  // Destroying a subscriber whose thread is busy delivering a stream returns, and no
  // callback runs once the destructor has returned (the callback's captures may be gone).
  void destroyWhileReceiving_returnsPromptly() {
    auto pub = net::TelemetryPublisher::create(pubOptions());
    QVERIFY(pub.ok());
    std::atomic<int> calls{0};
    auto so = subOptions((*pub)->endpoint(), client_);
    so.on_message = [&](const net::TelemetryMessage&) {  // a console that takes ~2 ms a message
      const auto until = std::chrono::steady_clock::now() + 2ms;
      while (std::chrono::steady_clock::now() < until) {
      }
      ++calls;
    };
    auto sub = net::TelemetrySubscriber::create(so);
    QVERIFY(sub.ok());
    const std::string log = net::encodeLog({1, net::LogLevel::Info, "tick", "", "", 0});
    QVERIFY(test::waitFor([&] {
      (*pub)->publish(net::topics::kLog, log);
      return calls > 10;
    }));
    std::atomic<bool> stop{false};
    std::thread streamer([&] {
      while (!stop) (*pub)->publish(net::topics::kLog, log);
    });
    const int before = calls;
    QVERIFY(test::waitFor([&] { return calls > before + 10; }));  // mid-stream
    auto destroyed = std::async(std::launch::async, [&] { sub->reset(); });
    if (destroyed.wait_for(30s) != std::future_status::ready)  // waiting on would hang the suite
      qFatal("destroying a subscriber that is delivering messages did not return within 30 s");
    const int at_destroy = calls;
    for (int i = 0; i < 200; ++i) (*pub)->publish(net::topics::kLog, log);
    stop = true;
    streamer.join();
    QCOMPARE(calls.load(), at_destroy);
  }

  void createDestroy_thousandCycles() {
    for (int i = 0; i < 1000; ++i) {
      auto pub = net::TelemetryPublisher::create(pubOptions());
      QVERIFY(pub.ok());
      auto sub = net::TelemetrySubscriber::create(subOptions((*pub)->endpoint(), client_));
      QVERIFY(sub.ok());
      if (i % 100 == 0) (*pub)->publish(net::topics::kLog, net::encodeLog({}));
    }
  }
};

QTEST_APPLESS_MAIN(TestTelemetry)
#include "tst_telemetry.moc"
