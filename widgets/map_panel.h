#pragma once
// One map of the plan view with its controls: colormap, automatic or fixed range, the
// occupancy unit, and the colour bar with the quantity and unit beside the canvas.
// GUI thread only.
#include <QWidget>

#include "widgets/map_layer.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;

namespace heed::widgets {

class ColorBar;
class PlanViewCanvas;

class MapPanel : public QWidget {
  Q_OBJECT
 public:
  explicit MapPanel(MapKind kind, QWidget* parent = nullptr);

  MapKind kind() const { return kind_; }
  PlanViewCanvas* canvas() const { return canvas_; }
  ColorBar* colorBar() const { return bar_; }
  void setMaps(const core::PlanViewMaps& maps);
  void setStyle(const MapStyle& style);
  MapStyle style() const;

 private:
  void styleEdited();
  void refreshBar();

  MapKind kind_;
  PlanViewCanvas* canvas_;
  ColorBar* bar_;
  QComboBox* colormap_;
  QComboBox* unit_ = nullptr;  // occupancy only
  QCheckBox* auto_;
  QDoubleSpinBox* lo_;
  QDoubleSpinBox* hi_;
};

}  // namespace heed::widgets
