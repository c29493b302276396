// The pipeline on the simulator's Table II scene: a confirmed person keeps being tracked
// while the cascade runs on them only every face_schedule.recheck_interval; with interval 0 it runs
// (and finds the face) on nearly every frame.
#include <QtTest>

#include <cmath>
#include <set>

#include "core/pipeline/perception_pipeline.h"
#include "robot/sim/sim_world.h"
#include "sim_scene.h"

using namespace heed;

namespace {
struct Run {
  int frames = 0;
  int faces_found = 0;       // frames in which the person's face was verified
  int frames_confirmed = 0;  // frames after the first face with a confirmed, matched track
  int frames_after_first = 0;
  std::set<int> confirmed_ids;
};

Run runFacesScene(double recheck_interval) {
  Run run;
  auto world_p = test::loadScenario("faces-at-distance", {{"d", "1.5"}, {"subject", "0"}}, 3);
  auto& world = *world_p;
  core::PerceptionOptions o = test::optionsFor(world);
  o.face_schedule.recheck_interval = recheck_interval;
  auto pipe = test::makePipeline(o);
  const double dt = 1.0 / world.scenario().camera.rate;
  bool seen = false;
  for (int i = 0; i < 45; ++i) {
    world.step(dt);
    auto frame = world.render();
    if (!frame) qFatal("%s", frame.message().c_str());
    auto res = pipe.process(frame->frame);
    if (!res) qFatal("%s", res.message().c_str());
    ++run.frames;
    if (!res->faces.empty()) {
      ++run.faces_found;
      seen = true;
    }
    if (seen) {
      ++run.frames_after_first;
      for (const auto& t : res->tracks)
        if (t.state == core::TrackState::Confirmed && t.matched) {
          ++run.frames_confirmed;
          run.confirmed_ids.insert(t.id);
          break;
        }
    }
  }
  return run;
}
}  // namespace

class TestPipelineFaceSchedule : public QObject {
  Q_OBJECT
 private slots:
  void everyFrame_findsTheFaceInMostFrames() {
    const Run r = runFacesScene(0.0);
    qInfo("interval 0: face in %d of %d frames", r.faces_found, r.frames);
    QVERIFY(r.faces_found >= r.frames * 8 / 10);
  }

  void recheckInterval_runsCascadeRarely_personStaysConfirmed() {
    const Run r = runFacesScene(0.5);
    qInfo("interval 0.5 s: face in %d of %d frames, confirmed in %d of %d after the first face",
          r.faces_found, r.frames, r.frames_confirmed, r.frames_after_first);
    QVERIFY(r.faces_found >= 1);
    // 45 frames at 15 Hz = 3 s: the cascade runs at most about twice a second.
    QVERIFY2(r.faces_found <= 8, "the cascade ran on a confirmed person every frame");
    QVERIFY(r.frames_confirmed >= r.frames_after_first * 9 / 10);
    QCOMPARE(r.confirmed_ids.size(), size_t(1));
  }

  // Five people walking about (the crowd scene) at 15 Hz for 4 s: with the default budget the
  // cascade runs at most once a frame and about face_schedule.max_per_second times a second;
  // without it, several people are due at once and it runs more.
  void crowd_faceBudget_boundsCascadeRuns() {
    auto count = [](bool budget) {
      auto world_p = test::loadScenario("crowd", {}, 5);
      auto& world = *world_p;
      core::PerceptionOptions o = test::optionsFor(world);
      if (!budget) {
        o.face_schedule.max_per_frame = 0;
        o.face_schedule.max_per_second = 0;
      }
      auto pipe = test::makePipeline(o);
      std::pair<int, int> total_and_max{0, 0};
      for (int i = 0; i < 60; ++i) {
        world.step(1.0 / 15);
        auto frame = world.render();
        if (!frame) qFatal("%s", frame.message().c_str());
        auto res = pipe.process(frame->frame);
        if (!res) qFatal("%s", res.message().c_str());
        total_and_max.first += res->face_checks;
        total_and_max.second = std::max(total_and_max.second, res->face_checks);
      }
      return total_and_max;
    };
    const auto [with, with_max] = count(true);
    const auto [without, without_max] = count(false);
    qInfo(
        "60 frames (4 s): cascade runs %d (max %d per frame) with the budget, %d (max %d) "
        "without",
        with, with_max, without, without_max);
    QVERIFY(with >= 4);          // faces are still looked for
    QVERIFY(with <= 4 * 4 + 1);  // 4 per second, one held in the bucket at the start
    QCOMPARE(with_max, 1);
    QVERIFY(without > with);
  }

  // A tentative person walking away from the robot (Track::approach −0.45 m/s) shows the back
  // of their head: their candidate is not checked, while one standing, or walking up, beside
  // them is; with away_speed 0 the rule is off. A second of frames, no budget, no checks
  // recorded (so every frame is due).
  void walkingAway_notChecked_standingAndApproachingAre() {
    const auto checks = [](double approach, double away_speed) {
      core::FaceCheckScheduleOptions o;
      o.away_speed = away_speed;
      o.max_per_frame = 0;
      o.max_per_second = 0;
      core::FaceCheckSchedule s(o);
      core::Track t;
      t.id = 7;
      t.x = Eigen::Vector4d(3.0, 0.0, -approach, 0.0);  // robot at the origin
      t.approach = approach;
      core::PersonCandidate c;
      c.odom = {3.0, 0.0};
      int n = 0;
      for (int k = 0; k < 15; ++k) {
        t.last_seen = k / 15.0;
        s.plan(k / 15.0, {c}, {t});
        for (size_t i : s.order()) n += s.next(i) == core::FaceCheckSchedule::Decision::Check;
      }
      return n;
    };
    const int away = checks(-0.45, 0.25), standing = checks(0.0, 0.25), toward = checks(0.45, 0.25),
              away_rule_off = checks(-0.45, 0.0);
    qInfo("checks in 1 s: walking away %d, standing %d, walking up %d, walking away (rule off) %d",
          away, standing, toward, away_rule_off);
    QCOMPARE(away, 0);
    QVERIFY(standing >= 3);
    QCOMPARE(toward, standing);
    QCOMPARE(away_rule_off, standing);
  }

  void budget_invalid_refusedWithReason() {
    core::PerceptionOptions rate, per_frame, backoff, away;
    rate.face_schedule.max_per_second = -1;
    per_frame.face_schedule.max_per_frame = -2;
    backoff.face_schedule.tentative_max_interval = std::nan("");
    away.face_schedule.away_speed = -0.1;
    for (const auto& [o, name] : {std::pair{&rate, "face_schedule.max_per_second"},
                                  std::pair{&per_frame, "face_schedule.max_per_frame"},
                                  std::pair{&backoff, "face_schedule.tentative_max_interval"},
                                  std::pair{&away, "face_schedule.away_speed"}}) {
      const auto s = o->validate();
      QVERIFY(!s.ok());
      QVERIFY2(s.message().find(name) != std::string::npos, s.message().c_str());
    }
  }

  void negativeInterval_refusedByValidate() {
    core::PerceptionOptions o;
    o.face_schedule.recheck_interval = -1;
    const auto s = o.validate();
    QVERIFY(!s.ok());
    QVERIFY(s.message().find("face_schedule.recheck_interval") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestPipelineFaceSchedule)
#include "tst_pipeline_face_schedule.moc"
