// The fuzzy paper's candidate source (CandidateSource::Background) on the simulator's lab:
// it registers the empty room, then finds the person who walks in, only them; the background
// lives in odom, so driving after registration adds no objects; re-registering makes what
// stands still part of the room; bad options and a re-registration on the likelihood source
// are refused with the field named.
#include <QtTest>

#include <cmath>

#include "core/pipeline/perception_pipeline.h"
#include "robot/sim/sim_world.h"
#include "robot_server_sim.h"
#include "sim_scene.h"
#include "support/resources.h"

using namespace heed;

namespace {
constexpr double kGate = 0.5;  // m, as Tables I/II

// faces-at-distance at distance d with the person walking in `enter` seconds after start.
std::shared_ptr<robot::sim::SimWorld> delayedWorld(double d, double enter) {
  auto sc = robot::sim::loadScenario(
      std::string(HEED_SOURCE_DIR) + "/resources/scenarios/faces-at-distance.scn",
      {{"d", std::to_string(d)}, {"subject", "1"}});
  if (!sc) qFatal("%s", sc.message().c_str());
  for (auto& p : sc->people) p.start_time += enter;
  sc->duration += enter;
  auto w = robot::sim::SimWorld::create(*sc, 7);
  if (!w) qFatal("%s", w.message().c_str());
  return *w;
}

// Face checks on every frame (as Table II runs them), so that each frame says whether the
// head region of the object held the face.
core::PerceptionPipeline backgroundPipeline(const robot::sim::SimWorld& world, int frames = 12) {
  core::PerceptionOptions o = test::optionsFor(world);
  o.face_schedule.recheck_interval = 0;
  o.detector = core::CandidateSource::Background;
  o.background.registration_frames = frames;
  return test::makePipeline(o);
}

core::PerceptionResult step(robot::sim::SimWorld& world, core::PerceptionPipeline& pipe,
                            robot::sim::FrameTruth* truth = nullptr) {
  world.step(1.0 / world.scenario().camera.rate);
  auto frame = world.render();
  if (!frame) qFatal("%s", frame.message().c_str());
  auto res = pipe.process(frame->frame);
  if (!res) qFatal("%s", res.message().c_str());
  if (truth) *truth = frame->truth;
  return std::move(*res);
}

// Frames until `until` (s) in which someone is present, with a candidate within the gate of
// them, with candidates farther than it from everyone, and with a verified face.
struct Score {
  int frames = 0, hits = 0, stray = 0, faces = 0;
};
Score scoreUntil(robot::sim::SimWorld& world, core::PerceptionPipeline& pipe, double until) {
  Score s;
  robot::sim::FrameTruth t;
  while (world.time() < until) {
    const auto r = step(world, pipe, &t);
    bool present = false;
    for (const auto& p : t.world.people) present |= p.present;
    if (!present) continue;
    ++s.frames;
    bool hit = false;
    for (const auto& c : r.candidates) {
      bool near = false;
      for (const auto& p : t.world.people)
        if (p.present && (c.base - p.pos_base).norm() <= kGate) near = true;
      hit |= near;
      s.stray += !near;
    }
    s.hits += hit;
    s.faces += !r.faces.empty();
  }
  return s;
}
}  // namespace

