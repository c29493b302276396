// Person candidates (SPEC §4) on synthetic scenes rendered by ray casting: a person-sized
// column gives one candidate at its centre, two columns 0.7 m apart give two, two people
// closer than ζ_R are told apart by their heads, a single person is never split, and thin
// or wall-like things give none.
#include <QtTest>

#include <cmath>

#include "core/geometry/frames.h"
#include "core/maps/candidate_detector.h"
#include "core/maps/plan_view_builder.h"
#include "perception_scene.h"

using namespace heed::core;
using heed::test::Shape;

namespace {
struct Run {
  std::vector<PersonCandidate> candidates;
  cv::Mat bgr;
  PinholeIntrinsics k;
  Eigen::Isometry3d cam;
};

Run detect(const std::vector<Shape>& scene, CandidateOptions co = {}, double cam_height = 1.0) {
  Run r;
  r.k = heed::test::intrinsics(640, 480);
  CameraMount m;
  m.height = cam_height;
  r.cam = cameraToBase(m, {});
  cv::Mat depth;
  heed::test::render(scene, r.k, r.cam, depth, r.bgr);
  auto b = PlanViewBuilder::create({});
  PlanViewMaps maps;
  if (!b->build(depth, 1.0, r.k, r.cam, 0, maps).ok()) return r;
  auto d = CandidateDetector::create(co);
  d->detect(maps, r.cam.translation().head<2>(), r.candidates);
  d->describe(r.bgr, depth, 1.0, b->pixelCells(), b->pixelHeights(), r.k, r.cam, r.candidates);
  return r;
}

std::vector<Shape> concat(std::vector<Shape> a, const std::vector<Shape>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

cv::Point project(const Run& r, const Eigen::Vector3d& base) {
  const Eigen::Vector3d p = r.cam.inverse() * base;
  return {static_cast<int>(r.k.fx * p.x() / p.z() + r.k.cx),
          static_cast<int>(r.k.fy * p.y() / p.z() + r.k.cy)};
}
constexpr double kCell = 0.03;
}  // namespace

class TestCandidates : public QObject {
  Q_OBJECT
 private slots:
  void personSizedColumn_oneCandidateAtItsCentre() {
    // 0.45 m wide, 0.25 m deep, 1.75 m tall, straight ahead: the camera sees its front face;
    // the O-weighted centroid lands there, and surface_offset (0.12 m) moves it back to the
    // column's centre (0.125 m behind the face), within one cell.
    const cv::Vec3b red(30, 30, 200);
    const Run r = detect({heed::test::box(3.0, -0.225, 0, 3.25, 0.225, 1.75, red)});
    QCOMPARE(r.candidates.size(), size_t(1));
    const auto& c = r.candidates[0];
    qInfo("column: candidate (%.3f, %.3f) OR %.3f m² HR %.3f L %.3f", c.base.x(), c.base.y(),
          c.occupancy_region, c.height_region, c.likelihood);
    QVERIFY(std::abs(c.base.y()) <= kCell);
    QVERIFY(std::abs(c.base.x() - 3.125) <= kCell);
    QVERIFY(std::abs(c.occupancy_region - 0.45 * 1.25) < 0.03);  // visible area above h_min
    QVERIFY(std::abs(c.height_region - 1.75) < 0.01);
    QVERIFY(std::abs(c.distance - 3.125) < 0.05);
    // Its image box holds the projected front face; its colour model is the box's colour.
    const cv::Point tl = project(r, {3.0, 0.2, 1.7}), br = project(r, {3.0, -0.2, 0.55});
    QVERIFY(c.bbox.contains(tl) && c.bbox.contains(br));
    QVERIFY(!c.color.empty());
    ColorModel pure;
    computeColorModel(cv::Mat(8, 8, CV_8UC3, cv::Scalar(red[0], red[1], red[2])), cv::Mat(), {},
                      pure);
    QVERIFY(bhattacharyya(c.color, pure) < 0.05);
  }

