#pragma once
// The output side of a Mamdani evaluation: the output variable's terms (outlines), each
// consequent clipped at the degree its rules reached (filled), the aggregated output set (the
// possibility distribution, thick) and the centroid as a vertical line with its value.
// GUI thread only.
#include <vector>

#include <QWidget>

#include "core/fuzzy/fuzzy_trace.h"
#include "core/fuzzy/variable.h"

namespace heed::widgets {

class OutputSetPlot : public QWidget {
  Q_OBJECT
 public:
  explicit OutputSetPlot(QWidget* parent = nullptr);

  void setVariable(const core::fuzzy::OutputVariable& variable);
  void setTrace(const core::fuzzy::OutputTrace& trace);
  void clearTrace();
  QRectF plotRect() const;
  QPointF toWidget(double x, double degree) const;
  double centroid() const { return trace_.crisp; }
  // Where each clipped term's name and degree is written (null for a term not clipped) and
  // the centroid's value; none overlaps another while the plot is tall enough to stack them.
  std::vector<QRectF> clipLabelRects() const { return clipLabelRects(curves()); }
  QString clipLabel(int term) const;  // empty when the term is not clipped
  QRectF centroidLabelRect() const;   // null without a crisp value
  QString centroidLabel() const;

  QSize sizeHint() const override { return {360, 170}; }
  QSize minimumSizeHint() const override { return {200, 120}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  void drawAxes(QPainter& p) const;
  std::vector<QPolygonF> curves() const;  // termCurves of its terms
  std::vector<QRectF> clipLabelRects(const std::vector<QPolygonF>& curves) const;
  void drawClipped(QPainter& p, const std::vector<QPolygonF>& curves) const;
  void drawAggregated(QPainter& p) const;
  double clipDegree(int term) const;

  core::fuzzy::OutputVariable variable_;
  core::fuzzy::OutputTrace trace_;
  bool has_trace_ = false;
};

}  // namespace heed::widgets
