// Plan-view maps (core/README.md §3) and region operations (§4) on synthetic scenes of known size:
// exact per-pixel weights, the visible area of a box, heights, invalid depth, region
// sum / max equal to brute force for every region size, the lowest visible height of each
// cell's column, and the likelihood's visibility correction.
#include <QtTest>

#include <cmath>
#include <limits>
#include <random>

#include "core/geometry/frames.h"
#include "core/maps/likelihood_map.h"
#include "core/maps/plan_view_builder.h"
#include "core/maps/region_ops.h"
#include "perception_scene.h"

using namespace heed::core;

namespace {
Eigen::Isometry3d levelCamera(double height) {
  CameraMount m;
  m.height = height;
  return cameraToBase(m, {});
}
}  // namespace

class TestPlanViewMaps : public QObject {
  Q_OBJECT
 private slots:
  void grid_cellCentreAndToCell_roundTrip_withYaw() {
    PlanViewGeometry g;
    g.yaw = 0.6;
    QCOMPARE(g.rows(), 200);
    QCOMPARE(g.cols(), 200);
    for (int r : {0, 57, 199})
      for (int c : {0, 101, 199}) {
        const Eigen::Vector2d p = g.cellCentre(r, c);
        int rr = -1, cc = -1;
        QVERIFY(g.toCell(p, rr, cc));
        QCOMPARE(rr, r);
        QCOMPARE(cc, c);
      }
    g.yaw = 0;
    const Eigen::Vector2d p0 = g.cellCentre(0, 0);
    QVERIFY((p0 - Eigen::Vector2d(0.015, 2.985)).norm() < 1e-12);
    int r, c;
    QVERIFY(!g.toCell({-0.1, 0}, r, c));
  }

  void singlePixel_weighsZSquaredOverFxFy_inItsCell() {
    const auto k = heed::test::intrinsics(320, 240);
    cv::Mat depth(240, 320, CV_32FC1, cv::Scalar(0));
    // A pixel 20 rows above the centre row at 3.1 m: height 1.0 + 20·3.1/fy.
    depth.at<float>(100, 200) = 3.1f;
    auto b = PlanViewBuilder::create({});
    QVERIFY(b.ok());
    PlanViewMaps maps;
    const auto cam = levelCamera(1.0);
    QVERIFY(b->build(depth, 1.0, k, cam, 0, maps).ok());
    const Eigen::Vector3d p =
        cam * Eigen::Vector3d((200 - k.cx) * 3.1 / k.fx, (100 - k.cy) * 3.1 / k.fy, 3.1);
    int row, col;
    QVERIFY(maps.grid.toCell(p.head<2>(), row, col));
    QCOMPARE(maps.occupancy.at<float>(row, col), static_cast<float>(3.1 * 3.1 / (k.fx * k.fy)));
    QCOMPARE(maps.height.at<float>(row, col), static_cast<float>(p.z()));
    QCOMPARE(cv::countNonZero(maps.occupancy), 1);
    QCOMPARE(b->pixelCells().at<int>(100, 200), row * maps.grid.cols() + col);
    QCOMPARE(b->pixelCells().at<int>(0, 0), -1);
    // Empty cells hold h_min.
    QCOMPARE(maps.height.at<float>(0, 0), 0.5f);
  }

