// SimWorld physics and devices: diff-drive odometry, PTU limits and speed, sonar ranges
// against known walls, people scripts, collisions, determinism.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "robot/sim/sim_devices.h"
#include "robot/sim/sim_world.h"

using namespace heed::robot;
using namespace heed::robot::sim;

namespace {
const std::string kDir = std::string(HEED_SOURCE_DIR) + "/resources/scenarios";

std::shared_ptr<SimWorld> makeWorld(const std::string& text, uint64_t seed = 1) {
  auto sc = parseScenario(text, "t.scn", kDir);
  if (!sc) qFatal("%s", sc.message().c_str());
  auto w = SimWorld::create(*sc, seed);
  if (!w) qFatal("%s", w.message().c_str());
  return *w;
}

// Room x ∈ [−3, 3], y ∈ [−2, 2] (walls 0.12 m thick centred on those lines), nobody inside
// but one person far in a corner.
std::string emptyRoom(const std::string& robot) {
  return "scenario room\n"
         "room x0=-3 y0=-2 x1=3 y1=2 thickness=0.12 texture=brick.png\n" +
         robot +
         "\nperson P0 x=-2.5 y=1.5 face=astronaut_face.png\nwaypoint x=-2.5 y=1.5 pause=100\n";
}
}  // namespace

class TestSimWorld : public QObject {
  Q_OBJECT
 private slots:
  void diffDrive_integratesCommands_withinLimits() {
    auto w = makeWorld(
        emptyRoom("robot x=-2 y=0 theta=0 odom_scale_error=0 odom_noise=0 max_accel=0.8"));
    SimRobotPlatform base(w);
    QVERIFY(base.setVelocity(0.5, 0).ok());
    for (int i = 0; i < 40; ++i) w->step(0.1);  // 4 s
    // 0.625 s ramp at 0.8 m/s² loses 0.5·0.625/2 m against the 2 m of 4 s at 0.5 m/s.
    const auto t = w->truth();
    QVERIFY2(std::abs(t.robot_pose.x - (-2 + 2.0 - 0.5 * 0.625 / 2)) < 0.01,
             qPrintable(QString::number(t.robot_pose.x)));
    QVERIFY(std::abs(t.robot_pose.y) < 1e-9);
    auto odo = base.odometry();
    QVERIFY(odo.ok());
    QVERIFY(std::abs(odo->pose.x - t.robot_pose.x) < 1e-9);  // no drift configured
    QCOMPARE(odo->v, 0.5);
    // Turn on the spot by π at 0.5 rad/s (plus ramp), then stop.
    QVERIFY(base.setVelocity(0, 0.5).ok());
    for (int i = 0; i < 20; ++i) w->step(0.1);
    QVERIFY(base.setVelocity(0, 0).ok());
    for (int i = 0; i < 10; ++i) w->step(0.1);
    const auto t2 = w->truth();
    QVERIFY(t2.robot_omega == 0 && t2.robot_v == 0);
    QVERIFY(std::abs(t2.robot_pose.theta - t2.odom_pose.theta) < 1e-9);
    QVERIFY(t2.robot_pose.theta > 0.9 && t2.robot_pose.theta < 1.3);
    // Commands beyond the limits are clamped.
    QVERIFY(base.setVelocity(5, 0).ok());
    for (int i = 0; i < 30; ++i) w->step(0.1);
    QCOMPARE(w->truth().robot_v, base.limits().max_v);
    QVERIFY(!base.setVelocity(NAN, 0).ok());
  }

  void odometry_drifts_withSeededNoise() {
    auto w =
        makeWorld(emptyRoom("robot x=-2 y=0 theta=0 odom_scale_error=0.02 odom_noise=0.02"), 5);
    QVERIFY(w->commandVelocity(0.4, 0.3).ok());
    for (int i = 0; i < 100; ++i) w->step(0.1);
    const auto t = w->truth();
    const double err = std::hypot(t.odom_pose.x - t.robot_pose.x, t.odom_pose.y - t.robot_pose.y);
    QVERIFY2(err > 1e-4 && err < 0.3, qPrintable(QString::number(err)));
  }

