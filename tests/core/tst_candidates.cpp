// Person candidates (core/README.md §4) on synthetic scenes rendered by ray casting: a person-sized
// column gives one candidate at its centre, two columns 0.7 m apart give two, two people
// closer than ζ_R are told apart by their heads, a single person is never split (also close
// to a camera tilted up at them, which sees only their upper body; a split that left neither
// side a person is undone), the head is measured on
// the head and not on stray points beside it, and thin or wall-like things give none.
#include <QtTest>

#include <cmath>
#include <functional>
#include <numbers>

#include "core/candidates/candidate_detector.h"
#include "core/candidates/map_candidate_detector.h"
#include "core/geometry/frames.h"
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

// `spoil`, if set, edits the rendered depth (CV_32FC1, 0 = no depth) before the maps are built.
Run detect(const std::vector<Shape>& scene, CandidateOptions co = {}, double cam_height = 1.0,
           double tilt = 0, int width = 640,
           const std::function<void(cv::Mat&, const Run&)>& spoil = {}) {
  Run r;
  r.k = heed::test::intrinsics(width, width * 3 / 4);
  CameraMount m;
  m.height = cam_height;
  PtuAngles ptu;
  ptu.tilt = tilt;
  r.cam = cameraToBase(m, ptu);
  cv::Mat depth;
  heed::test::render(scene, r.k, r.cam, depth, r.bgr);
  if (spoil) spoil(depth, r);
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
    QVERIFY2((c.base - axis).norm() < 0.1,
             qPrintable(QString("at %1 %2").arg(c.base.x()).arg(c.base.y())));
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
    qInfo(
        "two people 0.38 m apart: %zu candidates with head peaks, %zu with the 0.6 m region "
        "alone",
        r.candidates.size(), merged.candidates.size());
    QCOMPARE(r.candidates.size(), size_t(2));
    QVERIFY(merged.candidates.size() < 2);
    for (double y : {0.19, -0.19}) {
      double best = 1e9;
      for (const auto& c : r.candidates)
        best = std::min(best, (c.base - Eigen::Vector2d(2.4, y)).norm());
      QVERIFY2(best < 0.15, qPrintable(QString("nearest candidate %1 m away").arg(best)));
    }
  }

  void upperBodyOnly_at1m_isOneCandidate_withVisibilityCorrection() {
    // The simulator's Table I set-up at 1 m: 320x240, the PTU tilted up 19.3° (atan 0.35/1)
    // so that the head is in view; the image's lower edge then meets the person's front at
    // ~0.95 m, so only 0.65 of the body's 1.25 m above h_min is seen.
    const double tilt = std::atan2(0.35, 1.0);
    const auto scene = heed::test::person(1.0, 0.05, 1.70, {200, 60, 60});
    CandidateOptions plain;
    plain.likelihood.visibility_correction = false;
    const Run seen = detect(scene, plain, 1.0, tilt, 320);
    const Run corrected = detect(scene, {}, 1.0, tilt, 320);
    const double or_seen = seen.candidates.empty() ? 0 : seen.candidates[0].occupancy_region;
    qInfo(
        "person at 1 m, camera tilted up: %zu candidate(s) without the visibility correction "
        "(OR %.3f m²), %zu with it",
        seen.candidates.size(), or_seen, corrected.candidates.size());
    QVERIFY(seen.candidates.empty() || seen.candidates[0].likelihood < 0.5);
    QCOMPARE(corrected.candidates.size(), size_t(1));
    const auto& c = corrected.candidates[0];
    QVERIFY2((c.base - Eigen::Vector2d(1.0, 0.05)).norm() < 0.1,
             qPrintable(QString("at %1 %2").arg(c.base.x()).arg(c.base.y())));
    QVERIFY(c.likelihood >= 0.6);
    // The corrected OR is what the whole body would show: within 25 % of the same person's
    // OR at 3 m, where the camera sees all of it.
    const Run far = detect(heed::test::person(3.0, 0.05, 1.70, {200, 60, 60}), {}, 1.0,
                           std::atan2(0.35, 3.0), 320);
    QCOMPARE(far.candidates.size(), size_t(1));
    const double ratio = c.occupancy_region / far.candidates[0].occupancy_region;
    QVERIFY2(ratio > 0.75 && ratio < 1.25, qPrintable(QString("OR ratio %1").arg(ratio)));
    QVERIFY2(c.head_sized, qPrintable(QString("head width %1").arg(c.head_width)));
  }

  void singlePerson_nearTiltedCamera_isNeverSplit_data() {
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    QTest::addColumn<double>("height");
    QTest::newRow("0.8 m") << 0.8 << 0.0 << 1.60;
    QTest::newRow("1 m left") << 1.0 << 0.3 << 1.88;
    QTest::newRow("1.5 m right") << 1.5 << -0.4 << 1.65;
  }
  void singlePerson_nearTiltedCamera_isNeverSplit() {
    QFETCH(double, x);
    QFETCH(double, y);
    QFETCH(double, height);
    const double tilt = std::min(20.0 * std::numbers::pi / 180, std::atan2(0.35, std::hypot(x, y)));
    const Run r = detect(heed::test::person(x, y, height, {60, 60, 200}), {}, 1.0, tilt, 320);
    QCOMPARE(r.candidates.size(), size_t(1));
    QVERIFY((r.candidates[0].base - Eigen::Vector2d(x, y)).norm() < 0.1);
  }

  void failedSplit_ofOnePerson_isRejoined() {
    // A dumped Table I miss at 1 m (subject 2, 1.88 m, side-on near the tilted camera), as
    // plan-view maps: the person's cells hold ~0.32 m² with the crown at 1.88 m; a solid
    // maximum of 1.59 m 0.35 m in front of it (their near arm) stands 0.5 m above the
    // saddle between, so it passes for a second head. The two heads shared the person's
    // cells and neither share made θ_min (L 0.38 and 0.30): no candidate. A split where
    // neither side is a person is undone (rejoin_failed_splits): one candidate, all the cells.
    PlanViewMaps maps;
    maps.grid.x_min = 0, maps.grid.x_max = 3, maps.grid.y_min = -1.5, maps.grid.y_max = 1.5;
    maps.occupancy = cv::Mat::zeros(maps.grid.rows(), maps.grid.cols(), CV_32FC1);
    maps.height = cv::Mat(maps.occupancy.size(), CV_32FC1, cv::Scalar(0.5));
    auto paint = [&](Eigen::Vector2d at, double radius, double top, double slope, double o) {
      for (int r = 0; r < maps.occupancy.rows; ++r)
        for (int c = 0; c < maps.occupancy.cols; ++c) {
          const double d = (maps.grid.cellCentre(r, c) - at).norm();
          if (d > radius) continue;
          maps.occupancy.at<float>(r, c) += static_cast<float>(o);
          maps.height.at<float>(r, c) =
              std::max<float>(maps.height.at<float>(r, c), static_cast<float>(top - slope * d));
        }
    };
    // Stereo sees the side facing the camera: most of the person's O lies on their near
    // surface, between the crown and the arm; the head's cells carry little of it.
    const Eigen::Vector2d crown(0.97, 0.10), front(0.84, 0.06), arm(0.65, -0.04);
    paint(crown, 0.09, 1.88, 1.5, 0.02 / 29);  // cells of a disk: ~π(r/δ)²
    paint(front, 0.12, 1.35, 0.0, 0.25 / 50);
    paint(arm, 0.06, 1.59, 0.5, 0.05 / 13);
    double total = 0;
    for (int r = 0; r < maps.occupancy.rows; ++r)
      for (int c = 0; c < maps.occupancy.cols; ++c) total += maps.occupancy.at<float>(r, c);
    auto run = [&](bool rejoin) {
      CandidateOptions o;
      o.rejoin_failed_splits = rejoin;
      auto d = MapCandidateDetector::create(o);
      PlanViewMaps m = maps;
      std::vector<PersonCandidate> out;
      d->detect(m, Eigen::Vector2d::Zero(), out);
      qInfo("rejoin %d: %zu head(s), %zu candidate(s)", rejoin, d->headPeaks().size(), out.size());
      for (const auto& c : out)
        qInfo("  (%.2f, %.2f) OR %.3f HR %.2f L %.2f", c.base.x(), c.base.y(), c.occupancy_region,
              c.height_region, c.likelihood);
      return out;
    };
    const auto kept = run(false);
    const auto rejoined = run(true);
    QCOMPARE(kept.size(), size_t(0));  // the miss, as dumped
    QCOMPARE(rejoined.size(), size_t(1));
    const auto& c = rejoined[0];
    QVERIFY2(std::abs(c.occupancy_region - total) < 1e-3,
             qPrintable(QString("OR %1 of %2").arg(c.occupancy_region).arg(total)));
    QVERIFY(std::abs(c.height_region - 1.88) < 0.02);
    QVERIFY(c.likelihood >= 0.4);
    // Two people side by side, each a person on their own, stay two (rule unchanged).
    PlanViewMaps two = maps;
    two.occupancy.setTo(0);
    two.height.setTo(0.5);
    maps = two;
    paint({2.0, 0.19}, 0.15, 1.75, 1.5, 0.45 / 81);
    paint({2.0, -0.19}, 0.15, 1.70, 1.5, 0.45 / 81);
    QCOMPARE(run(true).size(), size_t(2));
  }

  void farPerson_smearAboveTheHead_heightIsTheirs() {
    // At 5 m SGBM smears a person's disparity over the textureless wall above their head: points
    // at their depth, in their cells, up to the band's top (h_max 2.3 m). Made here by a thin
    // panel standing on the head. Such cells give no height (LikelihoodOptions::max_height):
    // HR is the person's, and the head is measured on the head, not on the panel.
    const double x = 5.0, y = 0.2, height = 1.68;
    auto scene = heed::test::person(x, y, height, {60, 160, 60});
    scene.push_back(heed::test::box(x - 0.12, y - 0.06, height - 0.02, x - 0.11, y + 0.06, 2.6,
                                    {150, 150, 150}));
    const Run r = detect(scene);
    CandidateOptions off;
    off.likelihood.max_height = 2.4;  // above h_max: every cell's top counts
    const Run plain = detect(scene, off);
    qInfo("person at 5 m under a smear: HR %.2f L %.2f head %.2f m; without the cap %zu cand.%s",
          r.candidates.empty() ? 0 : r.candidates[0].height_region,
          r.candidates.empty() ? 0 : r.candidates[0].likelihood,
          r.candidates.empty() ? 0 : r.candidates[0].head_width, plain.candidates.size(),
          plain.candidates.empty()
              ? ""
              : qPrintable(QString(", HR %1").arg(plain.candidates[0].height_region)));
    QCOMPARE(r.candidates.size(), size_t(1));
    const auto& c = r.candidates[0];
    QVERIFY2(std::abs(c.height_region - height) < 0.05,
             qPrintable(QString::number(c.height_region)));
    QVERIFY(c.head_sized);
    QVERIFY(plain.candidates.empty() || plain.candidates[0].height_region > 2.2);
  }

  void sparseHead_blackHair_isStillHeadSized() {
    // Stereo matches little on black hair: of the head band's pixels only the silhouette's
    // edge column and one pixel in six elsewhere keep a depth. The dense run around the
    // fullest column is then a column or two wide (under head_width_min = 0.10 m, so no face
    // check ran: Table II at 3 m, subject 1 with subject 2's face, 66.7 %); the run over the
    // columns holding any head point is the head (sparse_head_fallback).
    const double x = 3.0, y = 0.1, height = 1.60;
    const auto scene = heed::test::person(x, y, height, {200, 60, 60});
    auto spoil = [&](cv::Mat& depth, const Run& r) {
      const cv::Point top = project(r, {x, y, height}), low = project(r, {x, y, height - 0.2});
      int edge = -1;
      for (int v = top.y; v <= low.y; ++v)
        for (int u = 0; u < depth.cols; ++u) {
          float& z = depth.at<float>(v, u);
          if (z <= 0 || std::abs(z - x) > 0.3) continue;
          if (edge < 0) edge = u;  // the head's left silhouette
          if (u != edge && (u + v) % 6 != 0) z = 0;
        }
    };
    const Run r = detect(scene, {}, 1.0, 0, 320, spoil);
    CandidateOptions dense;
    dense.sparse_head_fallback = false;
    const Run d = detect(scene, dense, 1.0, 0, 320, spoil);
    QCOMPARE(r.candidates.size(), size_t(1));
    QCOMPARE(d.candidates.size(), size_t(1));
    qInfo("sparse head at 3 m: %.3f m wide (head-sized %d); dense run only %.3f m",
          r.candidates[0].head_width, r.candidates[0].head_sized, d.candidates[0].head_width);
    QVERIFY(!d.candidates[0].head_sized);  // the miss
    QVERIFY2(r.candidates[0].head_sized && r.candidates[0].head_width > 0.15,
             qPrintable(QString::number(r.candidates[0].head_width)));
  }

  void headWidth_ignoresStrayPointsBesideTheHead() {
    // Stray points in the head band (what stereo makes of a textureless wall behind a near
    // person): small specks around the head, inside the candidate's region. They are no
    // heads (not solid: min_head_occupancy), and the head is measured on the dense run of
    // columns near the height maximum only.
    const double x = 2.5, y = 0.0, height = 1.75;
    auto scene = heed::test::person(x, y, height, {200, 60, 60});
    for (double dy : {-0.28, -0.2, 0.17, 0.26})
      for (double dz : {0.06, 0.15})
        scene.push_back(heed::test::sphere(x - 0.15, y + dy, height - dz, 0.008));
    const Run r = detect(scene);
    QCOMPARE(r.candidates.size(), size_t(1));
    const auto& c = r.candidates[0];
    const cv::Point centre = project(r, {x, y, height - 0.05});
    qInfo(
        "head width with stray points beside the head: %.3f m, columns %d-%d rows %d-%d "
        "(head centre at %d, %d)",
        c.head_width, c.head_rect.x, c.head_rect.x + c.head_rect.width - 1, c.head_rect.y,
        c.head_rect.y + c.head_rect.height - 1, centre.x, centre.y);
    QVERIFY2(c.head_width > 0.15 && c.head_width < 0.3,
             qPrintable(QString("head width %1").arg(c.head_width)));
    QVERIFY(c.head_sized);
    // The measured columns are those of the head (radius 0.11 m): its projection's centre
    // lies in head_rect, the specks' columns do not.
    QVERIFY(c.head_rect.contains(centre));
    QVERIFY(!c.head_rect.contains(project(r, {x - 0.15, y - 0.2, height - 0.06})));
    // The specks are the candidate's points (its box spans them): a width taken over all of
    // its top points would be ≥ 0.45 m.
    QVERIFY(c.bbox.contains(project(r, {x - 0.15, y - 0.28, height - 0.06})));
    QVERIFY(c.bbox.contains(project(r, {x - 0.15, y + 0.17, height - 0.06})));
    // Were any maximum a head, the speck 0.3 m from the head would claim the person's cells
    // on its side: the candidate would lose them.
    CandidateOptions any;
    any.min_head_occupancy = 0;
    const Run loose = detect(scene, any);
    QVERIFY(!loose.candidates.empty());
    QVERIFY(!loose.candidates[0].bbox.contains(project(r, {x - 0.15, y + 0.17, height - 0.06})));
  }

  void headOptions_areValidated() {
    CandidateOptions o;
    o.head_reach = 0;
    QVERIFY(CandidateDetector::create(o).message().find("head_reach") != std::string::npos);
    o = {};
    o.head_column_fraction = 1.5;
    QVERIFY(CandidateDetector::create(o).message().find("head_column_fraction") !=
            std::string::npos);
    o = {};
    o.likelihood.min_visible_fraction = 0;
    QVERIFY(CandidateDetector::create(o).message().find("min_visible_fraction") !=
            std::string::npos);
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