class TestBackgroundDetector : public QObject {
  Q_OBJECT
 private slots:
  void registersTheRoom_thenFindsOnlyThePerson() {
    auto world = delayedWorld(2.5, 2.0);
    auto pipe = backgroundPipeline(*world);
    for (int i = 0; i < 12; ++i) {
      const auto r = step(*world, pipe);
      QVERIFY2(r.background_registering, "the first 12 frames register the background");
      QCOMPARE(r.candidates.size(), std::size_t(0));
    }
    // The empty room after registration: walls, tables, cupboard are all background.
    int empty_frames = 0, empty_candidates = 0;
    while (world->time() < 1.9) {
      const auto r = step(*world, pipe);
      QVERIFY(!r.background_registering);
      QCOMPARE(r.background_frames, 12);
      ++empty_frames;
      empty_candidates += static_cast<int>(r.candidates.size());
    }
    QVERIFY(empty_frames >= 5);
    QCOMPARE(empty_candidates, 0);
    // The person walks in: found within the gate, nothing else is.
    const auto [frames, hits, stray, faces] = scoreUntil(*world, pipe, 8.0);
    qInfo("person at 2.5 m: %d/%d frames with a candidate, %d stray candidates, %d with a face",
          hits, frames, stray, faces);
    QVERIFY(frames >= 80);
    QVERIFY2(hits >= frames * 95 / 100, "the person is a candidate in ≥ 95 % of frames");
    QVERIFY2(stray <= frames / 50, "at most one stray candidate in 50 frames");
    QVERIFY2(faces >= frames * 3 / 4, "the head region of the object holds the face");
  }

  void backgroundIsKeptInOdom_drivingAddsNoObjects() {
    auto world = delayedWorld(3.0, 6.0);
    auto pipe = backgroundPipeline(*world);
    for (int i = 0; i < 12; ++i) step(*world, pipe);
    // Drive 0.6 m towards the far wall (what is in view now was in view before).
    QVERIFY(world->commandVelocity(0.4, 0.0));
    int candidates = 0;
    while (world->time() < 2.3)
      candidates += static_cast<int>(step(*world, pipe).candidates.size());
    QVERIFY(world->commandVelocity(0.0, 0.0));
    const auto pose = world->odometry();
    qInfo("drove to x = %.2f m, %d candidates on the way", pose.pose.x, candidates);
    QVERIFY(pose.pose.x > 0.4);
    QCOMPARE(candidates, 0);
    // The person (3 m from where the robot started) is found where they are.
    const auto [frames, hits, stray, faces] = scoreUntil(*world, pipe, 10.0);
    QVERIFY(frames >= 30);
    QVERIFY2(hits >= frames * 9 / 10, qPrintable(QString("%1/%2").arg(hits).arg(frames)));
    qInfo("person at 2.4 m after driving: %d/%d frames with a candidate, %d stray, %d with a face",
          hits, frames, stray, faces);
    QVERIFY(stray <= frames / 50);
  }

  // Two people side by side, 0.28 m apart (centres) at 2.5 m: still two objects after the
  // closing, so each is one candidate within 0.3 m of where they stand.
  void twoPeopleSideBySide_areTwoCandidates() {
    const std::string dir = std::string(HEED_SOURCE_DIR) + "/resources/scenarios";
    const std::string text =
        "scenario side-by-side\nexperiment demo\nseed 5\nduration 8\ninclude lab.inc\n"
        "include people.inc\n"
        "camera mode=stereo width=320 height=240 hfov=60 baseline=0.12 noise=2 rate=15\n"
        "robot x=0 y=0 theta=0 tilt=10\n"
        "person L appearance=subject0 x=2.5 y=0.14 facing=180 start_time=2 look=yes\n"
        "waypoint x=2.5 y=0.14 pause=60 face=robot look=yes\n"
        "person R appearance=subject3 x=2.5 y=-0.14 facing=180 start_time=2 look=yes\n"
        "waypoint x=2.5 y=-0.14 pause=60 face=robot look=yes\n";
    auto sc = robot::sim::parseScenario(text, "side-by-side.scn", dir);
    QVERIFY2(sc.ok(), sc.ok() ? "" : sc.message().c_str());
    auto world = robot::sim::SimWorld::create(*sc, 5);
    QVERIFY2(world.ok(), world.ok() ? "" : world.message().c_str());
    auto pipe = backgroundPipeline(**world);
    for (int i = 0; i < 12; ++i) step(**world, pipe);
    int frames = 0, both = 0, stray = 0;
    robot::sim::FrameTruth t;
    while ((*world)->time() < 7.0) {
      const auto r = step(**world, pipe, &t);
      if (t.world.people.size() < 2 || !t.world.people[0].present) continue;
      ++frames;
      int found = 0;
      for (const auto& p : t.world.people) {
        int near = 0;
        for (const auto& c : r.candidates) near += (c.base - p.pos_base).norm() <= 0.3;
        found += near == 1;
      }
      both += found == 2;
      stray += std::max(0, static_cast<int>(r.candidates.size()) - 2);
    }
    qInfo("two people 0.28 m apart at 2.5 m: both found in %d/%d frames, %d extra candidates", both,
          frames, stray);
    QVERIFY(frames >= 60);
    QVERIFY2(both >= frames * 9 / 10, "each of the two is one candidate within 0.3 m");
    QVERIFY(stray <= frames / 50);
  }

