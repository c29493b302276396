#include "widgets/plan_view_overlay.h"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "widgets/halo_text.h"
#include "widgets/track_palette.h"

namespace heed::widgets::overlay {

namespace {

QPointF pt(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

QPen cosmetic(const QColor& c, double width, Qt::PenStyle style = Qt::SolidLine) {
  QPen pen(c, width, style);
  pen.setCosmetic(true);
  return pen;
}

Eigen::Vector2d rotate(const Eigen::Vector2d& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace

void drawMetricGrid(QPainter& p, const QTransform& to_screen, const QRectF& area) {
  const QTransform to_base = to_screen.inverted();
  const QRectF box = to_base.mapRect(area);  // base_link box covering the screen
  const double px_per_m = std::hypot(to_screen.m11(), to_screen.m12());
  const double step = px_per_m >= 12 ? 1.0 : 5.0;
  const QFontMetrics fm(p.font());
  // Label every line while labels fit between them, else every 2nd, 5th … line.
  const double room = fm.horizontalAdvance(QStringLiteral("y −10 m")) + 8;
  double every = step;
  for (double m : {1.0, 2.0, 5.0, 10.0, 20.0})
    if ((every = m * step) * px_per_m >= room) break;
  auto labelled = [every](double v) { return std::abs(std::remainder(v, every)) < 1e-6; };
  auto metres = [](double v) {
    QString s = QString::number(v, 'f', 0);
    if (s.startsWith(QLatin1Char('-'))) s.replace(0, 1, QChar(0x2212));
    return s;
  };
  p.save();
  for (double x = std::ceil(box.left() / step) * step; x <= box.right(); x += step) {
    // Lines of constant forward distance x run horizontally on screen.
    const QLineF line = to_screen.map(QLineF(x, box.top(), x, box.bottom()));
    const bool axis = std::abs(x) < 1e-9;
    p.setPen(QPen(QColor(255, 255, 255, axis ? 140 : 70), axis ? 1.5 : 1.0));
    p.drawLine(line);
    const QPointF at = to_screen.map(QPointF(x, 0));
    if (labelled(x) && at.y() - fm.height() > area.top())
      drawHaloText(p, QPointF(area.left() + 3, at.y() - 3), QStringLiteral("x %1 m").arg(metres(x)),
                   Qt::white);
  }
  for (double y = std::ceil(box.top() / step) * step; y <= box.bottom(); y += step) {
    const QLineF line = to_screen.map(QLineF(box.left(), y, box.right(), y));
    const bool axis = std::abs(y) < 1e-9;
    p.setPen(QPen(QColor(255, 255, 255, axis ? 140 : 70), axis ? 1.5 : 1.0));
    p.drawLine(line);
    const QPointF at = to_screen.map(QPointF(0, y));
    const QString text = QStringLiteral("y %1 m").arg(metres(y));
    if (labelled(y) && at.x() + 3 + fm.horizontalAdvance(text) < area.right())
      drawHaloText(p, QPointF(at.x() + 3, area.bottom() - fm.descent() - 2), text, Qt::white);
  }
  p.restore();
}

void drawFov(QPainter& p, const QTransform& to_screen, const CameraFov& fov) {
  if (!fov.known) return;
  const Eigen::Vector2d o = fov.position;
  const double half = fov.horizontal / 2;
  QPolygonF wedge;
  wedge << to_screen.map(pt(o));
  for (int i = 0; i <= 24; ++i) {
    const double a = fov.heading - half + fov.horizontal * i / 24.0;
    wedge << to_screen.map(pt(o + fov.range * Eigen::Vector2d(std::cos(a), std::sin(a))));
  }
  p.save();
  // Outline only: a fill would shift the map's colours away from the colour bar's.
  p.setPen(cosmetic(QColor(255, 255, 255, 170), 1.2, Qt::DashLine));
  p.setBrush(Qt::NoBrush);
  p.drawPolygon(wedge);
  p.restore();
}

void drawRobot(QPainter& p, const QTransform& to_screen, double radius) {
  p.save();
  p.setTransform(to_screen, true);
  p.setPen(cosmetic(Qt::black, 1.5));
  p.setBrush(QColor(230, 230, 230, 220));
  p.drawEllipse(QPointF(0, 0), radius, radius);
  QPolygonF heading;  // an arrow along +x, the robot's forward direction
  heading << QPointF(radius * 1.35, 0) << QPointF(radius * 0.2, radius * 0.45)
          << QPointF(radius * 0.2, -radius * 0.45);
  p.setBrush(QColor(220, 40, 40));
  p.drawPolygon(heading);
  p.restore();
}

void drawCandidates(QPainter& p, const QTransform& to_screen,
                    const std::vector<core::PersonCandidate>& candidates) {
  p.save();
  for (const auto& c : candidates) {
    const QPointF at = to_screen.map(pt(c.base));
    const QColor colour = c.face ? QColor(80, 230, 80) : QColor(255, 255, 255);
    p.setPen(cosmetic(Qt::black, 3));
    p.drawLine(at + QPointF(-6, -6), at + QPointF(6, 6));
    p.drawLine(at + QPointF(-6, 6), at + QPointF(6, -6));
    p.setPen(cosmetic(colour, 1.5));
    p.drawLine(at + QPointF(-6, -6), at + QPointF(6, 6));
    p.drawLine(at + QPointF(-6, 6), at + QPointF(6, -6));
  }
  p.restore();
}

Ellipse sigmaEllipse(const Eigen::Matrix2d& covariance, double sigmas) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(0.5 *
                                                          (covariance + covariance.transpose()));
  const Eigen::Vector2d l = es.eigenvalues().cwiseMax(0.0);  // ascending
  const Eigen::Vector2d v = es.eigenvectors().col(1);
  return {sigmas * std::sqrt(l(1)), sigmas * std::sqrt(l(0)), std::atan2(v.y(), v.x())};
}

void drawTracks(QPainter& p, const QTransform& to_screen, const PlanViewScene& scene) {
  const core::Pose2D& pose = scene.robot_pose;
  p.save();
  for (const auto& t : scene.tracks) {
    const QColor colour = trackColor(t.id);
    const bool selected = t.id == scene.selected_track;
    const bool lost = t.state == core::TrackState::Lost;
    if (auto trail = scene.trails.find(t.id);
        trail != scene.trails.end() && trail->second.size() > 1) {
      QPolygonF line;
      for (const auto& o : trail->second) line << to_screen.map(pt(core::odomToBase2D(pose, o)));
      p.setPen(cosmetic(colour, selected ? 2.5 : 1.5));
      p.setBrush(Qt::NoBrush);
      p.drawPolyline(line);
    }
    // 2σ ellipse of the position covariance, turned from odom into base_link.
    const Ellipse e = sigmaEllipse(t.P.topLeftCorner<2, 2>());
    p.save();
    QTransform local;
    local.translate(t.base.x(), t.base.y());
    local.rotateRadians(e.angle - pose.theta);
    p.setTransform(local * to_screen);
    p.setPen(cosmetic(colour, selected ? 2.5 : 1.5, lost ? Qt::DashLine : Qt::SolidLine));
    p.setBrush(QColor(colour.red(), colour.green(), colour.blue(), 40));
    p.drawEllipse(QPointF(0, 0), std::max(e.major, 0.01), std::max(e.minor, 0.01));
    p.restore();
    // Where the constant-velocity model puts the person after the prediction horizon.
    const Eigen::Vector2d v = rotate(t.x.tail<2>(), -pose.theta);
    const QPointF at = to_screen.map(pt(t.base));
    const QPointF ahead = to_screen.map(pt(t.base + scene.prediction_horizon * v));
    p.setPen(cosmetic(colour, 1.5, Qt::DashLine));
    p.drawLine(at, ahead);
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(ahead, 3.5, 3.5);
    // The person: a filled disc (hollow while lost), ringed white when selected.
    p.setPen(cosmetic(selected ? Qt::white : Qt::black, selected ? 2.5 : 1.2));
    p.setBrush(lost ? QBrush(Qt::NoBrush) : QBrush(colour));
    p.drawEllipse(at, 6, 6);
    drawHaloText(p, at + QPointF(9, -7), QString::number(t.id), colour.lighter(130));
  }
  p.restore();
}

}  // namespace heed::widgets::overlay
