#include "widgets/robot_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

namespace heed::widgets {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr int kTrailMax = 2000;      // poses kept
constexpr double kTrailStep = 0.02;  // m between kept poses
constexpr double kPanelWidth = 190;  // px, the PTU and status column

QColor stateColour(const std::string& state) {
  if (state == "running") return QColor(30, 150, 30);
  if (state == "failed") return QColor(200, 30, 30);
  return QColor(120, 120, 120);
}
}  // namespace

std::vector<SonarMount> pioneerSonarRing() {
  const double front[8] = {90, 50, 30, 10, -10, -30, -50, -90};
  const double r = 0.22;
  std::vector<SonarMount> ring;
  for (double a : front)
    ring.push_back({0.05 + r * std::cos(a * kDeg), r * std::sin(a * kDeg), a * kDeg});
  for (double a : front) {
    const double b = (180.0 - a) * kDeg;
    ring.push_back({-0.05 + r * std::cos(b), r * std::sin(b), std::remainder(b, 2 * kPi)});
  }
  return ring;
}

RobotView::RobotView(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setMinimumSize(360, 260);
}

void RobotView::setSonarMounts(const std::vector<SonarMount>& mounts) {
  mounts_ = mounts;
  update();
}

void RobotView::setSonarLimits(double max_range, double beam_width) {
  max_range_ = max_range;
  beam_width_ = beam_width;
  update();
}

void RobotView::setState(const net::RobotState& state) {
  state_ = state;
  has_state_ = true;
  if (trail_.empty() ||
      std::hypot(trail_.back().x - state.pose.x, trail_.back().y - state.pose.y) >= kTrailStep)
    trail_.push_back(state.pose);
  while (static_cast<int>(trail_.size()) > kTrailMax) trail_.pop_front();
  update();
}

QRectF RobotView::plotRect() const {
  const double w = std::max(100.0, width() - kPanelWidth - 8);
  const double side = std::min(w, height() - 8.0);
  return {4, (height() - side) / 2, side, side};
}

QPointF RobotView::toWidget(double x, double y) const {
  // Odom, centred on the robot, odom x up and y to the left (a map with the world fixed).
  const QRectF r = plotRect();
  const double s = r.width() / view_span_;
  return {r.center().x() - (y - state_.pose.y) * s, r.center().y() - (x - state_.pose.x) * s};
}

QString RobotView::statusText() const {
  QStringList lines;
  lines << (state_.emergency_stop ? tr("EMERGENCY STOP ENGAGED") : tr("E-stop released"));
  lines << tr("Skill: %1")
               .arg(state_.active_skill.empty() ? tr("none")
                                                : QString::fromStdString(state_.active_skill));
  for (const auto& b : state_.behaviours)
    lines << QStringLiteral("%1: %2").arg(QString::fromStdString(b.name),
                                          QString::fromStdString(b.state));
  return lines.join(QLatin1Char('\n'));
}

void RobotView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().color(QPalette::Window));
  const QRectF plot = plotRect();
  p.fillRect(plot, QColor(250, 250, 248));
  p.setRenderHint(QPainter::Antialiasing);
  p.save();
  p.setClipRect(plot);
  // 1 m grid of odom.
  p.setPen(QColor(0, 0, 0, 30));
  const double half = view_span_ / 2;
  for (double g = std::floor(state_.pose.x - half); g <= state_.pose.x + half; g += 1.0)
    p.drawLine(toWidget(g, state_.pose.y - half), toWidget(g, state_.pose.y + half));
  for (double g = std::floor(state_.pose.y - half); g <= state_.pose.y + half; g += 1.0)
    p.drawLine(toWidget(state_.pose.x - half, g), toWidget(state_.pose.x + half, g));
  drawTrail(p);
  drawSonars(p);
  drawRobot(p);
  p.restore();
  p.setPen(palette().color(QPalette::WindowText));
  p.drawRect(plot);
  p.drawText(plot.adjusted(6, 4, -6, -4), Qt::AlignLeft | Qt::AlignBottom,
             tr("odom  x %1 m  y %2 m  θ %3°   grid 1 m")
                 .arg(state_.pose.x, 0, 'f', 2)
                 .arg(state_.pose.y, 0, 'f', 2)
                 .arg(state_.pose.theta / kDeg, 0, 'f', 0));
  const QRectF panel(plot.right() + 8, 4, width() - plot.right() - 12, height() - 8);
  drawPtu(p, QRectF(panel.left(), panel.top(), panel.width(), 190));
  drawStatus(p, QRectF(panel.left(), panel.top() + 196, panel.width(), panel.height() - 196));
  if (state_.emergency_stop) {
    const QRectF banner(plot.left() + 10, plot.top() + 10, plot.width() - 20, 34);
    p.fillRect(banner, QColor(210, 0, 0, 230));
    QFont f = font();
    f.setBold(true);
    f.setPointSizeF(f.pointSizeF() * 1.4);
    p.setFont(f);
    p.setPen(Qt::white);
    p.drawText(banner, Qt::AlignCenter, tr("EMERGENCY STOP ENGAGED"));
    p.setFont(font());
  }
  if (!has_state_) {
    p.setPen(Qt::gray);
    p.drawText(plot, Qt::AlignCenter, tr("no robot state yet"));
  }
}

