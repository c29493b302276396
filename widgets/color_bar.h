#pragma once
// A vertical colour bar: the colormap from its lowest (bottom) to its highest colour (top),
// ticks with values over [lo, hi] and the quantity with its unit written along the bar.
// GUI thread only.
#include <QWidget>

#include "widgets/colormap.h"

namespace heed::widgets {

class ColorBar : public QWidget {
  Q_OBJECT
 public:
  explicit ColorBar(QWidget* parent = nullptr);

  void setColormap(const Colormap& colormap);
  void setRange(double lo, double hi);
  void setLabel(const QString& label);  // e.g. "height (m)"
  double lo() const { return lo_; }
  double hi() const { return hi_; }
  const QString& label() const { return label_; }
  const Colormap& colormap() const { return colormap_; }
  // Where the gradient is drawn, in widget coordinates (tests sample its colours).
  QRect gradientRect() const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  Colormap colormap_;
  double lo_ = 0, hi_ = 1;
  QString label_;
};

// Tick values for [lo, hi]: "nice" steps (1, 2, 5 × 10^k) giving at most `max_ticks` ticks.
std::vector<double> niceTicks(double lo, double hi, int max_ticks);
// A tick value as text with as many decimals as the step needs.
QString tickText(double value, double step);

}  // namespace heed::widgets