  void frontalBox_occupancyIsItsVisibleArea_heightIsItsTop() {
    const auto k = heed::test::intrinsics(640, 480);
    const auto cam = levelCamera(1.0);
    // 0.5 m wide, 0.1 m deep, 1.8 m tall box 3 m ahead: visible in [h_min, top] = 0.5 × 1.3.
    const std::vector<heed::test::Shape> scene = {heed::test::box(3.0, -0.25, 0, 3.1, 0.25, 1.8)};
    cv::Mat depth, bgr;
    heed::test::render(scene, k, cam, depth, bgr);
    auto b = PlanViewBuilder::create({});
    PlanViewMaps maps;
    QVERIFY(b->build(depth, 1.0, k, cam, 0, maps).ok());
    const double area = cv::sum(maps.occupancy)[0];
    qInfo("box 0.5 x 1.3 m visible: sum O = %.4f m²", area);
    QVERIFY(std::abs(area - 0.65) < 0.65 * 0.01);
    double hmax = 0;
    cv::minMaxLoc(maps.height, nullptr, &hmax);
    QVERIFY(std::abs(hmax - 1.8) < 3.0 / k.fy);  // within one pixel's height at 3 m
    // All occupied cells lie in the box's front row of cells, across its width.
    for (int r = 0; r < maps.occupancy.rows; ++r)
      for (int c = 0; c < maps.occupancy.cols; ++c)
        if (maps.occupancy.at<float>(r, c) > 0) {
          const Eigen::Vector2d p = maps.grid.cellCentre(r, c);
          QVERIFY(std::abs(p.x() - 3.0) <= 0.03 && std::abs(p.y()) <= 0.25 + 0.03);
        }
  }

  void sameObjectNearAndFar_weighsTheSame() {
    const auto k = heed::test::intrinsics(640, 480);
    const auto cam = levelCamera(1.0);
    auto b = PlanViewBuilder::create({});
    double sums[2];
    int i = 0;
    for (double x : {2.0, 5.0}) {
      cv::Mat depth, bgr;
      heed::test::render({heed::test::box(x, -0.3, 0, x + 0.1, 0.3, 1.7)}, k, cam, depth, bgr);
      PlanViewMaps maps;
      QVERIFY(b->build(depth, 1.0, k, cam, 0, maps).ok());
      sums[i++] = cv::sum(maps.occupancy)[0];
    }
    qInfo("0.6 x 1.2 m box: sum O at 2 m %.4f, at 5 m %.4f", sums[0], sums[1]);
    QVERIFY(std::abs(sums[0] - 0.72) < 0.01 && std::abs(sums[1] - 0.72) < 0.02);
  }

  void points_giveTheSameMapsAsTheDepthImage() {
    const auto k = heed::test::intrinsics(320, 240);
    const auto cam = levelCamera(1.0);
    cv::Mat depth, bgr;
    heed::test::render(heed::test::person(2.5, 0.3, 1.7, {0, 0, 255}), k, cam, depth, bgr);
    std::vector<Eigen::Vector3f> pts;
    for (int v = 0; v < depth.rows; ++v)
      for (int u = 0; u < depth.cols; ++u) {
        const float z = depth.at<float>(v, u);
        if (z > 0)
          pts.emplace_back(static_cast<float>((u - k.cx) / k.fx) * z,
                           static_cast<float>((v - k.cy) / k.fy) * z, z);
      }
    auto b = PlanViewBuilder::create({});
    PlanViewMaps from_depth, from_points;
    QVERIFY(b->build(depth, 1.0, k, cam, 0.2, from_depth).ok());
    QVERIFY(b->buildFromPoints(pts, k, cam, 0.2, from_points).ok());
    QVERIFY(cv::norm(from_depth.occupancy, from_points.occupancy, cv::NORM_INF) < 1e-6);
    QVERIFY(cv::norm(from_depth.height, from_points.height, cv::NORM_INF) < 1e-5);
    QVERIFY(cv::sum(from_points.occupancy)[0] > 0.3);
  }

