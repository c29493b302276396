#include "widgets/color_bar.h"

#include <cmath>

#include <QPainter>

namespace heed::widgets {

namespace {
constexpr int kBarWidth = 14;
constexpr int kMargin = 6;
}  // namespace

ColorBar::ColorBar(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Expanding);
}

void ColorBar::setColormap(const Colormap& colormap) {
  colormap_ = colormap;
  update();
}

void ColorBar::setRange(double lo, double hi) {
  lo_ = lo;
  hi_ = hi > lo ? hi : lo + 1e-6;
  update();
}

void ColorBar::setLabel(const QString& label) {
  label_ = label;
  updateGeometry();
  update();
}

QSize ColorBar::sizeHint() const {
  const QFontMetrics fm(font());
  const int ticks = fm.horizontalAdvance(QStringLiteral("−0.000")) + 6;
  return {kMargin + fm.height() + 4 + kBarWidth + ticks, 200};
}

QSize ColorBar::minimumSizeHint() const { return {sizeHint().width(), 80}; }

QRect ColorBar::gradientRect() const {
  const QFontMetrics fm(font());
  const int top = kMargin + fm.height() / 2;
  const int bottom = height() - kMargin - fm.height() / 2;
  return {kMargin + fm.height() + 4, top, kBarWidth, std::max(1, bottom - top)};
}

void ColorBar::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QRect bar = gradientRect();
  // Gradient: one line per pixel row, highest colour at the top.
  for (int y = 0; y < bar.height(); ++y) {
    const double t = bar.height() > 1 ? 1.0 - static_cast<double>(y) / (bar.height() - 1) : 1.0;
    p.setPen(QColor::fromRgb(colormap_.at(t)));
    p.drawLine(bar.left(), bar.top() + y, bar.right(), bar.top() + y);
  }
  p.setPen(palette().color(QPalette::WindowText));
  p.drawRect(bar.adjusted(0, 0, -1, -1));

  const QFontMetrics fm(font());
  const auto ticks = niceTicks(lo_, hi_, std::max(2, bar.height() / (2 * fm.height())));
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : hi_ - lo_;
  for (double v : ticks) {
    const int y =
        bar.bottom() - static_cast<int>(std::lround((v - lo_) / (hi_ - lo_) * (bar.height() - 1)));
    p.drawLine(bar.right() + 1, y, bar.right() + 4, y);
    p.drawText(bar.right() + 6, y + fm.ascent() / 2 - 1, tickText(v, step));
  }
  // The quantity and unit, read bottom to top beside the bar.
  p.save();
  p.translate(kMargin + fm.ascent(), bar.center().y());
  p.rotate(-90);
  const int w = fm.horizontalAdvance(label_);
  p.drawText(-w / 2, 0, label_);
  p.restore();
}

std::vector<double> niceTicks(double lo, double hi, int max_ticks) {
  std::vector<double> ticks;
  if (!(hi > lo) || max_ticks < 2) return ticks;
  const double raw = (hi - lo) / (max_ticks - 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (double v = first; v <= hi + step * 1e-9; v += step)
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return ticks;
}

QString tickText(double value, double step) {
  const int decimals =
      step >= 1 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  QString s = QString::number(value, 'f', decimals);
  if (s.startsWith(QLatin1Char('-'))) s.replace(0, 1, QChar(0x2212));  // a real minus sign
  return s;
}

}  // namespace heed::widgets
