// The behaviours' control laws, on plain values: the virtual force field of Approach Target,
// the fuzzy Align Robot To PTU controller against the platform's limits, Fixate Point's aim.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "core/fuzzy/fuzzy_system.h"
#include "robot/behaviours/align_robot_to_ptu.h"
#include "robot/behaviours/approach_target.h"
#include "robot/behaviours/fixate_point.h"
#include "robot/hw/robot_platform.h"

using namespace heed;

namespace {

robot::SonarScan clearScan(double range = 5.0) {
  robot::SonarScan s;
  s.ranges.assign(16, range);
  s.max_range = 5.0;
  return s;
}

// The ring index whose beam points nearest `angle` (rad).
size_t beamAt(const std::vector<robot::SonarPose>& ring, double angle) {
  size_t best = 0;
  for (size_t i = 1; i < ring.size(); ++i)
    if (std::abs(std::remainder(ring[i].angle - angle, 2 * std::numbers::pi)) <
        std::abs(std::remainder(ring[best].angle - angle, 2 * std::numbers::pi)))
      best = i;
  return best;
}

// A platform that only reports limits (the align controller check needs nothing else).
class LimitsOnly final : public robot::RobotPlatform {
 public:
  explicit LimitsOnly(robot::PlatformLimits l) : l_(l) {}
  core::Status setVelocity(double, double) override { return {}; }
  core::Result<robot::Odometry> odometry() const override { return robot::Odometry{}; }
  core::Result<robot::SonarScan> sonars() const override { return clearScan(); }
  const std::vector<robot::SonarPose>& sonarPoses() const override { return ring_; }
  robot::PlatformLimits limits() const override { return l_; }
  std::string name() const override { return "limits-only"; }

 private:
  robot::PlatformLimits l_;
  std::vector<robot::SonarPose> ring_ = robot::defaultSonarRing();
};

class StillPtu final : public robot::Ptu {
 public:
  core::Status setTarget(const core::PtuAngles&) override { return {}; }
  core::Status setSpeed(const robot::PtuSpeed&) override { return {}; }
  core::Result<robot::PtuState> state() const override { return robot::PtuState{}; }
  core::PtuLimits limits() const override { return {}; }
  robot::PtuSpeed maxSpeed() const override { return {}; }
  std::string name() const override { return "still"; }
};

std::string alignFile() {
  return std::string(HEED_SOURCE_DIR) + "/resources/fuzzy/align_robot_to_ptu.fll";
}

}  // namespace

class TestBehaviours : public QObject {
  Q_OBJECT

 private slots:
  void forceField_clearPathAhead_drivesStraightAtTheTarget() {
    robot::ApproachParams p;
    const auto ring = robot::defaultSonarRing();
    const auto c = robot::forceFieldCommand(p, {3, 0}, clearScan(), ring, {});
    QVERIFY2(c.v > 0.3, qPrintable(QString("v = %1").arg(c.v)));
    QVERIFY(std::abs(c.omega) < 1e-9);
  }

  void forceField_targetReached_stops() {
    robot::ApproachParams p;
    const auto c =
        robot::forceFieldCommand(p, {p.keep - 0.05, 0}, clearScan(), robot::defaultSonarRing(), {});
    QCOMPARE(c.v, 0.0);
  }

  void forceField_targetNearerThanKeep_turnsToFaceItWithoutDriving() {
    robot::ApproachParams p;
    const auto ring = robot::defaultSonarRing();
    // A person 0.5 m away on the left, and one behind on the right: face them, do not flee.
    const auto left = robot::forceFieldCommand(p, {0.1, 0.5}, clearScan(), ring, {});
    QCOMPARE(left.v, 0.0);
    QVERIFY2(left.omega > 0.5, qPrintable(QString("omega = %1").arg(left.omega)));
    const auto behind = robot::forceFieldCommand(p, {-0.5, -0.1}, clearScan(), ring, {});
    QCOMPARE(behind.v, 0.0);
    QVERIFY2(behind.omega < -0.5, qPrintable(QString("omega = %1").arg(behind.omega)));
  }

