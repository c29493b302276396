// The robot view draws the sonar ring from the mounts and ranges, the odometry trail, the
// PTU against its limits and the emergency-stop state.
#include <QtTest>

#include <numbers>

#include "widgets/robot_view.h"

using namespace heed::widgets;

class TestRobotView : public QObject {
  Q_OBJECT

  static heed::net::RobotState state() {
    heed::net::RobotState s;
    s.pose = {1.0, 2.0, 0.0};
    s.sonar.assign(16, 5.0);
    s.sonar[3] = 0.3;  // the front sonar at +10°: something close ahead
    s.active_skill = "FollowPerson";
    s.behaviours = {
        {"FixatePoint", "running"}, {"ApproachTarget", "running"}, {"InspectAround", "idle"}};
    return s;
  }

 private slots:
  void pioneerRing_hasSixteenSonarsOnTheRing() {
    const auto ring = pioneerSonarRing();
    QCOMPARE(ring.size(), size_t(16));
    QVERIFY(std::abs(ring[0].angle - std::numbers::pi / 2) < 1e-9);
    QVERIFY(std::abs(std::hypot(ring[0].x - 0.05, ring[0].y) - 0.22) < 1e-9);
  }

  void closeSonarReturn_isDrawnRedAheadOfTheRobot() {
    RobotView view;
    view.resize(700, 450);
    view.setState(state());
    const QImage img = view.grab().toImage();
    // Ahead of the robot by 0.3 m + its mount (0.27 m) lies the near return's wedge tip; half-way
    // is inside it.
    const auto mount = pioneerSonarRing()[3];
    const double a = mount.angle;
    const QPointF inside =
        view.toWidget(1.0 + mount.x + 0.2 * std::cos(a), 2.0 + mount.y + 0.2 * std::sin(a));
    const QColor c(img.pixel(inside.toPoint()));
    QVERIFY2(c.red() > c.green() + 40 && c.red() > c.blue() + 40, qPrintable(c.name()));
    QVERIFY(view.statusText().contains(QStringLiteral("Skill: FollowPerson")));
    QVERIFY(view.statusText().contains(QStringLiteral("FixatePoint: running")));
  }

  void emergencyStop_isAnnouncedInRed() {
    RobotView view;
    view.resize(700, 450);
    auto s = state();
    s.emergency_stop = true;
    view.setState(s);
    QVERIFY(view.statusText().startsWith(QStringLiteral("EMERGENCY STOP ENGAGED")));
    const QImage img = view.grab().toImage();
    const QRectF plot = view.plotRect();
    const QColor banner(
        img.pixel(static_cast<int>(plot.left() + 14), static_cast<int>(plot.top() + 14)));
    QVERIFY2(banner.red() > 180 && banner.green() < 40, qPrintable(banner.name()));
  }

  void wheel_zoomsWithinLimits() {
    RobotView view;
    const double before = view.viewSpan();
    QWheelEvent in(QPointF(50, 50), QPointF(50, 50), {}, QPoint(0, 240), Qt::NoButton,
                   Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(&view, &in);
    QVERIFY(view.viewSpan() < before);
    for (int i = 0; i < 50; ++i) QCoreApplication::sendEvent(&view, &in);
    QCOMPARE(view.viewSpan(), 2.0);
  }

  void trail_growsWhenTheRobotMoves() {
    RobotView view;
    auto s = state();
    for (int i = 0; i < 10; ++i) {
      s.pose.x = 1.0 + 0.1 * i;
      view.setState(s);
    }
    view.setState(s);
    QCOMPARE(view.trailLength(), 10);
  }
};

QTEST_MAIN(TestRobotView)
#include "tst_robot_view.moc"
