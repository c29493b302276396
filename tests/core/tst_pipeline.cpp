// PerceptionPipeline end to end on rendered scenes: RGB-D and stereo (320×240, 640×480)
// frames of a person give one candidate where the person stands, a walking person becomes a
// confirmed track with an interest, the map follows the PTU pan, two pipelines run side by
// side independently, and the buffer-reusing call gives the same result.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "core/geometry/frames.h"
#include "core/pipeline/perception_pipeline.h"
#include "perception_scene.h"
#include "support/resources.h"

using namespace heed::core;

namespace {
constexpr double kPi = std::numbers::pi;

PerceptionOptions quickOptions() {
  PerceptionOptions o;
  o.interest_file = heed::test::interestFll();
  o.verify_faces = false;          // rendered heads carry no face
  o.tracker.require_face = false;  // so a track is confirmed at once
  return o;
}

SensorFrame rgbdFrame(const std::vector<heed::test::Shape>& scene, double stamp,
                      const PtuAngles& ptu = {}, int w = 640, int h = 480) {
  SensorFrame f;
  f.kind = FrameKind::Rgbd;
  f.stamp = stamp;
  f.ptu = ptu;
  f.rgbd.intrinsics = heed::test::intrinsics(w, h);
  CameraMount m;
  heed::test::render(scene, f.rgbd.intrinsics, cameraToBase(m, ptu), f.depth, f.color);
  return f;
}

SensorFrame stereoFrame(const std::vector<heed::test::Shape>& scene, int w, int h) {
  SensorFrame f;
  f.kind = FrameKind::Stereo;
  f.stereo.left = heed::test::intrinsics(w, h);
  f.stereo.baseline = 0.12;
  f.stereo.doffs = 0;
  CameraMount m;
  const Eigen::Isometry3d left = cameraToBase(m, {});
  const Eigen::Isometry3d right = left * Eigen::Translation3d(f.stereo.baseline, 0, 0);
  cv::Mat d;
  heed::test::render(scene, f.stereo.left, left, d, f.left, true);
  heed::test::render(scene, f.stereo.left, right, d, f.right, true);
  return f;
}

std::vector<heed::test::Shape> withFloor(std::vector<heed::test::Shape> s) {
  s.push_back(heed::test::box(0.3, -4, -0.05, 8, 4, 0.0, {90, 110, 100}));
  return s;
}
}  // namespace

class TestPipeline : public QObject {
  Q_OBJECT
 private slots:
  void rgbd_person_oneCandidateWherePersonStands() {
    auto p = PerceptionPipeline::create(quickOptions());
    QVERIFY2(p.ok(), p.ok() ? "" : p.message().c_str());
    auto r = p->process(rgbdFrame(withFloor(heed::test::person(3.0, 0.5, 1.75, {40, 40, 200})), 0));
    QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
    QCOMPARE(r->candidates.size(), size_t(1));
    QVERIFY((r->candidates[0].base - Eigen::Vector2d(3.0, 0.5)).norm() < 0.1);
    QCOMPARE(r->maps.occupancy.size(), cv::Size(200, 200));
    QVERIFY(r->timings.projection > 0 && r->timings.total >= r->timings.projection);
    QCOMPARE(r->timings.stereo, 0.0);
  }

  void stereo_bothSizes_personFoundFromDisparity_data() {
    QTest::addColumn<int>("w");
    QTest::addColumn<int>("h");
    QTest::newRow("320x240") << 320 << 240;
    QTest::newRow("640x480") << 640 << 480;
  }
  void stereo_bothSizes_personFoundFromDisparity() {
    QFETCH(int, w);
    QFETCH(int, h);
    auto o = quickOptions();
    o.stereo.num_disparities = w >= 640 ? 64 : 32;
    auto p = PerceptionPipeline::create(o);
    QVERIFY(p.ok());
    // A textured back wall 7 m away (beyond the map): stereo needs texture everywhere, a
    // uniform void would let SGBM smear the person's disparity sideways.
    auto scene = withFloor(heed::test::person(2.5, -0.3, 1.75, {40, 160, 40}));
    scene.push_back(heed::test::box(7.0, -8, 0, 7.2, 8, 4, {150, 140, 130}));
    const SensorFrame f = stereoFrame(scene, w, h);
    auto r = p->process(f);
    QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
    for (const auto& c : r->candidates)
      qInfo("%dx%d stereo: candidate (%.2f, %.2f) OR %.3f HR %.2f L %.3f", w, h, c.base.x(),
            c.base.y(), c.occupancy_region, c.height_region, c.likelihood);
    QCOMPARE(r->candidates.size(), size_t(1));
    QVERIFY((r->candidates[0].base - Eigen::Vector2d(2.5, -0.3)).norm() < 0.25);
    QVERIFY(std::abs(r->candidates[0].height_region - 1.75) < 0.1);
    QVERIFY(r->timings.stereo > 0);
    QCOMPARE(p->depth().size(), cv::Size(w, h));
  }

