// Plan-view maps (SPEC §3) and region operations (§4) on synthetic scenes of known size:
// exact per-pixel weights, the visible area of a box, heights, invalid depth, and region
// sum / max equal to brute force for every region size.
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
    const Eigen::Vector3d p = cam * Eigen::Vector3d((200 - k.cx) * 3.1 / k.fx,
                                                    (100 - k.cy) * 3.1 / k.fy, 3.1);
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
    QVERIFY(b->build(cv::Mat(100, 320, CV_32FC1), 1, k, cam, 0, maps).message().find("intrinsics") !=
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
    const double expect = std::exp(-(0.25 * 0.25 / (2 * o.sigma_o * o.sigma_o) +
                                     0.3 * 0.3 / (2 * o.sigma_h * o.sigma_h)));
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
};

QTEST_APPLESS_MAIN(TestPlanViewMaps)
#include "tst_plan_view_maps.moc"