  void twoColumns_0_7mApart_giveTwoCandidates() {
    const Run r = detect({heed::test::box(3.0, 0.125, 0, 3.25, 0.575, 1.75),
                          heed::test::box(3.0, -0.575, 0, 3.25, -0.125, 1.75)});
    QCOMPARE(r.candidates.size(), size_t(2));
    std::vector<double> ys = {r.candidates[0].base.y(), r.candidates[1].base.y()};
    std::sort(ys.begin(), ys.end());
    QVERIFY(std::abs(ys[0] + 0.35) <= kCell && std::abs(ys[1] - 0.35) <= kCell);
  }

  void singlePerson_anywhere_isNeverSplit_data() {
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    QTest::addColumn<double>("height");
    QTest::newRow("2 m ahead") << 2.0 << 0.0 << 1.75;  // nearer, a level camera cuts the head
    QTest::newRow("3 m left") << 3.0 << 0.8 << 1.65;
    QTest::newRow("4.5 m right tall") << 4.5 << -1.2 << 1.90;
    QTest::newRow("5.5 m") << 5.5 << 0.3 << 1.60;
  }
  void singlePerson_anywhere_isNeverSplit() {
    QFETCH(double, x);
    QFETCH(double, y);
    QFETCH(double, height);
    const Run r = detect(heed::test::person(x, y, height, {200, 60, 60}));
    QCOMPARE(r.candidates.size(), size_t(1));
    const auto& c = r.candidates[0];
    // Near the axis of the 0.2 m-radius body (its visible-surface centroid lies π/4·0.2 m in
    // front of the axis, surface_offset moves it back by 0.12 m).
    const Eigen::Vector2d axis(x, y);
    QVERIFY2((c.base - axis).norm() < 0.1, qPrintable(QString("at %1 %2").arg(c.base.x()).arg(c.base.y())));
    QVERIFY(std::abs(c.height_region - height) < 0.03);
    QVERIFY2(c.head_sized, qPrintable(QString("head width %1").arg(c.head_width)));
    // The head ROI holds the projected head.
    QVERIFY(c.head_roi.contains(project(r, {x, y, height - 0.11})));
  }

  void twoPeople_0_38mApart_areToldApartByTheirHeads() {
    const auto scene = concat(heed::test::person(2.4, 0.19, 1.75, {200, 60, 60}),
                              heed::test::person(2.4, -0.19, 1.70, {60, 200, 60}));
    const Run r = detect(scene);
    CandidateOptions plain;
    plain.separate_heads = false;
    const Run merged = detect(scene, plain);
    qInfo("two people 0.38 m apart: %zu candidates with head peaks, %zu with the 0.6 m region "
          "alone", r.candidates.size(), merged.candidates.size());
    QCOMPARE(r.candidates.size(), size_t(2));
    QVERIFY(merged.candidates.size() < 2);
    for (double y : {0.19, -0.19}) {
      double best = 1e9;
      for (const auto& c : r.candidates) best = std::min(best, (c.base - Eigen::Vector2d(2.4, y)).norm());
      QVERIFY2(best < 0.15, qPrintable(QString("nearest candidate %1 m away").arg(best)));
    }
  }

  void thinPoleAndWall_giveNoCandidate() {
    const Run pole = detect({heed::test::cylinder(3.0, 0.0, 0.03, 0.0, 1.8)});
    QCOMPARE(pole.candidates.size(), size_t(0));
    const Run wall = detect({heed::test::box(4.0, -2.0, 0.0, 4.2, 2.0, 2.6)});
    QCOMPARE(wall.candidates.size(), size_t(0));
  }

  void theta_min_isAnOption() {
    const auto scene = heed::test::person(3.0, 0.0, 1.75, {200, 60, 60});
    CandidateOptions strict;
    strict.theta_min = 0.999;
    QCOMPARE(detect(scene, strict).candidates.size(), size_t(0));
    strict.theta_min = 1.5;
    QVERIFY(CandidateDetector::create(strict).message().find("theta_min") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestCandidates)
#include "tst_candidates.moc"