  void walkingPerson_becomesConfirmedTrackWithInterest() {
    auto p = PerceptionPipeline::create(quickOptions());
    QVERIFY(p.ok());
    int detected = 0;
    PerceptionResult last;
    for (int i = 0; i < 10; ++i) {
      const double y = 0.6 - 0.04 * i;  // 0.4 m/s to the right at 10 Hz
      auto r = p->process(rgbdFrame(heed::test::person(2.5, y, 1.75, {40, 40, 200}), 0.1 * i));
      QVERIFY(r.ok());
      for (const auto& e : r->events) detected += e.type == TrackEventType::PersonDetected;
      last = *r;
    }
    QCOMPARE(detected, 1);
    QCOMPARE(last.tracks.size(), size_t(1));
    const Track& t = last.tracks[0];
    QVERIFY(t.matched);
    QVERIFY((t.base - Eigen::Vector2d(2.5, 0.24)).norm() < 0.2);
    QCOMPARE(last.interest.size(), size_t(1));
    QVERIFY(last.interest[0].interest >= 0 && last.interest[0].interest <= 1);
    QVERIFY(std::abs(last.interest[0].distance - t.base.norm()) < 1e-9);
  }

  void ptuPanned_mapFollowsTheCamera() {
    // The person stands 60° to the left, 3 m away: outside the default x ∈ [0, 6],
    // y ∈ [−3, 3] base_link box's forward sector, inside the camera's once it pans.
    auto p = PerceptionPipeline::create(quickOptions());
    QVERIFY(p.ok());
    const double a = 60 * kPi / 180;
    const Eigen::Vector2d at(3 * std::cos(a), 3 * std::sin(a));
    auto r =
        p->process(rgbdFrame(heed::test::person(at.x(), at.y(), 1.75, {40, 40, 200}), 0, {a, 0}));
    QVERIFY(r.ok());
    QCOMPARE(r->candidates.size(), size_t(1));
    QVERIFY((r->candidates[0].base - at).norm() < 0.2);
    QVERIFY(std::abs(r->maps.grid.yaw - a) < 1e-9);
    // Pan to the right, negative: same.
    const Eigen::Vector2d right(3 * std::cos(-a), 3 * std::sin(-a));
    auto r2 = p->process(
        rgbdFrame(heed::test::person(right.x(), right.y(), 1.75, {40, 40, 200}), 0.1, {-a, 0}));
    QVERIFY(r2.ok() && r2->candidates.size() == 1);
    QVERIFY((r2->candidates[0].base - right).norm() < 0.2);
  }

  void twoPipelines_sideBySide_areIndependent() {
    auto a = PerceptionPipeline::create(quickOptions());
    auto b = PerceptionPipeline::create(quickOptions());
    auto alone = PerceptionPipeline::create(quickOptions());
    QVERIFY(a.ok() && b.ok() && alone.ok());
    const auto scene_a = heed::test::person(2.5, 0.5, 1.75, {40, 40, 200});
    const auto scene_b = heed::test::person(3.5, -1.0, 1.65, {40, 200, 40});
    for (int i = 0; i < 3; ++i) {
      auto ra = a->process(rgbdFrame(scene_a, 0.1 * i));
      auto rb = b->process(rgbdFrame(scene_b, 0.1 * i));
      auto rs = alone->process(rgbdFrame(scene_a, 0.1 * i));
      QVERIFY(ra.ok() && rb.ok() && rs.ok());
      QCOMPARE(ra->candidates.size(), rs->candidates.size());
      QCOMPARE(ra->candidates[0].base, rs->candidates[0].base);
      QCOMPARE(ra->tracks.size(), size_t(1));
      QCOMPARE(rb->tracks.size(), size_t(1));
      QVERIFY((rb->tracks[0].base - Eigen::Vector2d(3.5, -1.0)).norm() < 0.25);
    }
  }

  void reusingCall_givesTheSameResult() {
    auto a = PerceptionPipeline::create(quickOptions());
    auto b = PerceptionPipeline::create(quickOptions());
    const auto f = rgbdFrame(heed::test::person(2.5, 0.5, 1.75, {40, 40, 200}), 0);
    PerceptionResult out;
    for (int i = 0; i < 3; ++i) {
      SensorFrame fi = f;
      fi.stamp = 0.1 * i;
      auto fresh = a->process(fi);
      QVERIFY(fresh.ok());
      QVERIFY(b->process(fi, out).ok());
      QCOMPARE(out.candidates.size(), fresh->candidates.size());
      QCOMPARE(out.candidates[0].base, fresh->candidates[0].base);
      QCOMPARE(out.candidates[0].color.bins, fresh->candidates[0].color.bins);
      QCOMPARE(cv::norm(out.maps.likelihood, fresh->maps.likelihood, cv::NORM_INF), 0.0);
      QCOMPARE(out.frame, static_cast<long>(i));
    }
  }
};

QTEST_APPLESS_MAIN(TestPipeline)
#include "tst_pipeline.moc"
