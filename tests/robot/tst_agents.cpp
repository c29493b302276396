// Agents, the Facilitator and the runners: messages cross process boundaries intact, inboxes
// are bounded and count what they drop, a step delivers what it produces, and on threads a
// slow agent does not hold up another.
#include <QtTest>

#include <atomic>
#include <future>

#include "../net/net_wait.h"
#include "robot/agents/agent_runner.h"
#include "robot/agents/facilitator.h"

using namespace heed;
using robot::AgentMessage;

namespace {

class Recorder final : public robot::Agent {
 public:
  Recorder(std::string name, std::vector<std::string> services, double rate = 10, size_t cap = 64)
      : Agent(std::move(name), std::move(services), rate, cap) {}
  std::vector<AgentMessage> got;
  std::atomic<int> ticks{0};
  std::function<void(double)> on_tick;
  std::function<void(const AgentMessage&)> on_message;
  int forward(const std::string& service, AgentMessage m) { return sendTo(service, std::move(m)); }

 private:
  void handle(const AgentMessage& m) override {
    got.push_back(m);
    if (on_message) on_message(m);
  }
  void tick(double now) override {
    ++ticks;
    if (on_tick) on_tick(now);
  }
};

AgentMessage note(const std::string& type, double stamp = 0) {
  AgentMessage m;
  m.type = type;
  m.stamp = stamp;
  return m;
}

}  // namespace

class TestAgents : public QObject {
  Q_OBJECT

 private slots:
  void encode_roundTrip_keepsEveryField() {
    AgentMessage m = note("Fixate", 12.5);
    m.sender = "FacePerson";
    m.numbers = {{"x", 1.25}, {"y", -3.5}, {"z", 1.75}};
    m.texts = {{"why", "person 4"}, {"empty", ""}};
    auto back = robot::decodeAgentMessage(robot::encode(m));
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    QCOMPARE(back->type, m.type);
    QCOMPARE(back->sender, m.sender);
    QCOMPARE(back->stamp, m.stamp);
    QVERIFY(back->numbers == m.numbers);
    QVERIFY(back->texts == m.texts);
  }

  void decode_cutOrHostile_refusedWithReason() {
    AgentMessage m = note("Approach");
    m.numbers = {{"x", 1}};
    const std::string bytes = robot::encode(m);
    for (size_t n = 0; n < bytes.size(); ++n) {
      auto r = robot::decodeAgentMessage(std::string_view(bytes.data(), n));
      QVERIFY2(!r.ok(), qPrintable(QString("a message cut at %1 bytes was accepted").arg(n)));
    }
    std::string huge = bytes.substr(0, 4) + std::string("\xff\xff\xff\x7f", 4);
    auto r = robot::decodeAgentMessage(huge);
    QVERIFY(!r.ok());
    QVERIFY2(QString::fromStdString(r.message()).contains("claims"), r.message().c_str());
  }

  void facilitator_lookupByService_andDuplicateNameRefused() {
    robot::Facilitator f;
    Recorder a("A", {"perception", "skill"}), b("B", {"skill"}), a2("A", {"x"});
    QVERIFY(f.registerAgent(a).ok());
    QVERIFY(f.registerAgent(b).ok());
    auto dup = f.registerAgent(a2);
    QVERIFY(!dup.ok());
    QVERIFY(QString::fromStdString(dup.message()).contains("already registered"));
    QCOMPARE(f.lookup("skill"), (std::vector<std::string>{"A", "B"}));
    QCOMPARE(f.lookup("perception"), (std::vector<std::string>{"A"}));
    QVERIFY(f.lookup("nothing").empty());
    QCOMPARE(f.sendToService("skill", note("Hello")), 2);
    f.deregisterAgent("A");
    QCOMPARE(f.lookup("skill"), (std::vector<std::string>{"B"}));
    QVERIFY(!f.sendTo("A", note("Hello")));
  }

  void inbox_full_dropsAndCounts() {
    Recorder a("A", {}, 10, 3);
    for (int i = 0; i < 5; ++i) a.post(note("M"));
    const auto c = a.counters();
    QCOMPARE(c.received, 3u);
    QCOMPARE(c.dropped, 2u);
    a.runOnce(0);
    QCOMPARE(a.got.size(), size_t(3));
    QVERIFY(a.post(note("M")));  // room again
  }

  void steppedRunner_messagesProducedInAStep_deliveredInTheSameStep() {
    robot::Facilitator f;
    Recorder first("First", {"a"}), second("Second", {"b"});
    robot::SteppedRunner run;
    for (auto* a : {&second, &first}) {  // the receiver of the first hop runs before its sender
      QVERIFY(f.registerAgent(*a).ok());
      run.add(*a);
    }
    first.on_tick = [&](double now) { first.forward("b", note("Ping", now)); };
    second.on_message = [&](const AgentMessage& m) {
      if (m.type == "Ping") second.forward("a", note("Pong", m.stamp));
    };
    run.step(1.0);
    QCOMPARE(second.got.size(), size_t(1));
    QCOMPARE(first.got.size(), size_t(1));
    QCOMPARE(first.got[0].type, std::string("Pong"));
  }

  void agent_rate_ticksOncePerPeriod() {
    Recorder a("A", {}, 10);
    for (int i = 0; i <= 100; ++i) a.runOnce(i * 0.01);  // 1 s in 10 ms steps
    QCOMPARE(a.ticks.load(), 10 + 1);                    // t = 0, 0.1, …, 1.0
    QVERIFY(!a.setRate(0).ok());
    QVERIFY(!a.setRate(1e6).ok());
  }

  void agent_throwingTick_countedNotFatal() {
    Recorder a("A", {}, 10);
    a.on_tick = [](double) { throw std::runtime_error("sensor unplugged"); };
    a.runOnce(0);
    const auto c = a.counters();
    QCOMPARE(c.errors, 1u);
    QCOMPARE(c.last_error, std::string("sensor unplugged"));
  }

  void threadedRunner_slowAgent_doesNotStallAnother() {
    robot::Facilitator f;
    Recorder slow("Slow", {}, 50), fast("Fast", {}, 50);
    std::promise<void> release;
    std::shared_future<void> gate = release.get_future().share();
    std::atomic<bool> slow_inside{false};
    slow.on_tick = [&](double) {
      slow_inside = true;
      gate.wait();  // blocked until the test lets it go
    };
    const auto t0 = std::chrono::steady_clock::now();
    robot::ThreadedRunner run([t0] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    });
    run.add(slow);
    run.add(fast);
    run.start();
    QVERIFY(test::waitFor([&] { return slow_inside.load(); }));
    const int before = fast.ticks.load();
    QVERIFY2(test::waitFor([&] { return fast.ticks.load() >= before + 10; }),
             "the fast agent stopped ticking while the slow one was blocked");
    QCOMPARE(slow.ticks.load(), 1);
    release.set_value();
    run.stop();
  }
};

QTEST_APPLESS_MAIN(TestAgents)
#include "tst_agents.moc"