  void reregistering_makesWhatStandsThereBackground() {
    auto world = delayedWorld(2.0, 0.0);
    auto pipe = backgroundPipeline(*world, 3);
    for (int i = 0; i < 3; ++i) step(*world, pipe);  // registered with the person in view
    QVERIFY(pipe.reregisterBackground());
    const auto r = step(*world, pipe);
    QVERIFY(r.background_registering);
    QCOMPARE(r.background_frames, 1);
    QCOMPARE(r.candidates.size(), std::size_t(0));

    core::PerceptionOptions lo = test::optionsFor(*world);
    auto likelihood = test::makePipeline(lo);
    const auto s = likelihood.reregisterBackground();
    QVERIFY(!s);
    QVERIFY2(s.message().find("likelihood") != std::string::npos, s.message().c_str());
  }

  // heed-robot --detector background: the robot server registers over its first frames, and
  // SetParameter perception.background.register=1 registers again; the likelihood source
  // refuses it and says how to get the background source.
  void robotServer_registersAgainOnCommand() {
    auto o = test::simServerOptions();
    o.perception.detector = core::CandidateSource::Background;
    o.perception.background.registration_frames = 5;
    auto s = test::simServer("faces-at-distance", {{"d", "2"}}, 3, o);
    s->runUntil(2.0,
                [&] { return s->last.background_frames >= 5 && !s->last.background_registering; });
    QCOMPARE(s->last.background_frames, 5);
    QVERIFY(!s->last.background_registering);
    const std::string key = "perception.background.register";
    QVERIFY(s->command(net::SetParameter{key, "1"}).ok());
    QVERIFY(s->runUntil(1.0, [&] { return s->last.background_registering; }));
    QVERIFY(s->last.background_frames <= 2);
    QVERIFY(!s->command(net::SetParameter{key, "0"}).ok());

    auto plain = test::simServer("faces-at-distance", {{"d", "2"}}, 3);
    const net::Reply r = plain->command(net::SetParameter{key, "1"});
    QVERIFY(!r.ok());
    QVERIFY2(r.message.find("--detector background") != std::string::npos, r.message.c_str());
  }

  void badOptions_nameTheField() {
    core::PerceptionOptions o;
    o.interest_file = test::resourcePath("fuzzy/interest.fll");
    o.detector = core::CandidateSource::Background;
    o.background.cell = 0.0005;
    auto p = core::PerceptionPipeline::create(o);
    QVERIFY(!p);
    QVERIFY2(p.message().find("options.background") != std::string::npos, p.message().c_str());
    QVERIFY2(p.message().find("cell") != std::string::npos, p.message().c_str());
    o.background = {};
    o.background.extent = 45;
    p = core::PerceptionPipeline::create(o);
    QVERIFY(!p);
    QVERIFY2(p.message().find("cells per side") != std::string::npos, p.message().c_str());
    o.background = {};
    o.background.h_max = 0.4;
    p = core::PerceptionPipeline::create(o);
    QVERIFY(!p);
    QVERIFY2(p.message().find("h_max") != std::string::npos, p.message().c_str());
    core::CandidateSource s;
    QVERIFY(core::parseCandidateSource("background", s) && s == core::CandidateSource::Background);
    QVERIFY(!core::parseCandidateSource("Background ", s));
  }
};

QTEST_GUILESS_MAIN(TestBackgroundDetector)
#include "tst_background_detector.moc"
