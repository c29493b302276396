#pragma once
// One plan-view map drawn in base_link (robot at the origin, forward up, left to the left)
// with the vector layers on top; wheel zooms about the cursor, drag pans, hover reads the
// cell under the cursor. Several canvases can share one view (PlanViewMapView keeps them in
// step through viewChanged / setView). GUI thread only.
#include <QImage>
#include <QWidget>

#include "core/maps/plan_view_maps.h"
#include "widgets/map_layer.h"
#include "widgets/plan_view_scene.h"

namespace heed::widgets {

struct PlanViewLayers {
  bool grid = true, fov = true, robot = true, candidates = true, tracks = true;
};

class PlanViewCanvas : public QWidget {
  Q_OBJECT
 public:
  PlanViewCanvas(MapKind kind, QWidget* parent = nullptr);

  MapKind kind() const { return kind_; }
  void setMaps(const core::PlanViewMaps& maps);  // shares the pixels (cv::Mat)
  void setStyle(const MapStyle& style);
  const MapStyle& style() const { return style_; }
  DisplayRange range() const { return range_; }
  void setScene(const PlanViewScene* scene);  // not owned; must outlive the canvas
  void setLayers(const PlanViewLayers& layers);

  // The view: metres per pixel and the base_link point at the widget centre.
  double pixelsPerMetre() const { return scale_; }
  Eigen::Vector2d centre() const { return centre_; }
  void setView(double pixels_per_metre, const Eigen::Vector2d& centre);
  // The whole map extent in view; the view keeps fitting itself to the widget's size until
  // the operator zooms or pans (middle click fits again).
  void fitToMap();
  QTransform baseToScreen() const;
  QPointF toScreen(const Eigen::Vector2d& base) const;
  Eigen::Vector2d toBase(const QPointF& screen) const;
  // "x 1.23 m  y −0.40 m  likelihood 0.82" for a screen point (empty outside the map).
  QString readout(const QPointF& screen) const;
  QString hoverText() const { return hover_; }

  QSize sizeHint() const override { return {420, 420}; }
  QSize minimumSizeHint() const override { return {160, 160}; }

 signals:
  void viewChanged(double pixels_per_metre, const Eigen::Vector2d& centre);
  void hovered(const QString& readout);
  void personSelected(int track_id);  // a click (not a drag) on a track

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void rebuildImage();
  void colorizeMap();
  QTransform imageToScreen() const;
  void drawReadout(QPainter& p) const;

  MapKind kind_;
  MapStyle style_;
  core::PlanViewMaps maps_;
  QImage image_;
  bool image_dirty_ = false;
  DisplayRange range_;
  const PlanViewScene* scene_ = nullptr;
  PlanViewLayers layers_;
  double scale_ = 60;  // px per m
  Eigen::Vector2d centre_{3, 0};
  bool fitted_ = false;  // the operator (or setView) placed the view: do not refit
  bool dragging_ = false;
  QPointF drag_from_;
  QPointF press_at_;
  QString hover_;
  QPointF hover_at_;
  bool hovering_ = false;
};

}  // namespace heed::widgets