  void invalidDepth_isIgnored_allInvalidIsAnError() {
    const auto k = heed::test::intrinsics(320, 240);
    const auto cam = levelCamera(1.0);
    cv::Mat depth(240, 320, CV_32FC1, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
    depth.colRange(0, 100).setTo(std::numeric_limits<float>::infinity());
    depth.colRange(100, 150).setTo(0);
    depth.colRange(150, 160).setTo(-2);
    depth.colRange(160, 170).setTo(50);  // beyond z_max
    auto b = PlanViewBuilder::create({});
    PlanViewMaps maps;
    auto s = b->build(depth, 1.0, k, cam, 0, maps);
    QVERIFY(!s.ok());
    QVERIFY2(s.message().find("no valid depth") != std::string::npos, s.message().c_str());
    depth.at<float>(120, 200) = 2.0f;  // one valid pixel among NaN and inf: no NaN in the maps
    QVERIFY(b->build(depth, 1.0, k, cam, 0, maps).ok());
    QCOMPARE(b->validDepthPixels(), 1);
    QVERIFY(cv::checkRange(maps.occupancy) && cv::checkRange(maps.height));
    // 16-bit millimetres give the same maps as metres.
    cv::Mat mm(240, 320, CV_16UC1, cv::Scalar(0));
    mm.at<unsigned short>(120, 200) = 2000;
    PlanViewMaps maps16;
    QVERIFY(b->build(mm, 0.001, k, cam, 0, maps16).ok());
    QCOMPARE(cv::norm(maps.occupancy, maps16.occupancy, cv::NORM_INF), 0.0);
  }

  void badDepthImages_areRefusedWithReason() {
    const auto k = heed::test::intrinsics(320, 240);
    auto b = PlanViewBuilder::create({});
    PlanViewMaps maps;
    const auto cam = levelCamera(1.0);
    QVERIFY(b->build(cv::Mat(), 1, k, cam, 0, maps).message().find("empty") != std::string::npos);
    QVERIFY(b->build(cv::Mat(240, 320, CV_8UC1), 1, k, cam, 0, maps).message().find("CV_32FC1") !=
            std::string::npos);
    QVERIFY(
        b->build(cv::Mat(100, 320, CV_32FC1), 1, k, cam, 0, maps).message().find("intrinsics") !=
        std::string::npos);
    PlanViewOptions o;
    o.h_min = 2.5;
    QVERIFY(PlanViewBuilder::create(o).message().find("h_min < h_max") != std::string::npos);
    o = {};
    o.grid.cell = 0;
    QVERIFY(PlanViewBuilder::create(o).message().find("cell size") != std::string::npos);
  }

  void regionOps_equalBruteForce_forEveryRegionSize_data() {
    QTest::addColumn<int>("k");
    for (int k : {1, 3, 11, 21, 31, 61}) QTest::newRow(std::to_string(k).c_str()) << k;
  }
  void regionOps_equalBruteForce_forEveryRegionSize() {
    QFETCH(int, k);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0, 1);
    cv::Mat src(47, 53, CV_32FC1);
    for (int y = 0; y < src.rows; ++y)
      for (int x = 0; x < src.cols; ++x) src.at<float>(y, x) = u(rng) < 0.3f ? u(rng) : 0.0f;
    RegionOps ops;
    cv::Mat sum, mx;
    ops.regionSum(src, k, sum);
    ops.regionMax(src, k, mx);
    const int r = k / 2;
    for (int y = 0; y < src.rows; ++y)
      for (int x = 0; x < src.cols; ++x) {
        double s = 0;
        float m = -1;
        for (int yy = std::max(0, y - r); yy <= std::min(src.rows - 1, y + r); ++yy)
          for (int xx = std::max(0, x - r); xx <= std::min(src.cols - 1, x + r); ++xx) {
            s += src.at<float>(yy, xx);
            m = std::max(m, src.at<float>(yy, xx));
          }
        QVERIFY(std::abs(sum.at<float>(y, x) - s) < 1e-4);
        QCOMPARE(mx.at<float>(y, x), m);
      }
  }

  void windowCells_followsZetaR() {
    QCOMPARE(RegionOps::windowCells(0.6, 0.03), 21);
    QCOMPARE(RegionOps::windowCells(0.3, 0.03), 11);
    QCOMPARE(RegionOps::windowCells(0.9, 0.03), 31);
    QCOMPARE(RegionOps::windowCells(0.6, 0.05), 13);
  }

