#include "widgets/output_set_plot.h"

#include <algorithm>
#include <cmath>

#include <QPainter>

#include "widgets/color_bar.h"
#include "widgets/membership_plot.h"

namespace heed::widgets {

OutputSetPlot::OutputSetPlot(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void OutputSetPlot::setVariable(const core::fuzzy::OutputVariable& variable) {
  variable_ = variable;
  update();
}

void OutputSetPlot::setTrace(const core::fuzzy::OutputTrace& trace) {
  trace_ = trace;
  has_trace_ = true;
  update();
}

void OutputSetPlot::clearTrace() {
  has_trace_ = false;
  update();
}

QRectF OutputSetPlot::plotRect() const {
  const QFontMetrics fm(font());
  const double left = fm.horizontalAdvance(QStringLiteral("0.5")) + 10;
  const double top = fm.height() + 8;
  const double bottom = 2 * fm.height() + 6;
  return {left, top, std::max(10.0, width() - left - 12), std::max(10.0, height() - top - bottom)};
}

QPointF OutputSetPlot::toWidget(double x, double degree) const {
  const QRectF r = plotRect();
  const double span =
      variable_.maximum > variable_.minimum ? variable_.maximum - variable_.minimum : 1.0;
  return {r.left() + (x - variable_.minimum) / span * r.width(), r.bottom() - degree * r.height()};
}

void OutputSetPlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().color(QPalette::Base));
  p.setRenderHint(QPainter::Antialiasing);
  drawAxes(p);
  for (int i = 0; i < static_cast<int>(variable_.terms.size()); ++i) {  // the terms as outlines
    QPolygonF line;
    for (const QPointF& v :
         termCurve(variable_.terms[size_t(i)], variable_.minimum, variable_.maximum))
      line << toWidget(v.x(), v.y());
    QColor c = termColor(i);
    c.setAlpha(110);
    p.setPen(QPen(c, 1.2, Qt::DashLine));
    p.drawPolyline(line);
  }
  if (!has_trace_) return;
  drawClipped(p);
  drawAggregated(p);
}

void OutputSetPlot::drawAxes(QPainter& p) const {
  const QRectF r = plotRect();
  const QFontMetrics fm(font());
  p.setPen(palette().color(QPalette::Text));
  p.drawLine(r.bottomLeft(), r.bottomRight());
  p.drawLine(r.bottomLeft(), r.topLeft());
  for (double d : {0.0, 0.5, 1.0}) {
    const QPointF at = toWidget(variable_.minimum, d);
    const QString s = QString::number(d, 'g', 2);
    p.drawText(QPointF(at.x() - fm.horizontalAdvance(s) - 5, at.y() + fm.ascent() / 2.0 - 1), s);
  }
  const auto ticks = niceTicks(variable_.minimum, variable_.maximum,
                               std::max(2, static_cast<int>(r.width() / 60)));
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  for (double v : ticks) {
    const QPointF at = toWidget(v, 0);
    p.drawLine(at, at + QPointF(0, 3));
    const QString s = tickText(v, step);
    p.drawText(QPointF(at.x() - fm.horizontalAdvance(s) / 2.0, at.y() + fm.ascent() + 4), s);
  }
  QFont bold = font();
  bold.setBold(true);
  p.setFont(bold);
  p.drawText(QRectF(r.left(), r.bottom() + fm.height() + 4, r.width(), fm.height() + 2),
             Qt::AlignCenter, tr("%1 (output)").arg(QString::fromStdString(variable_.name)));
  p.setFont(font());
}

void OutputSetPlot::drawClipped(QPainter& p) const {
  for (int i = 0; i < static_cast<int>(variable_.terms.size()); ++i) {
    const auto& term = variable_.terms[size_t(i)];
    const auto it = std::find_if(trace_.clipped.begin(), trace_.clipped.end(),
                                 [&](const auto& d) { return d.term == term.name; });
    if (it == trace_.clipped.end() || it->degree <= 0) continue;
    QPolygonF area;
    const QPolygonF curve = termCurve(term, variable_.minimum, variable_.maximum);
    double peak_lo = variable_.maximum, peak_hi = variable_.minimum, peak = -1;
    for (const QPointF& v : curve) {
      area << toWidget(v.x(), std::min(v.y(), it->degree));
      if (v.y() > peak + 1e-9)
        peak = v.y(), peak_lo = peak_hi = v.x();
      else if (std::abs(v.y() - peak) <= 1e-9)
        peak_hi = v.x();
    }
    area << toWidget(variable_.maximum, 0) << toWidget(variable_.minimum, 0);
    QColor c = termColor(i);
    c.setAlpha(90);
    p.setPen(Qt::NoPen);
    p.setBrush(c);
    p.drawPolygon(area);
    // Name and clip degree above the middle of the term's peak, kept inside the plot.
    const QString text =
        QStringLiteral("%1 %2").arg(QString::fromStdString(term.name)).arg(it->degree, 0, 'f', 2);
    const double w = QFontMetrics(font()).horizontalAdvance(text);
    const QRectF r = plotRect();
    const QPointF at = toWidget((peak_lo + peak_hi) / 2, it->degree);
    p.setPen(termColor(i).darker(140));
    p.drawText(QPointF(std::clamp(at.x() - w / 2, r.left(), r.right() - w), at.y() - 4), text);
  }
}

void OutputSetPlot::drawAggregated(QPainter& p) const {
  const auto& a = trace_.aggregated;
  if (a.size() >= 2) {
    QPolygonF line;
    for (size_t i = 0; i < a.size(); ++i) {
      const double x =
          trace_.minimum + (trace_.maximum - trace_.minimum) * double(i) / double(a.size() - 1);
      line << toWidget(x, a[i]);
    }
    p.setPen(QPen(Qt::black, 2.5));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(line);
  }
  if (!std::isfinite(trace_.crisp)) return;
  const QRectF r = plotRect();
  const QPointF base = toWidget(trace_.crisp, 0), top = toWidget(trace_.crisp, 1.05);
  p.setPen(QPen(QColor(200, 0, 0), 2.5));
  p.drawLine(base, top);
  const QString s = tr("centroid %1").arg(trace_.crisp, 0, 'f', 3);
  const QFontMetrics fm(font());
  const double x = std::clamp(top.x() + 5, r.left(), r.right() - fm.horizontalAdvance(s));
  p.drawText(QPointF(x, r.top() + fm.ascent()), s);
}

}  // namespace heed::widgets
