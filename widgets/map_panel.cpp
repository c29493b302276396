#include "widgets/map_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "widgets/color_bar.h"
#include "widgets/plan_view_canvas.h"

namespace heed::widgets {

MapPanel::MapPanel(MapKind kind, QWidget* parent)
    : QWidget(parent),
      kind_(kind),
      canvas_(new PlanViewCanvas(kind, this)),
      bar_(new ColorBar(this)),
      colormap_(new QComboBox(this)),
      auto_(new QCheckBox(tr("auto"), this)),
      lo_(new QDoubleSpinBox(this)),
      hi_(new QDoubleSpinBox(this)) {
  colormap_->addItems(Colormap::names());
  colormap_->setToolTip(tr("Colormap"));
  auto_->setToolTip(tr("Range from the map's own values every frame"));
  for (QDoubleSpinBox* s : {lo_, hi_}) {
    s->setDecimals(kind == MapKind::Occupancy ? 4 : 2);
    s->setRange(-1e6, 1e6);
    s->setSingleStep(kind == MapKind::Occupancy ? 0.001 : 0.1);
    s->setKeyboardTracking(false);
  }
  lo_->setToolTip(tr("Value at the lowest colour"));
  hi_->setToolTip(tr("Value at the highest colour"));

  auto* controls = new QHBoxLayout;
  controls->setContentsMargins(0, 0, 0, 0);
  controls->addWidget(new QLabel(QStringLiteral("<b>%1</b>").arg(mapTitle(kind)), this));
  controls->addStretch(1);
  controls->addWidget(colormap_);
  if (kind == MapKind::Occupancy) {
    unit_ = new QComboBox(this);
    unit_->addItems({tr("m²"), tr("÷ cell area")});
    unit_->setToolTip(tr("Occupancy in m² of floor area seen, or divided by the cell's area"));
    controls->addWidget(unit_);
    connect(unit_, &QComboBox::currentIndexChanged, this, [this] { styleEdited(); });
  }
  controls->addWidget(auto_);
  controls->addWidget(lo_);
  controls->addWidget(new QLabel(QStringLiteral("–"), this));
  controls->addWidget(hi_);

  auto* body = new QHBoxLayout;
  body->setContentsMargins(0, 0, 0, 0);
  body->setSpacing(2);
  body->addWidget(canvas_, 1);
  body->addWidget(bar_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(controls);
  layout->addLayout(body, 1);

  connect(colormap_, &QComboBox::currentIndexChanged, this, [this] { styleEdited(); });
  connect(auto_, &QCheckBox::toggled, this, [this] { styleEdited(); });
  connect(lo_, &QDoubleSpinBox::valueChanged, this, [this] { styleEdited(); });
  connect(hi_, &QDoubleSpinBox::valueChanged, this, [this] { styleEdited(); });
  setStyle(defaultStyle(kind));
}

MapStyle MapPanel::style() const {
  MapStyle s;
  s.colormap = Colormap::fromName(colormap_->currentText());
  s.auto_range = auto_->isChecked();
  s.lo = lo_->value();
  s.hi = hi_->value();
  s.normalised = unit_ && unit_->currentIndex() == 1;
  return s;
}

void MapPanel::setStyle(const MapStyle& style) {
  {
    const QSignalBlocker b1(colormap_), b2(auto_), b3(lo_), b4(hi_);
    colormap_->setCurrentIndex(static_cast<int>(style.colormap));
    auto_->setChecked(style.auto_range);
    lo_->setValue(style.lo);
    hi_->setValue(style.hi);
    if (unit_) {
      const QSignalBlocker b5(unit_);
      unit_->setCurrentIndex(style.normalised ? 1 : 0);
    }
  }
  styleEdited();
}

void MapPanel::styleEdited() {
  const MapStyle s = style();
  lo_->setEnabled(!s.auto_range);
  hi_->setEnabled(!s.auto_range);
  canvas_->setStyle(s);
  refreshBar();
}

void MapPanel::setMaps(const core::PlanViewMaps& maps) {
  canvas_->setMaps(maps);
  refreshBar();
}

void MapPanel::refreshBar() {
  const MapStyle s = canvas_->style();
  const DisplayRange r = canvas_->range();
  bar_->setColormap(Colormap(s.colormap));
  bar_->setRange(r.lo, r.hi);
  bar_->setLabel(unitLabel(kind_, s));
  if (s.auto_range) {  // show the range in use
    const QSignalBlocker b1(lo_), b2(hi_);
    lo_->setValue(r.lo);
    hi_->setValue(r.hi);
  }
}

}  // namespace heed::widgets