void RobotView::wheelEvent(QWheelEvent* event) {
  view_span_ = std::clamp(view_span_ * std::pow(1.0015, -event->angleDelta().y()), 2.0, 30.0);
  update();
  event->accept();
}

void RobotView::drawTrail(QPainter& p) const {
  if (trail_.size() < 2) return;
  QPolygonF line;
  for (const auto& pose : trail_) line << toWidget(pose.x, pose.y);
  p.setPen(QPen(QColor(40, 90, 200), 2));
  p.drawPolyline(line);
}

void RobotView::drawSonars(QPainter& p) const {
  const auto& pose = state_.pose;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double scale = plotRect().width() / view_span_;
  for (size_t i = 0; i < mounts_.size() && i < state_.sonar.size(); ++i) {
    const SonarMount& m = mounts_[i];
    const double range = std::clamp(state_.sonar[i], 0.0, max_range_);
    const QPointF at = toWidget(pose.x + c * m.x - s * m.y, pose.y + s * m.x + c * m.y);
    // Odom heading of the beam, drawn in the widget's frame (odom x up, y left).
    const double heading = pose.theta + m.angle;
    const double qt_angle =
        (heading / kDeg) + 90.0;  // Qt: degrees counter-clockwise from 3 o'clock
    const double r = range * scale;
    QPainterPath wedge;
    wedge.moveTo(at);
    wedge.arcTo(QRectF(at.x() - r, at.y() - r, 2 * r, 2 * r), qt_angle - beam_width_ / kDeg / 2,
                beam_width_ / kDeg);
    wedge.closeSubpath();
    const bool near = range < 0.5, free = range >= max_range_ - 1e-6;
    const QColor colour = near   ? QColor(220, 40, 40)
                          : free ? QColor(150, 150, 150)
                                 : QColor(240, 150, 20);
    p.setPen(QPen(free ? QColor(170, 170, 170, 120) : colour, 1));
    p.setBrush(QColor(colour.red(), colour.green(), colour.blue(), free ? 18 : 80));
    p.drawPath(wedge);
  }
}

void RobotView::drawRobot(QPainter& p) const {
  const QPointF at = toWidget(state_.pose.x, state_.pose.y);
  const double r = radius_ * plotRect().width() / view_span_;
  p.setPen(QPen(Qt::black, 1.5));
  p.setBrush(QColor(220, 220, 220));
  p.drawEllipse(at, r, r);
  const double h = state_.pose.theta;  // heading: up on screen is odom +x
  const QPointF tip = toWidget(state_.pose.x + 1.4 * radius_ * std::cos(h),
                               state_.pose.y + 1.4 * radius_ * std::sin(h));
  p.setPen(QPen(QColor(200, 30, 30), 3));
  p.drawLine(at, tip);
  // The camera's direction: the PTU pan on top of the heading.
  const double cam = h + state_.ptu.pan;
  const QPointF look =
      toWidget(state_.pose.x + 0.8 * std::cos(cam), state_.pose.y + 0.8 * std::sin(cam));
  p.setPen(QPen(QColor(30, 120, 200), 2, Qt::DashLine));
  p.drawLine(at, look);
}

