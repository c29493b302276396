// The skills and the safety gate on the simulator, through the same RobotServer heed-robot
// runs (no network): Look For Person picks the person who wants to interact, skills pre-empt
// one another, bad starts are refused with a reason, the emergency stop brakes and latches,
// the watchdog stops the platform when perception stalls, and Interact walks through the
// paper's Fig. 7 in order.
#include <QtTest>

#include <atomic>

#include "robot/server/safety_gate.h"
#include "robot/skills/skill.h"
#include "robot_server_sim.h"

using namespace heed;

namespace {

const robot::sim::PersonTruth* nearestPerson(const robot::sim::WorldTruth& t,
                                             const Eigen::Vector2d& base) {
  const robot::sim::PersonTruth* best = nullptr;
  for (const auto& p : t.people)
    if (!best || (p.pos_base - base).norm() < (best->pos_base - base).norm()) best = &p;
  return best;
}

std::vector<std::string> phases(const std::vector<net::EventMessage>& events) {
  std::vector<std::string> out;
  for (const auto& e : events)
    if (e.type == "InteractPhase") out.push_back(e.text.substr(0, e.text.find(':')));
  return out;
}

}  // namespace

class TestSkills : public QObject {
  Q_OBJECT

 private slots:
  void lookForPerson_interestScenario_picksThePersonWhoWantsToInteract() {
    auto s = test::simServer("interest");
    QVERIFY(s->command(net::StartSkill{"LookForPerson", {}}).ok());
    QVERIFY2(s->runUntil(20, [&] { return s->sawEvent("PersonFound"); }), "no PersonFound in 20 s");
    int id = -1;
    for (const auto& e : s->events)
      if (e.type == "PersonFound") id = e.track_id;
    const core::Track* t = nullptr;
    for (const auto& tr : s->last.tracks)
      if (tr.id == id) t = &tr;
    QVERIFY(t);
    QVERIFY(t->base.norm() < 2.0);
    const auto* p = nearestPerson(s->truths.back(), t->base);
    QVERIFY(p && (p->pos_base - t->base).norm() < 0.5);
    QVERIFY2(p->wants_to_interact, qPrintable("found " + QString::fromStdString(p->name)));
    QVERIFY(s->sawEvent("SkillSucceeded"));
    QCOMPARE(s->server->activeSkill(), std::string());
  }

  // The PDetector's face-check schedule is a parameter of the running robot: a lower rate
  // spends fewer cascade runs from the next frame on; a value out of range is refused.
  void faceSchedule_setParameter_changesTheCascadeRate() {
    auto s = test::simServer("interest");
    const std::string key = "perception.face_schedule.max_per_second";
    s->run(4.0);
    const long at_default = s->face_checks;  // default: up to 4 per second
    QVERIFY(s->command(net::SetParameter{key, "0.5"}).ok());
    s->face_checks = 0;
    s->run(4.0);
    qInfo("cascade runs in 4 s: %ld at 4/s, %ld at 0.5/s", at_default, s->face_checks);
    QVERIFY2(at_default >= 6, qPrintable(QString::number(at_default)));
    QVERIFY2(s->face_checks <= 3,
             qPrintable(QString::number(s->face_checks)));  // 4 s × 0.5/s + 1 held
    const net::Reply bad = s->command(net::SetParameter{key, "-1"});
    QVERIFY(!bad.ok());
    QVERIFY2(bad.message.find(key) != std::string::npos ||
                 bad.message.find("outside") != std::string::npos,
             bad.message.c_str());
    QVERIFY(!s->command(net::SetParameter{"perception.face_schedule.max_per_frame", "1.5"}).ok());
    bool listed = false;
    const net::Reply cfg = s->command(net::GetConfig{});
    QVERIFY(cfg.ok());
    for (const auto& p : cfg.config->parameter_info) listed = listed || p.key == key;
    QVERIFY(listed);
  }

  void startSkill_whileAnotherRuns_preemptsIt() {
    auto s = test::simServer("interest");
    QVERIFY(s->command(net::StartSkill{"LookForPerson", {}}).ok());
    s->run(0.5);
    QVERIFY(s->command(net::StartSkill{"Interact", {}}).ok());
    s->run(0.5);
    QVERIFY(s->sawEvent("SkillPreempted"));
    QCOMPARE(s->server->activeSkill(), std::string("Interact"));
    QCOMPARE(s->server->skill("LookForPerson")->status(),
             robot::SkillStatus::Running);  // Interact's Look phase
    QVERIFY(s->command(net::StopSkill{}).ok());
    s->run(0.2);
    QCOMPARE(s->server->skill("Interact")->status(), robot::SkillStatus::Halted);
    QCOMPARE(s->server->skill("LookForPerson")->status(), robot::SkillStatus::Halted);
  }

  void startSkill_badInput_refusedWithReason_data() {
    QTest::addColumn<QString>("skill");
    QTest::addColumn<QString>("key");
    QTest::addColumn<QString>("value");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("says");
    QTest::newRow("unknown skill") << "Dance"
                                   << ""
                                   << "" << int(net::ErrorCode::NotFound) << "FollowPerson";
    QTest::newRow("out of range") << "FollowPerson"
                                  << "distance"
                                  << "0.1" << int(net::ErrorCode::InvalidArgument) << "outside";
    QTest::newRow("unknown parameter")
        << "LookForPerson"
        << "speed"
        << "1" << int(net::ErrorCode::InvalidArgument) << "speed_deg_s";
    QTest::newRow("not a number") << "LookForPerson"
                                  << "near"
                                  << "far" << int(net::ErrorCode::InvalidArgument)
                                  << "not a number";
  }

