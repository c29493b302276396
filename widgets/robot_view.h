#pragma once
// The robot as the operator needs to see it: its pose and odometry trail in odom, the sonar
// ring (each beam a wedge from its mount, as long as its range), the PTU's pan and tilt
// against their limits, the active skill and behaviours, and the emergency-stop state. Fed
// net::RobotState on the GUI thread; the sonar mounts come from the robot's configuration
// (a Pioneer-style ring by default).
#include <deque>
#include <vector>

#include <QWidget>

#include "net/telemetry_messages.h"

namespace heed::widgets {

struct SonarMount {
  double x = 0, y = 0;  // m, base_link
  double angle = 0;     // rad, beam axis (0 = forward, + = left)
};

// 8 front sonars at ±90, ±50, ±30, ±10° and 8 rear ones mirrored, on a 0.22 m ring (the
// robot's own default layout).
std::vector<SonarMount> pioneerSonarRing();

class RobotView : public QWidget {
  Q_OBJECT
 public:
  explicit RobotView(QWidget* parent = nullptr);

  void setSonarMounts(const std::vector<SonarMount>& mounts);
  void setSonarLimits(double max_range, double beam_width);  // m, rad
  void setRobotRadius(double metres) {
    radius_ = metres;
    update();
  }
  const net::RobotState& state() const { return state_; }
  int trailLength() const { return static_cast<int>(trail_.size()); }
  // The drawing of the robot (trail, ring) in widget coordinates, and its scale.
  QRectF plotRect() const;
  QPointF toWidget(double odom_x, double odom_y) const;
  QString statusText() const;                     // skill, behaviours and E-stop as shown
  double viewSpan() const { return view_span_; }  // m across the plot

  QSize sizeHint() const override { return {420, 420}; }

 public slots:
  void setState(const heed::net::RobotState& state);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;  // zoom: 2 to 30 m across

 private:
  void drawTrail(QPainter& p) const;
  void drawSonars(QPainter& p) const;
  void drawRobot(QPainter& p) const;
  void drawPtu(QPainter& p, const QRectF& area) const;
  void drawStatus(QPainter& p, const QRectF& area) const;

  net::RobotState state_;
  bool has_state_ = false;
  std::deque<core::Pose2D> trail_;
  std::vector<SonarMount> mounts_ = pioneerSonarRing();
  double max_range_ = 5.0, beam_width_ = 0.44, radius_ = 0.25;
  double view_span_ = 8.0;  // m shown across the plot
};

}  // namespace heed::widgets
