#include "widgets/plan_view_canvas.h"

#include <algorithm>
#include <cmath>

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include "widgets/plan_view_overlay.h"

namespace heed::widgets {

PlanViewCanvas::PlanViewCanvas(MapKind kind, QWidget* parent)
    : QWidget(parent), kind_(kind), style_(defaultStyle(kind)) {
  setMouseTracking(true);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setCursor(Qt::CrossCursor);
}

void PlanViewCanvas::setMaps(const core::PlanViewMaps& maps) {
  maps_ = maps;
  rebuildImage();
  if (!fitted_) fitToMap();
  if (hovering_) {  // a still cursor reads the new frame's value
    hover_ = readout(hover_at_);
    emit hovered(hover_);
  }
  update();
}

void PlanViewCanvas::setStyle(const MapStyle& style) {
  style_ = style;
  rebuildImage();
  update();
}

void PlanViewCanvas::setScene(const PlanViewScene* scene) {
  scene_ = scene;
  update();
}

void PlanViewCanvas::setLayers(const PlanViewLayers& layers) {
  layers_ = layers;
  update();
}

void PlanViewCanvas::rebuildImage() {
  // The range now (the colour bar shows it), the colours when next painted: a hidden panel
  // costs one pass over its map per frame, not a colorized image.
  range_ = displayRange(maps_, kind_, style_);
  image_dirty_ = true;
}

void PlanViewCanvas::colorizeMap() {
  image_dirty_ = false;
  const cv::Mat& m = mapOf(maps_, kind_);
  if (m.empty() || m.type() != CV_32FC1) {
    image_ = {};
    return;
  }
  // Row r of the map is forward distance: flipped so that far is at the top of the image,
  // into the same pixels every frame.
  const double k = displayScale(maps_, kind_, style_);
  colorizeInto(image_, m, Colormap(style_.colormap), range_.lo / k, range_.hi / k, true);
}

void PlanViewCanvas::setView(double pixels_per_metre, const Eigen::Vector2d& centre) {
  scale_ = std::clamp(pixels_per_metre, 2.0, 4000.0);
  centre_ = centre;
  fitted_ = true;
  update();
}

void PlanViewCanvas::fitToMap() {
  const auto& g = maps_.grid;
  // The map's corners in base_link (it turns with the PTU pan), framed with the robot.
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  for (double mx : {g.x_min, g.x_max})
    for (double my : {g.y_min, g.y_max}) {
      const double c = std::cos(g.yaw), s = std::sin(g.yaw);
      const double x = c * mx - s * my, y = s * mx + c * my;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  x0 -= 0.7, y0 -= 0.2, y1 += 0.2, x1 += 0.3;  // room for the robot and the labels
  const double sx = width() / std::max(0.1, y1 - y0), sy = height() / std::max(0.1, x1 - x0);
  scale_ = std::clamp(std::min(sx, sy), 2.0, 4000.0);
  centre_ = {(x0 + x1) / 2, (y0 + y1) / 2};
  update();
}

QTransform PlanViewCanvas::baseToScreen() const {
  // Screen x grows to the robot's right (−y), screen y grows backwards (−x).
  const double ox = width() / 2.0 + scale_ * centre_.y();
  const double oy = height() / 2.0 + scale_ * centre_.x();
  return QTransform(0, -scale_, -scale_, 0, ox, oy);
}

QPointF PlanViewCanvas::toScreen(const Eigen::Vector2d& base) const {
  return baseToScreen().map(QPointF(base.x(), base.y()));
}

Eigen::Vector2d PlanViewCanvas::toBase(const QPointF& screen) const {
  const QPointF b = baseToScreen().inverted().map(screen);
  return {b.x(), b.y()};
}

QTransform PlanViewCanvas::imageToScreen() const {
  const auto& g = maps_.grid;
  // Image pixel (u, v) ↦ map frame (x_max − δ·v, y_max − δ·u) ↦ base_link (turned by yaw).
  const QTransform to_map(0, -g.cell, -g.cell, 0, g.x_max, g.y_max);
  QTransform to_base;
  to_base.rotateRadians(g.yaw);
  return to_map * to_base * baseToScreen();
}

QString PlanViewCanvas::readout(const QPointF& screen) const {
  const Eigen::Vector2d b = toBase(screen);
  auto metres = [](double v) {
    QString s = QString::number(v, 'f', 2);
    if (s.startsWith(QLatin1Char('-'))) s.replace(0, 1, QChar(0x2212));
    return s;
  };
  QString text = QStringLiteral("x %1 m  y %2 m").arg(metres(b.x()), metres(b.y()));
  const cv::Mat& m = mapOf(maps_, kind_);
  int row = 0, col = 0;
  if (m.empty() || !maps_.grid.toCell(b, row, col) || row >= m.rows || col >= m.cols) return text;
  const double v = m.at<float>(row, col) * displayScale(maps_, kind_, style_);
  const QString unit = kind_ == MapKind::Height                              ? QStringLiteral(" m")
                       : (kind_ == MapKind::Occupancy && !style_.normalised) ? QStringLiteral(" m²")
                                                                             : QString();
  const int precision = kind_ == MapKind::Occupancy && !style_.normalised ? 5 : 3;
  return text + QStringLiteral("  %1 %2%3")
                    .arg(mapTitle(kind_).toLower(), QString::number(v, 'g', precision), unit);
}

void PlanViewCanvas::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(40, 40, 44));
  if (image_dirty_) colorizeMap();
  if (!image_.isNull()) {
    p.save();
    p.setTransform(imageToScreen());
    p.drawImage(QPointF(0, 0), image_);  // nearest neighbour: every cell stays a square
    p.restore();
  } else {
    p.setPen(Qt::lightGray);
    p.drawText(rect(), Qt::AlignCenter, tr("no %1 map yet").arg(mapTitle(kind_).toLower()));
  }
  p.setRenderHint(QPainter::Antialiasing);
  const QTransform to_screen = baseToScreen();
  if (layers_.grid) overlay::drawMetricGrid(p, to_screen, QRectF(rect()));
  if (scene_) {
    if (layers_.fov) overlay::drawFov(p, to_screen, scene_->fov);
    if (layers_.candidates) overlay::drawCandidates(p, to_screen, scene_->candidates);
    if (layers_.tracks) overlay::drawTracks(p, to_screen, *scene_);
  }
  if (layers_.robot) overlay::drawRobot(p, to_screen, scene_ ? scene_->robot_radius : 0.25);
  drawReadout(p);
}