void RobotView::drawPtu(QPainter& p, const QRectF& area) const {
  const auto& lim = state_.ptu_limits;
  const QFontMetrics fm(font());
  p.setPen(palette().color(QPalette::WindowText));
  QFont bold = font();
  bold.setBold(true);
  p.setFont(bold);
  p.drawText(QPointF(area.left(), area.top() + fm.ascent()), tr("Pan-tilt unit"));
  p.setFont(font());
  // Pan: a dial seen from above, forward up, + = left; the reachable arc is drawn thick.
  const double r = std::min(area.width() - 60, area.height() - 2.0 * fm.height() - 30) / 2;
  const QPointF c(area.left() + r + 6, area.top() + fm.height() + 10 + r);
  const QRectF dial(c.x() - r, c.y() - r, 2 * r, 2 * r);
  p.setPen(QPen(QColor(200, 200, 200), 6));
  p.drawEllipse(dial);
  p.setPen(QPen(QColor(90, 160, 90), 6, Qt::SolidLine, Qt::FlatCap));
  const double start = 90 + lim.pan_min / kDeg, span = (lim.pan_max - lim.pan_min) / kDeg;
  p.drawArc(dial, static_cast<int>(start * 16), static_cast<int>(span * 16));
  const double a = (90 + state_.ptu.pan / kDeg) * kDeg;
  const bool at_limit =
      state_.ptu.pan <= lim.pan_min + 1e-3 || state_.ptu.pan >= lim.pan_max - 1e-3;
  p.setPen(QPen(at_limit ? QColor(200, 0, 0) : Qt::black, 2.5));
  p.drawLine(c, c + QPointF(r * std::cos(a), -r * std::sin(a)));
  p.setPen(palette().color(QPalette::WindowText));
  p.drawText(QPointF(area.left(), dial.bottom() + fm.height() + 4),
             tr("pan %1° (%2…%3)")
                 .arg(state_.ptu.pan / kDeg, 0, 'f', 0)
                 .arg(lim.pan_min / kDeg, 0, 'f', 0)
                 .arg(lim.pan_max / kDeg, 0, 'f', 0));
  // Tilt: a vertical scale between its limits, up = up.
  const QRectF bar(area.right() - 34, dial.top(), 10, dial.height());
  p.setPen(Qt::black);
  p.setBrush(QColor(90, 160, 90, 120));
  p.drawRect(bar);
  const double t = (state_.ptu.tilt - lim.tilt_min) / std::max(1e-9, lim.tilt_max - lim.tilt_min);
  const double y = bar.bottom() - std::clamp(t, 0.0, 1.0) * bar.height();
  p.setPen(QPen(t <= 0 || t >= 1 ? QColor(200, 0, 0) : Qt::black, 3));
  p.drawLine(QPointF(bar.left() - 5, y), QPointF(bar.right() + 5, y));
  p.setPen(palette().color(QPalette::WindowText));
  const double zero = bar.bottom() - (0 - lim.tilt_min) /
                                         std::max(1e-9, lim.tilt_max - lim.tilt_min) * bar.height();
  p.drawLine(QPointF(bar.right(), zero), QPointF(bar.right() + 4, zero));
  p.drawText(QPointF(bar.right() + 6, zero + fm.ascent() / 2.0), QStringLiteral("0"));
  p.drawText(QPointF(area.left(), dial.bottom() + 2 * fm.height() + 6),
             tr("tilt %1° (%2…%3)")
                 .arg(state_.ptu.tilt / kDeg, 0, 'f', 0)
                 .arg(lim.tilt_min / kDeg, 0, 'f', 0)
                 .arg(lim.tilt_max / kDeg, 0, 'f', 0));
}

void RobotView::drawStatus(QPainter& p, const QRectF& area) const {
  const QFontMetrics fm(font());
  double y = area.top() + fm.ascent();
  const QRectF estop(area.left(), area.top(), area.width(), fm.height() + 8);
  p.fillRect(estop, state_.emergency_stop ? QColor(210, 0, 0) : QColor(40, 140, 40));
  p.setPen(Qt::white);
  p.drawText(estop, Qt::AlignCenter,
             state_.emergency_stop ? tr("E-STOP ENGAGED") : tr("E-stop released"));
  y = estop.bottom() + fm.height() + 4;
  p.setPen(palette().color(QPalette::WindowText));
  QFont bold = font();
  bold.setBold(true);
  p.setFont(bold);
  p.drawText(QPointF(area.left(), y),
             tr("Skill: %1")
                 .arg(state_.active_skill.empty() ? tr("none")
                                                  : QString::fromStdString(state_.active_skill)));
  p.setFont(font());
  y += fm.height() + 2;
  p.drawText(QPointF(area.left(), y), tr("v %1 m/s  ω %2°/s")
                                          .arg(state_.linear_velocity, 0, 'f', 2)
                                          .arg(state_.angular_velocity / kDeg, 0, 'f', 0));
  y += fm.height() + 4;
  for (const auto& b : state_.behaviours) {
    if (y > area.bottom()) break;
    p.setPen(Qt::NoPen);
    p.setBrush(stateColour(b.state));
    p.drawEllipse(QPointF(area.left() + 5, y - fm.ascent() / 2.0 + 1), 4, 4);
    p.setPen(palette().color(QPalette::WindowText));
    const QString text =
        fm.elidedText(QStringLiteral("%1: %2").arg(QString::fromStdString(b.name),
                                                   QString::fromStdString(b.state)),
                      Qt::ElideRight, static_cast<int>(area.width() - 14));
    p.drawText(QPointF(area.left() + 14, y), text);
    y += fm.height() + 2;
  }
}

}  // namespace heed::widgets