  void startSkill_badInput_refusedWithReason() {
    QFETCH(QString, skill);
    QFETCH(QString, key);
    QFETCH(QString, value);
    QFETCH(int, code);
    QFETCH(QString, says);
    auto s = test::simServer("interest");
    std::map<std::string, std::string> params;
    if (!key.isEmpty()) params[key.toStdString()] = value.toStdString();
    const net::Reply r = s->command(net::StartSkill{skill.toStdString(), params});
    QCOMPARE(int(r.code), code);
    QVERIFY2(QString::fromStdString(r.message).contains(says), r.message.c_str());
    QCOMPARE(s->server->activeSkill(), std::string());
    s->run(0.2);  // still running
    QVERIFY(s->last.frame > 0);
  }

  void emergencyStop_whileDriving_brakesHoldsAndLatches() {
    auto s = test::simServer("interest");
    robot::SafetyGate& gate = s->server->safety();
    QVERIFY(gate.platform().setVelocity(0.5, 0).ok());
    s->run(1.5);
    const double v0 = s->world->truth().robot_v;
    QVERIFY2(v0 > 0.45, qPrintable(QString("v = %1").arg(v0)));
    QVERIFY(s->command(net::EmergencyStop{true}).ok());
    const double cycle = 1.0 / 15;
    s->world->step(cycle);  // one control cycle
    const robot::PlatformLimits lim;
    const double v1 = s->world->truth().robot_v;
    QVERIFY2(v1 <= v0 - lim.emergency_decel * cycle + 1e-6,
             qPrintable(QString("%1 → %2 m/s in one cycle").arg(v0).arg(v1)));
    s->run(1.0);
    QVERIFY(std::abs(s->world->truth().robot_v) < 1e-6);
    QVERIFY(s->server->robotState(s->world->time()).emergency_stop);
    const auto start = s->command(net::StartSkill{"LookForPerson", {}});
    QCOMPARE(start.code, net::ErrorCode::Busy);
    QVERIFY2(QString::fromStdString(start.message).contains("emergency stop"),
             start.message.c_str());
    QVERIFY(!gate.platform().setVelocity(0.3, 0).ok());
    QVERIFY(!gate.ptu().setTarget({0.5, 0}).ok());
    QVERIFY(s->sawEvent("EmergencyStopEngaged"));
    QVERIFY(s->command(net::EmergencyStop{false}).ok());
    QVERIFY(!s->server->robotState(s->world->time()).emergency_stop);
    QVERIFY(s->command(net::StartSkill{"LookForPerson", {}}).ok());
  }

  void watchdog_perceptionStalls_stopsThePlatformUntilItRecovers() {
    auto opts = test::simServerOptions();
    auto dev =
        robot::simDevices(std::string(HEED_SOURCE_DIR) + "/resources/scenarios/interest.scn");
    QVERIFY(dev.ok());
    auto broken = std::make_shared<std::atomic<bool>>(false);
    dev->camera = [inner = dev->camera, broken]() -> core::Result<core::SensorFrame> {
      if (*broken) return core::makeError("camera unplugged");
      return inner();
    };
    auto world = dev->world;
    auto server = robot::RobotServer::create(std::move(*dev), opts);
    QVERIFY(server.ok());
    auto step = [&](double seconds) {
      for (double t = 0; t < seconds; t += 1.0 / 15) {
        (*server)->step(world->time());
        world->step(1.0 / 15);
      }
    };
    robot::SafetyGate& gate = (*server)->safety();
    QVERIFY(gate.platform().setVelocity(0.4, 0).ok());
    step(1.0);
    QVERIFY(world->truth().robot_v > 0.3);
    *broken = true;
    step(1.5);
    QVERIFY(gate.tripped());
    QVERIFY(std::abs(world->truth().robot_v) < 1e-6);
    const auto refused = gate.platform().setVelocity(0.4, 0);
    QVERIFY(!refused.ok());
    QVERIFY2(QString::fromStdString(refused.message()).contains("watchdog"),
             refused.message().c_str());
    bool named = false;
    for (const auto& d : (*server)->degraded())
      named |= d.find("camera unplugged") != std::string::npos;
    QVERIFY(named);
    *broken = false;
    step(0.5);
    QVERIFY(!gate.tripped());
    QVERIFY(gate.platform().setVelocity(0.4, 0).ok());
  }

  void interact_fig7_everyTransitionInOrder() {
    auto s = test::simServer("interact");
    QVERIFY(s->command(net::StartSkill{"Interact", {}}).ok());
    s->run(40);
    const auto got = phases(s->events);
    const std::vector<std::string> want = {"None -> Look", "Look -> Face", "Face -> Follow",
                                           "Follow -> Face", "-> Look"};
    size_t k = 0;
    for (const auto& p : got)
      if (k < want.size() && p.find(want[k]) != std::string::npos) ++k;
    QString seen;
    for (const auto& p : got) seen += QString::fromStdString(p) + "; ";
    QVERIFY2(k == want.size(), qPrintable("phases: " + seen));
    QCOMPARE(s->world->truth().collisions_total, 0);
  }
};

QTEST_APPLESS_MAIN(TestSkills)
#include "tst_skills.moc"