  void likelihood_isTheSpecFormula() {
    LikelihoodOptions o;
    auto l = LikelihoodMap::create(o);
    QVERIFY(l.ok());
    QCOMPARE(l->likelihood(o.mu_o, o.mu_h), 1.0);
    const double expect = std::exp(
        -(0.25 * 0.25 / (2 * o.sigma_o * o.sigma_o) + 0.3 * 0.3 / (2 * o.sigma_h * o.sigma_h)));
    QVERIFY(std::abs(l->likelihood(o.mu_o + 0.25, o.mu_h - 0.3) - expect) < 1e-12);
    // Map: one cell of O = μo at height μh → L = 1 at every cell whose region holds it.
    PlanViewMaps maps;
    maps.grid = PlanViewGeometry{};
    maps.occupancy = cv::Mat::zeros(200, 200, CV_32FC1);
    maps.height = cv::Mat(200, 200, CV_32FC1, cv::Scalar(0.5));
    maps.occupancy.at<float>(100, 100) = static_cast<float>(o.mu_o);
    maps.height.at<float>(100, 100) = static_cast<float>(o.mu_h);
    l->compute(maps);
    QVERIFY(std::abs(maps.likelihood.at<float>(110, 90) - 1.0f) < 1e-6);
    QVERIFY(maps.likelihood.at<float>(111, 100) < 0.1f);
    o.sigma_o = 0;
    QVERIFY(LikelihoodMap::create(o).message().find("sigma_o") != std::string::npos);
  }

  void likelihood_cellCutOffByTheBand_givesNoHeight() {
    // A person's O at μh, and in their region one cell topped at the band's h_max (a wall's
    // smear above the head): it counts for OR, not for HR.
    PlanViewMaps maps;
    maps.grid = PlanViewGeometry{};
    maps.occupancy = cv::Mat::zeros(200, 200, CV_32FC1);
    maps.height = cv::Mat(200, 200, CV_32FC1, cv::Scalar(0.5));
    LikelihoodOptions o;
    maps.occupancy.at<float>(100, 100) = static_cast<float>(o.mu_o) - 0.01f;
    maps.height.at<float>(100, 100) = static_cast<float>(o.mu_h);
    maps.occupancy.at<float>(100, 101) = 0.01f;
    maps.height.at<float>(100, 101) = 2.3f;
    auto capped = LikelihoodMap::create(o);
    capped->compute(maps);
    QVERIFY(std::abs(maps.likelihood.at<float>(100, 100) - 1.0f) < 1e-5);
    QCOMPARE(capped->regionHeight().at<float>(100, 100), static_cast<float>(o.mu_h));
    QCOMPARE(capped->height().at<float>(100, 101), 0.5f);  // the band's floor
    o.max_height = 2.4;                                    // above h_max: off
    auto plain = LikelihoodMap::create(o);
    plain->compute(maps);
    QCOMPARE(plain->regionHeight().at<float>(100, 100), 2.3f);
    QVERIFY(maps.likelihood.at<float>(100, 100) < 0.3f);  // (2.3 − 1.5)/0.5 = 1.6σ
    o.max_height = 0;
    QVERIFY(LikelihoodMap::create(o).message().find("max_height") != std::string::npos);
  }