void PlanViewCanvas::drawReadout(QPainter& p) const {
  const QFontMetrics fm(font());
  const QString title = mapTitle(kind_);
  const int w = fm.horizontalAdvance(title) + 12;
  QRect box(width() - w - 6, 6, w, fm.height() + 6);  // top right: the x labels run down the left
  p.fillRect(box, QColor(0, 0, 0, 150));
  p.setPen(Qt::white);
  p.drawText(box, Qt::AlignCenter, title);
  if (hover_.isEmpty()) return;
  box = QRect(6, height() - fm.height() - 28, fm.horizontalAdvance(hover_) + 12, fm.height() + 6);
  p.fillRect(box, QColor(0, 0, 0, 170));
  p.drawText(box, Qt::AlignCenter, hover_);
}

void PlanViewCanvas::wheelEvent(QWheelEvent* event) {
  const QPointF at = event->position();
  const Eigen::Vector2d before = toBase(at);
  const double factor = std::pow(1.0015, event->angleDelta().y());
  scale_ = std::clamp(scale_ * factor, 2.0, 4000.0);
  // Keep the point under the cursor where it is.
  const Eigen::Vector2d after = toBase(at);
  centre_ += before - after;
  fitted_ = true;
  update();
  emit viewChanged(scale_, centre_);
  event->accept();
}

void PlanViewCanvas::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    dragging_ = true;
    drag_from_ = press_at_ = event->position();
    setCursor(Qt::ClosedHandCursor);
  } else if (event->button() == Qt::MiddleButton) {
    fitted_ = false;  // follow the widget's size again
    fitToMap();
    emit viewChanged(scale_, centre_);
  }
}

void PlanViewCanvas::mouseMoveEvent(QMouseEvent* event) {
  if (dragging_) {
    const Eigen::Vector2d d = toBase(event->position()) - toBase(drag_from_);
    centre_ -= d;
    drag_from_ = event->position();
    fitted_ = true;
    emit viewChanged(scale_, centre_);
  }
  hover_at_ = event->position();
  hovering_ = true;
  hover_ = readout(hover_at_);
  emit hovered(hover_);
  update();
}

void PlanViewCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  dragging_ = false;
  setCursor(Qt::CrossCursor);
  const QPointF at = event->position();
  if (!scene_ || std::hypot(at.x() - press_at_.x(), at.y() - press_at_.y()) > 3) return;  // a drag
  int best = -1;
  double best_d = 12;  // px
  for (const auto& t : scene_->tracks) {
    const QPointF p = toScreen(t.base);
    const double d = std::hypot(p.x() - at.x(), p.y() - at.y());
    if (d < best_d) best = t.id, best_d = d;
  }
  if (best >= 0) emit personSelected(best);
}

void PlanViewCanvas::leaveEvent(QEvent*) {
  hovering_ = false;
  hover_.clear();
  update();
}

void PlanViewCanvas::resizeEvent(QResizeEvent*) {
  if (!fitted_) fitToMap();
}

}  // namespace heed::widgets