  void forceField_targetNearerThanKeepInFront_backsAwayWhileTheRearIsFree() {
    robot::ApproachParams p;
    const auto ring = robot::defaultSonarRing();
    // A person walking at the robot, 0.5 m ahead (keep 0.8): back away, still facing them.
    const auto c = robot::forceFieldCommand(p, {0.5, 0.02}, clearScan(), ring, {});
    QVERIFY2(c.v < -0.1 && c.v >= -p.max_reverse, qPrintable(QString("v = %1").arg(c.v)));
    QVERIFY(std::abs(c.omega) < 0.2);
    // Within the dead band of keep: stand.
    QCOMPARE(robot::forceFieldCommand(p, {p.keep - 0.02, 0}, clearScan(), ring, {}).v, 0.0);
    // Something behind inside the safety margin: stand, whatever comes from the front.
    auto scan = clearScan();
    scan.ranges[beamAt(ring, std::numbers::pi - 0.17)] = p.safety - 0.05;
    QCOMPARE(robot::forceFieldCommand(p, {0.5, 0.02}, scan, ring, {}).v, 0.0);
    // Room behind, but less than a braking distance: slower than with a free rear.
    scan.ranges[beamAt(ring, std::numbers::pi - 0.17)] = p.safety + 0.02;
    const auto near_wall = robot::forceFieldCommand(p, {0.5, 0.02}, scan, ring, {});
    QVERIFY2(near_wall.v < 0 && near_wall.v > c.v, qPrintable(QString("v = %1").arg(near_wall.v)));
    // Reversing switched off.
    p.max_reverse = 0;
    QCOMPARE(robot::forceFieldCommand(p, {0.5, 0.02}, clearScan(), ring, {}).v, 0.0);
  }

  void forceField_targetComingAtTheRobot_backsAwayBeforeItIsNear() {
    robot::ApproachParams p;
    const auto ring = robot::defaultSonarRing();
    // 1.3 m ahead (0.5 m beyond keep): standing still, approach; walking at the robot at
    // 0.6 m/s, it is judged 0.6 m nearer (lookahead 1 s) and the robot starts backing away.
    const auto still = robot::forceFieldCommand(p, {1.3, 0}, clearScan(), ring, {}, 0.0);
    QVERIFY2(still.v > 0, qPrintable(QString("v = %1").arg(still.v)));
    const auto coming = robot::forceFieldCommand(p, {1.3, 0}, clearScan(), ring, {}, 0.6);
    QVERIFY2(coming.v < 0, qPrintable(QString("v = %1").arg(coming.v)));
    // Walking away (negative closing) is not looked ahead for: approach as when still.
    QCOMPARE(robot::forceFieldCommand(p, {1.3, 0}, clearScan(), ring, {}, -0.6).v, still.v);
    // Something beside the robot (90° left) inside the safety margin: no reversing.
    auto scan = clearScan();
    scan.ranges[beamAt(ring, std::numbers::pi / 2)] = p.safety - 0.1;
    QCOMPARE(robot::forceFieldCommand(p, {1.3, 0}, scan, ring, {}, 0.6).v, 0.0);
  }

  void forceField_obstacleInsideSafety_neverDrivesOn() {
    robot::ApproachParams p;
    const auto ring = robot::defaultSonarRing();
    auto scan = clearScan();
    scan.ranges[beamAt(ring, 0.17)] = p.safety - 0.05;  // just left of straight ahead
    const auto c = robot::forceFieldCommand(p, {3, 0}, scan, ring, {});
    QCOMPARE(c.v, 0.0);
  }

  void forceField_obstacleOnTheLeft_turnsRightAndSlows() {
    robot::ApproachParams p;
    const auto ring = robot::defaultSonarRing();
    auto scan = clearScan();
    scan.ranges[beamAt(ring, 0.52)] = 0.7;  // 30° left, inside the influence radius
    const auto free = robot::forceFieldCommand(p, {3, 0}, clearScan(), ring, {});
    const auto c = robot::forceFieldCommand(p, {3, 0}, scan, ring, {});
    QVERIFY2(c.omega < 0, qPrintable(QString("omega = %1").arg(c.omega)));
    QVERIFY(c.v < free.v);
  }