  void ptu_isSpeedLimited_andRefusesTargetsOutsideLimits() {
    auto w = makeWorld(emptyRoom("robot pan_speed=90 tilt_speed=60"));
    SimPtu ptu(w);
    QVERIFY(ptu.setTarget({1.0, 0.3}).ok());
    w->step(0.2);
    auto s = ptu.state();
    QVERIFY(s.ok());
    QVERIFY(std::abs(s->angles.pan - 0.2 * std::numbers::pi / 2) < 1e-9);
    QVERIFY(std::abs(s->angles.tilt - 0.2 * std::numbers::pi / 3) < 1e-9);
    QVERIFY(s->moving);
    w->step(2.0);
    s = ptu.state();
    QVERIFY(std::abs(s->angles.pan - 1.0) < 1e-9 && !s->moving);
    auto bad = ptu.setTarget({150 * std::numbers::pi / 180, 0});
    QVERIFY(!bad.ok());
    QVERIFY2(QString::fromStdString(bad.message()).contains("outside its limits"),
             bad.message().c_str());
    QCOMPARE(ptu.state()->target.pan, 1.0);  // old target kept
    QVERIFY(!ptu.setTarget({0, -50 * std::numbers::pi / 180}).ok());
  }

  void sonars_measureKnownWallDistances() {
    auto w = makeWorld(emptyRoom("robot x=0 y=0 theta=0 sonar_noise=0.005"));
    SimRobotPlatform base(w);
    auto scan = base.sonars();
    QVERIFY(scan.ok());
    QCOMPARE(scan->ranges.size(), size_t(16));
    const auto& poses = base.sonarPoses();
    // Side sonars (±90°): wall faces at |y| = 1.94, sonar 0.22 m off the centre line.
    for (int i : {0, 7}) {
      QVERIFY(std::abs(poses[i].angle) > 1.5);
      QVERIFY2(std::abs(scan->ranges[i] - (1.94 - std::abs(poses[i].y))) < 0.03,
               qPrintable(QString("sonar %1: %2").arg(i).arg(scan->ranges[i])));
    }
    // Front sonars at ±10°: the nearest echo in the 25° cone comes from 2.5° off the normal.
    for (int i : {3, 4}) {
      const double expect = (2.94 - poses[i].x) / std::cos(2.5 * std::numbers::pi / 180);
      QVERIFY2(std::abs(scan->ranges[i] - expect) < 0.03,
               qPrintable(QString("sonar %1: %2 vs %3").arg(i).arg(scan->ranges[i]).arg(expect)));
    }
    // Rear ones see the west wall at x = −2.94.
    for (int i : {11, 12}) {
      const double expect = (2.94 + poses[i].x) / std::cos(2.5 * std::numbers::pi / 180);
      QVERIFY2(std::abs(scan->ranges[i] - expect) < 0.03,
               qPrintable(QString("sonar %1: %2 vs %3").arg(i).arg(scan->ranges[i]).arg(expect)));
    }
  }

  void sonars_seePeople() {
    auto w = makeWorld(
        "scenario p\nroom x0=-3 y0=-2 x1=6 y1=2\n"
        "person P0 x=1.5 y=0 face=astronaut_face.png\nwaypoint x=1.5 y=0 pause=10\n");
    auto scan = w->sonars();
    // The front sonars hit the legs (≈ 0.07 m radius, 0.09 m off centre) about 1.2 m away.
    const double r = std::min(scan.ranges[3], scan.ranges[4]);
    QVERIFY2(r > 1.0 && r < 1.3, qPrintable(QString::number(r)));
  }

  void people_followTheirScript_andLabels() {
    auto w = makeWorld(
        "scenario p\nroom x0=-3 y0=-3 x1=6 y1=3\n"
        "person P0 x=4 y=0 face=astronaut_face.png look=no interact=no\n"
        "waypoint x=2 y=0 speed=1 face=path\n"
        "waypoint x=2 y=0 pause=2 face=robot look=yes interact=yes\n"
        "waypoint x=2 y=2 speed=0.5 look=no\n");
    w->step(1.0);
    auto t = w->truth();
    QVERIFY(std::abs(t.people[0].pos_odom.x() - 3.0) < 1e-6);
    QVERIFY(std::abs(t.people[0].vel_odom.x() + 1.0) < 1e-6);
    QVERIFY(std::abs(t.people[0].vel_base.x() + 1.0) < 1e-6);
    QVERIFY(!t.people[0].wants_to_interact);
    w->step(2.0);  // arrived at t = 2 s, pausing, turned to the robot
    t = w->truth();
    QVERIFY(std::abs(t.people[0].pos_odom.x() - 2.0) < 1e-6 && !t.people[0].walking);
    QVERIFY(t.people[0].looking_at_robot);
    QVERIFY(t.people[0].wants_to_interact);
    QVERIFY(std::abs(t.people[0].distance - 2.0) < 1e-6);
    w->step(3.0);  // walking to (2, 2) at 0.5 m/s since t = 4 s
    t = w->truth();
    QVERIFY(std::abs(t.people[0].pos_odom.y() - 1.0) < 1e-6);
    QVERIFY(!t.people[0].looking_at_robot);
    QVERIFY(std::abs(t.people[0].angle - std::atan2(1.0, 2.0)) < 1e-6);
  }

