#include "widgets/output_set_plot.h"

#include <algorithm>
#include <cmath>

#include <QPainter>

#include "widgets/color_bar.h"
#include "widgets/label_layout.h"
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
  const std::vector<QPolygonF> curve = curves();
  for (size_t i = 0; i < curve.size(); ++i) {  // the terms as outlines
    QPolygonF line;
    for (const QPointF& v : curve[i]) line << toWidget(v.x(), v.y());
    QColor c = termColor(int(i));
    c.setAlpha(110);
    p.setPen(QPen(c, 1.2, Qt::DashLine));
    p.drawPolyline(line);
  }
  if (!has_trace_) return;
  drawClipped(p, curve);
  drawAggregated(p);
}

std::vector<QPolygonF> OutputSetPlot::curves() const {
  return termCurves(variable_.terms, variable_.minimum, variable_.maximum);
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

double OutputSetPlot::clipDegree(int term) const {
  const auto& name = variable_.terms[size_t(term)].name;
  const auto it = std::find_if(trace_.clipped.begin(), trace_.clipped.end(),
                               [&](const auto& d) { return d.term == name; });
  return it == trace_.clipped.end() ? 0.0 : it->degree;
}

QString OutputSetPlot::clipLabel(int term) const {
  const double degree =
      term >= 0 && term < static_cast<int>(variable_.terms.size()) ? clipDegree(term) : 0.0;
  if (degree <= 0) return {};
  return QStringLiteral("%1 %2")
      .arg(QString::fromStdString(variable_.terms[size_t(term)].name))
      .arg(degree, 0, 'f', 2);
}

QString OutputSetPlot::centroidLabel() const {
  return tr("centroid %1").arg(trace_.crisp, 0, 'f', 3);
}

QRectF OutputSetPlot::centroidLabelRect() const {
  if (!has_trace_ || !std::isfinite(trace_.crisp)) return {};
  const QRectF r = plotRect();
  const QFontMetrics fm(font());
  const double w = fm.horizontalAdvance(centroidLabel());
  const double x =
      std::clamp(toWidget(trace_.crisp, 1.05).x() + 5, r.left(), std::max(r.left(), r.right() - w));
  return {x, r.top(), w, double(fm.height())};
}

std::vector<QRectF> OutputSetPlot::clipLabelRects(const std::vector<QPolygonF>& curves) const {
  // Each clipped term's name and degree above the middle of its peak at the clip degree,
  // inside the plot; stacked clear of each other and of the centroid's value.
  std::vector<QRectF> rects(variable_.terms.size());
  if (!has_trace_) return rects;
  const QRectF r = plotRect();
  const QFontMetrics fm(font());
  for (size_t i = 0; i < rects.size(); ++i) {
    const QString text = clipLabel(int(i));
    if (text.isEmpty()) continue;
    const CurveTop top = curveTop(curves[i]);
    rects[i] = labelAbove(toWidget((top.x0 + top.x1) / 2, clipDegree(int(i))),
                          fm.horizontalAdvance(text) + 2, fm.height(), r);
  }
  std::vector<QRectF> fixed;
  if (const QRectF c = centroidLabelRect(); !c.isNull()) fixed.push_back(c);
  stackLabels(rects, fixed, fm.height(), r.bottom());
  return rects;
}

void OutputSetPlot::drawClipped(QPainter& p, const std::vector<QPolygonF>& curves) const {
  const std::vector<QRectF> labels = clipLabelRects(curves);
  for (int i = 0; i < static_cast<int>(variable_.terms.size()); ++i) {
    const double degree = clipDegree(i);
    if (degree <= 0) continue;
    QPolygonF area;
    for (const QPointF& v : curves[size_t(i)]) area << toWidget(v.x(), std::min(v.y(), degree));
    area << toWidget(variable_.maximum, 0) << toWidget(variable_.minimum, 0);
    QColor c = termColor(i);
    c.setAlpha(90);
    p.setPen(Qt::NoPen);
    p.setBrush(c);
    p.drawPolygon(area);
    p.setPen(termColor(i).darker(140));
    p.drawText(labels[size_t(i)], Qt::AlignCenter, clipLabel(i));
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
  const QPointF base = toWidget(trace_.crisp, 0), top = toWidget(trace_.crisp, 1.05);
  p.setPen(QPen(QColor(200, 0, 0), 2.5));
  p.drawLine(base, top);
  p.drawText(centroidLabelRect(), Qt::AlignCenter, centroidLabel());
}

}  // namespace heed::widgets