  void forceField_returnFromTheTargetItself_neitherRepelsNorStops() {
    robot::ApproachParams p;
    const auto ring = robot::defaultSonarRing();
    auto scan = clearScan();
    const size_t ahead = beamAt(ring, 0.17);
    // The followed person 0.9 m ahead: the sonar sees their front, 0.2 m before their centre,
    // nearer than the safety distance.
    scan.ranges[ahead] = 0.9 - 0.2 - std::hypot(ring[ahead].x, ring[ahead].y);
    QVERIFY(scan.ranges[ahead] < p.safety);
    const auto c = robot::forceFieldCommand(p, {0.9, 0}, scan, ring, {});
    QVERIFY2(c.v > 0, qPrintable(QString("v = %1").arg(c.v)));
    // The same return from something that is not the target stops the robot.
    const auto d = robot::forceFieldCommand(p, {3.0, 0}, scan, ring, {});
    QCOMPARE(d.v, 0.0);
  }

  void forceField_limits_neverExceeded() {
    robot::ApproachParams p;
    p.max_v = 5;
    robot::PlatformLimits lim;
    const auto c =
        robot::forceFieldCommand(p, {-3, 0.1}, clearScan(), robot::defaultSonarRing(), lim);
    QVERIFY(std::abs(c.omega) <= lim.max_omega + 1e-12);
    QCOMPARE(c.v, 0.0);  // a target behind: turn first, never reverse into the unseen
    const auto d =
        robot::forceFieldCommand(p, {30, 0}, clearScan(), robot::defaultSonarRing(), lim);
    QVERIFY(d.v <= lim.max_v + 1e-12);
  }

  void align_shippedController_turnsTowardsThePtuWithinThePlatformLimit() {
    auto sys = core::fuzzy::FuzzySystem::fromFile(alignFile());
    QVERIFY2(sys.ok(), sys.ok() ? "" : sys.message().c_str());
    LimitsOnly platform({});
    StillPtu ptu;
    auto align = robot::AlignRobotToPtu::create(platform, ptu, *sys);
    QVERIFY2(align.ok(), align.ok() ? "" : align.message().c_str());
    constexpr double kDeg = std::numbers::pi / 180;
    QCOMPARE((*align)->turnRate(0.0), 0.0);
    QCOMPARE((*align)->turnRate(2 * kDeg), 0.0);  // dead band
    QVERIFY((*align)->turnRate(20 * kDeg) > 0);
    QVERIFY((*align)->turnRate(-20 * kDeg) < 0);
    QVERIFY(std::abs((*align)->turnRate(20 * kDeg) + (*align)->turnRate(-20 * kDeg)) < 1e-9);
    QVERIFY((*align)->turnRate(139 * kDeg) <= robot::PlatformLimits{}.max_omega);
  }

  void align_controllerFasterThanThePlatform_refusedWithBothFigures() {
    auto sys = core::fuzzy::FuzzySystem::fromFile(alignFile());
    QVERIFY(sys.ok());
    robot::PlatformLimits slow;
    slow.max_omega = 0.5;  // 28.6 deg/s, below the controller's 60 deg/s
    LimitsOnly platform(slow);
    StillPtu ptu;
    auto align = robot::AlignRobotToPtu::create(platform, ptu, *sys);
    QVERIFY(!align.ok());
    QVERIFY2(QString::fromStdString(align.message()).contains("turn-rate limit"),
             align.message().c_str());
  }

  void fixate_pointAhead_leftAndAbove_aimsThere() {
    robot::FixateGeometry g;
    g.mount.height = 1.2;
    const core::PtuLimits lim;
    const auto a = robot::fixateAngles(g, {2, 2, 1.7}, 0.5, lim);
    QVERIFY(std::abs(a.pan - std::numbers::pi / 4) < 1e-9);
    const auto b = robot::fixateAngles(g, {2, -2, 1.7}, 0.5, lim);
    QVERIFY(std::abs(b.pan + std::numbers::pi / 4) < 1e-9);
    const auto behind = robot::fixateAngles(g, {-2, 0.01, 1.7}, 0.5, lim);
    QVERIFY(behind.pan <= lim.pan_max);  // clamped to the PTU's reach
    QVERIFY(a.tilt >= lim.tilt_min && a.tilt <= lim.tilt_max);
    // The head (1.7 m + margin) is inside the image: its elevation ≤ tilt + half the field.
    const double head = std::atan2(1.7 + g.head_margin - 1.2, std::sqrt(8.0));
    QVERIFY(head <= a.tilt + g.half_vfov + 1e-9);
  }
};

QTEST_APPLESS_MAIN(TestBehaviours)
#include "tst_behaviours.moc"