  void collisions_areCounted() {
    auto w = makeWorld(
        "scenario c\nroom x0=-3 y0=-3 x1=6 y1=3\nbox crate x=1.5 y=0 sx=0.4 sy=0.4 sz=0.5\n"
        "person P0 x=4 y=2 face=astronaut_face.png\nwaypoint x=4 y=2 pause=30\n");
    QVERIFY(w->commandVelocity(0.5, 0).ok());
    for (int i = 0; i < 60 && !w->truth().colliding; ++i) w->step(0.1);
    const auto t = w->truth();
    QVERIFY(t.colliding);
    QCOMPARE(t.collisions_total, 1);
    QCOMPARE(t.collisions.size(), size_t(1));
    QCOMPARE(t.collisions[0].what, std::string("box 'crate'"));
    QVERIFY(std::abs(t.robot_pose.x - (1.3 - 0.25)) < 0.06);
  }

  void sameSeed_givesSameRun_otherSeedDiffers() {
    const std::string path = kDir + "/crowd.scn";
    auto a = SimWorld::load(path, {}, 3), b = SimWorld::load(path, {}, 3),
         c = SimWorld::load(path, {}, 4);
    QVERIFY(a.ok() && b.ok() && c.ok());
    for (auto* w : {&*a, &*b, &*c}) {
      QVERIFY((*w)->commandVelocity(0.1, 0.2).ok());
      for (int i = 0; i < 30; ++i) (*w)->step(1.0 / 15);
    }
    auto fa = (*a)->render(), fb = (*b)->render(), fc = (*c)->render();
    QVERIFY(fa.ok() && fb.ok() && fc.ok());
    QCOMPARE(cv::norm(fa->frame.left, fb->frame.left, cv::NORM_L1), 0.0);
    QCOMPARE(cv::norm(fa->frame.right, fb->frame.right, cv::NORM_L1), 0.0);
    QCOMPARE((*a)->truth().odom_pose.x, (*b)->truth().odom_pose.x);
    QCOMPARE((*a)->sonars().ranges, (*b)->sonars().ranges);
    for (size_t i = 0; i < fa->truth.world.people.size(); ++i)
      QCOMPARE(fa->truth.world.people[i].pos_odom, fb->truth.world.people[i].pos_odom);
    QVERIFY(cv::norm(fa->frame.left, fc->frame.left, cv::NORM_L1) > 0);
  }

  void absentDevices_reportErrors() {
    SimRobotPlatform base(nullptr);
    SimPtu ptu(nullptr);
    SimStereoCamera cam(nullptr);
    QVERIFY(!base.setVelocity(0, 0).ok());
    QVERIFY(!base.odometry().ok());
    QVERIFY(!ptu.state().ok());
    auto f = cam.grab();
    QVERIFY(!f.ok());
    QVERIFY(QString::fromStdString(f.message()).contains("absent"));
  }

  // Ten simulated seconds of the crowd, in the camera's 1/15 s steps: the clock reads 10 s
  // and most of its walkers have moved. (How fast this runs is heed-bench sim's "physics" row.)
  void crowd_tenSecondsOfPhysics_advanceTheClockAndMoveTheCrowd() {
    auto w = SimWorld::load(kDir + "/crowd.scn");
    QVERIFY(w.ok());
    const WorldTruth before = (*w)->truth();
    QVERIFY(!before.people.empty());
    for (int i = 0; i < 15 * 10; ++i) (*w)->step(1.0 / 15);
    QVERIFY(std::abs((*w)->time() - 10.0) < 1e-6);
    const WorldTruth after = (*w)->truth();
    QCOMPARE(after.people.size(), before.people.size());
    int moved = 0;
    for (std::size_t k = 0; k < after.people.size(); ++k)
      moved += (after.people[k].pos_odom - before.people[k].pos_odom).norm() > 0.5;
    qInfo("%d of %zu people moved more than 0.5 m in 10 s", moved, after.people.size());
    QVERIFY2(moved >= static_cast<int>(after.people.size()) / 2, "the crowd stood still");
  }
};

QTEST_APPLESS_MAIN(TestSimWorld)
#include "tst_sim_world.moc"