  void visibleLow_isWhereTheColumnEntersTheImage() {
    // Camera 1 m up, tilted up 19.3°, 320x240: the image's lower edge meets the floor
    // nowhere in the map, so every column is seen only from some height up; that height is
    // where the column's projection crosses the image's last row (or h_min).
    const auto k = heed::test::intrinsics(320, 240);
    CameraMount m;
    PtuAngles ptu;
    ptu.tilt = std::atan2(0.35, 1.0);
    const Eigen::Isometry3d cam = cameraToBase(m, ptu);
    cv::Mat depth(240, 320, CV_32FC1, cv::Scalar(2.0));
    PlanViewOptions po;
    auto b = PlanViewBuilder::create(po);
    PlanViewMaps maps;
    QVERIFY(b->build(depth, 1.0, k, cam, 0, maps).ok());
    QCOMPARE(maps.visible_low.size(), maps.occupancy.size());
    QCOMPARE(maps.h_min, po.h_min);
    const Eigen::Isometry3d to_cam = cam.inverse();
    auto pixel = [&](double x, double y, double z) {
      const Eigen::Vector3d p = to_cam * Eigen::Vector3d(x, y, z);
      return cv::Point2d(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
    };
    int checked = 0;
    for (int row : {20, 33, 60, 150})
      for (int col : {80, 100, 120}) {
        const Eigen::Vector2d c = maps.grid.cellCentre(row, col);
        const double lo = maps.visible_low.at<float>(row, col);
        if (lo <= po.h_min + 1e-6 || lo >= po.h_max - 1e-6) continue;
        ++checked;
        // At lo the column point is on the image's border (the last row, or a side column
        // where the tilted camera's verticals converge); 1 cm below it falls outside.
        const cv::Point2d at = pixel(c.x(), c.y(), lo), below = pixel(c.x(), c.y(), lo - 0.01);
        const double border = std::min(
            {std::abs(at.y - (k.height - 1)), std::abs(at.x), std::abs(at.x - (k.width - 1))});
        QVERIFY2(border < 0.01 && at.x > -0.01 && at.x < k.width - 1 + 0.01 &&
                     at.y < k.height - 1 + 0.01,
                 qPrintable(
                     QString("row %1 col %2: pixel %3 %4").arg(row).arg(col).arg(at.x).arg(at.y)));
        QVERIFY(below.y > k.height - 1 || below.x < 0 || below.x > k.width - 1);
      }
    QVERIFY(checked >= 6);
    // 1 m ahead: 1 − 1·tan(24.6° − 19.3°) ≈ 0.91 m.
    int r1, c1;
    QVERIFY(maps.grid.toCell({1.0, 0.0}, r1, c1));
    QVERIFY(std::abs(maps.visible_low.at<float>(r1, c1) - 0.91) < 0.02);
    // Behind the camera's horizontal field of view: nothing seen, h_max.
    int r2, c2;
    QVERIFY(maps.grid.toCell({0.5, 2.5}, r2, c2));
    QCOMPARE(maps.visible_low.at<float>(r2, c2), static_cast<float>(po.h_max));
    // A level camera, 3 m ahead: the whole band is in view.
    QVERIFY(b->build(depth, 1.0, k, levelCamera(1.0), 0, maps).ok());
    int r3, c3;
    QVERIFY(maps.grid.toCell({3.0, 0.0}, r3, c3));
    QCOMPARE(maps.visible_low.at<float>(r3, c3), static_cast<float>(po.h_min));
    QVERIFY(maps.visible_low.at<float>(r1, c1) < 0.91f - 0.2f);  // recomputed for the new pose
  }

  void visibilityCorrection_scalesOccupancyByTheSeenFraction() {
    // One cell whose column top is 1.5 m and is seen from 1.0 m up: half of [0.5, 1.5] is
    // in view, so its occupancy counts double; off, it counts as measured.
    PlanViewMaps maps;
    maps.grid = PlanViewGeometry{};
    maps.occupancy = cv::Mat::zeros(200, 200, CV_32FC1);
    maps.height = cv::Mat(200, 200, CV_32FC1, cv::Scalar(0.5));
    maps.visible_low = cv::Mat(200, 200, CV_32FC1, cv::Scalar(1.0));
    maps.occupancy.at<float>(100, 100) = 0.2f;
    maps.height.at<float>(100, 100) = 1.5f;
    maps.occupancy.at<float>(100, 101) = 0.01f;  // a sliver at the image's edge: floored
    maps.height.at<float>(100, 101) = 1.01f;
    LikelihoodOptions o;
    auto l = LikelihoodMap::create(o);
    l->compute(maps);
    QVERIFY(std::abs(l->occupancy().at<float>(100, 100) - 0.4f) < 1e-6);
    QVERIFY(std::abs(l->occupancy().at<float>(100, 101) - 0.01f / o.min_visible_fraction) < 1e-6);
    QVERIFY(std::abs(l->regionOccupancy().at<float>(100, 100) -
                     (0.4f + 0.01f / static_cast<float>(o.min_visible_fraction))) < 1e-5);
    QCOMPARE(maps.occupancy.at<float>(100, 100), 0.2f);  // the maps' O is left as measured
    o.visibility_correction = false;
    auto plain = LikelihoodMap::create(o);
    plain->compute(maps);
    QCOMPARE(plain->occupancy().at<float>(100, 100), 0.2f);
  }
};

QTEST_APPLESS_MAIN(TestPlanViewMaps)
#include "tst_plan_view_maps.moc"
