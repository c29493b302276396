// Camera models and frames: Middlebury calibration, camera → base_link through mount, pan
// and tilt, base_link ↔ odom, and the camera pose from a ground plane (five-people frame).
#include <QtTest>

#include <cmath>
#include <fstream>
#include <numbers>

#include "core/geometry/camera_model.h"
#include "core/geometry/frames.h"
#include "support/test_data.h"

using namespace heed::core;

namespace {
constexpr double kPi = std::numbers::pi;
const Eigen::Vector4d kFivePeoplePlane(-0.0103586, 0.997011, 0.0765573, -1.26614);
}  // namespace

class TestGeometry : public QObject {
  Q_OBJECT
 private slots:
  void middleburyCalib_motorcycle_readsMetricBaseline() {
    const QString path = QStringLiteral(HEED_SHARED_DATA) + "/stereo/motorcycle/calib.txt";
    if (!QFile::exists(path)) HEED_MISSING_DATA("HEED_SHARED_DATA/stereo/motorcycle is absent");
    auto c = loadMiddleburyCalib(path.toStdString());
    QVERIFY2(c.ok(), c.ok() ? "" : c.message().c_str());
    QCOMPARE(c->calib.left.fx, 994.978);
    QCOMPARE(c->calib.left.cx, 311.193);
    QCOMPARE(c->calib.left.cy, 254.877);
    QCOMPARE(c->calib.doffs, 31.086);
    QVERIFY(std::abs(c->calib.baseline - 0.193001) < 1e-12);
    QCOMPARE(c->calib.left.width, 741);
    QCOMPARE(c->ndisp, 64);
  }

  void middleburyCalib_missingOrBroken_saysWhy() {
    auto missing = loadMiddleburyCalib("no/such/calib.txt");
    QVERIFY(!missing.ok());
    QVERIFY(missing.message().find("cannot open") != std::string::npos);
    const std::string path = std::string(HEED_BINARY_DIR) + "/tst_geometry_bad_calib.txt";
    std::ofstream(path) << "cam0=[1 0 2; 0 1 3]\ndoffs=0\nbaseline=100\nwidth=10\nheight=10\n";
    auto broken = loadMiddleburyCalib(path);
    QVERIFY(!broken.ok());
    QVERIFY2(broken.message().find("cam0") != std::string::npos, broken.message().c_str());
  }

  void cameraToBase_levelCamera_opticalAxisIsForward() {
    CameraMount m;
    m.height = 1.2;
    const auto t = cameraToBase(m, {});
    const Eigen::Vector3d p = t * Eigen::Vector3d(0, 0, 2);  // 2 m ahead on the optical axis
    QVERIFY((p - Eigen::Vector3d(2, 0, 1.2)).norm() < 1e-12);
    const Eigen::Vector3d right = t * Eigen::Vector3d(1, 0, 0);  // optical x = right
    QVERIFY((right - Eigen::Vector3d(0, -1, 1.2)).norm() < 1e-12);
    const Eigen::Vector3d down = t * Eigen::Vector3d(0, 1, 0);  // optical y = down
    QVERIFY((down - Eigen::Vector3d(0, 0, 0.2)).norm() < 1e-12);
  }

  void cameraToBase_panLeftAndTiltUp_turnTheViewingRay() {
    CameraMount m;
    m.height = 1.0;
    const auto left = cameraToBase(m, {kPi / 2, 0});
    QVERIFY((left * Eigen::Vector3d(0, 0, 1) - Eigen::Vector3d(0, 1, 1)).norm() < 1e-12);
    const auto up = cameraToBase(m, {0, 30 * kPi / 180});
    const Eigen::Vector3d p = up * Eigen::Vector3d(0, 0, 1);
    QVERIFY(std::abs(p.x() - std::cos(kPi / 6)) < 1e-12);
    QVERIFY(std::abs(p.z() - (1.0 + std::sin(kPi / 6))) < 1e-12);
  }

  void cameraToBase_offsets_moveTheOpticalCentre() {
    CameraMount m;
    m.height = 1.0;
    m.forward_offset = 0.1;
    m.camera_forward = 0.05;
    m.camera_up = 0.08;
    const auto t = cameraToBase(m, {kPi / 2, 0});  // panned left: the camera offset turns too
    QVERIFY((t.translation() - Eigen::Vector3d(0.1, 0.05, 1.08)).norm() < 1e-12);
  }

  void odom_roundTrip_isIdentity() {
    const Pose2D pose{1.5, -2.0, 0.7};
    const Eigen::Vector2d p(0.3, 2.2);
    const Eigen::Vector2d o = baseToOdom2D(pose, p);
    QVERIFY((odomToBase2D(pose, o) - p).norm() < 1e-12);
    const Eigen::Vector3d o3 = baseToOdom(pose) * Eigen::Vector3d(p.x(), p.y(), 0.4);
    QVERIFY((o3.head<2>() - o).norm() < 1e-12);
  }

  void groundPlane_fivePeople_putsFloorAtZeroAndCameraAt1266() {
    const auto t = cameraToBaseFromGroundPlane(kFivePeoplePlane);
    QVERIFY(std::abs(t.translation().z() - 1.26614 / kFivePeoplePlane.head<3>().norm()) < 1e-9);
    // Any point on the plane lands at z = 0; the optical axis projects onto +x.
    for (double x : {-1.0, 0.5})
      for (double z : {2.0, 5.0}) {
        const auto& n = kFivePeoplePlane;
        const double y = -(n[0] * x + n[2] * z + n[3]) / n[1];
        QVERIFY(std::abs((t * Eigen::Vector3d(x, y, z)).z()) < 1e-9);
      }
    const Eigen::Vector3d axis = t.linear() * Eigen::Vector3d::UnitZ();
    QVERIFY(std::abs(axis.y()) < 1e-12 && axis.x() > 0.99);
    // The opposite sign convention of the plane gives the same pose.
    const auto flipped = cameraToBaseFromGroundPlane(-kFivePeoplePlane);
    QVERIFY(flipped.isApprox(t, 1e-12));
    // The reference head of the nearest person (meta.yaml) stands ~1.79 m tall.
    const Eigen::Vector3d head = t * Eigen::Vector3d(0.77, -0.50, 1.86);
    QVERIFY(head.z() > 1.6 && head.z() < 1.85);
  }

  void ptuLimits_outside_namesTheAxisAndLimit() {
    PtuLimits l;
    QVERIFY(l.check({0.5, -0.2}).ok());
    auto pan = l.check({150 * kPi / 180, 0});
    QVERIFY(!pan.ok());
    QVERIFY2(pan.message().find("pan 150") != std::string::npos, pan.message().c_str());
    auto tilt = l.check({0, -60 * kPi / 180});
    QVERIFY(!tilt.ok());
    QVERIFY2(tilt.message().find("tilt -60") != std::string::npos, tilt.message().c_str());
    QVERIFY(!l.check({std::nan(""), 0}).ok());
  }

  void intrinsics_invalid_saysWhichField() {
    PinholeIntrinsics k{0, 525, 319.5, 239.5, 640, 480};
    QVERIFY(k.validate().message().find("fx") != std::string::npos);
    RgbdCalibration r;
    r.intrinsics = {525, 525, 319.5, 239.5, 640, 480};
    r.depth_scale = 0;
    QVERIFY(r.validate().message().find("depth_scale") != std::string::npos);
    CameraMount m;
    m.height = -1;
    QVERIFY(m.validate().message().find("height") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestGeometry)
#include "tst_geometry.moc"
