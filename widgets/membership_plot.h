#pragma once
// The membership functions of one fuzzy variable over its range, each term in its own
// colour and named at its peak, with the current input value drawn as a line and the degree
// it reaches on every term. Editable mode shows the selected term's vertices as handles:
// dragging one moves it along the axis, never past its neighbours or the range (see
// term_vertices.h); a drag reports live (termDragged) and once on release (termEdited).
// GUI thread only.
#include <map>
#include <optional>
#include <vector>

#include <QWidget>

#include "core/fuzzy/term/term.h"

namespace heed::widgets {

class MembershipPlot : public QWidget {
  Q_OBJECT
 public:
  explicit MembershipPlot(QWidget* parent = nullptr);

  void setVariable(const QString& name, double minimum, double maximum,
                   const std::vector<core::fuzzy::Term>& terms);
  void setTerms(const std::vector<core::fuzzy::Term>& terms);  // same variable, new shapes
  void setUnit(const QString& unit) {
    unit_ = unit;
    update();
  }
  void setInput(std::optional<double> value);  // nullopt: no input line
  void setEditable(bool editable);
  void setSelectedTerm(int index);
  // Shapes to compare against (e.g. the robot's, while editing), drawn dashed grey for the
  // terms whose shape differs; empty: none.
  void setReferenceTerms(const std::vector<core::fuzzy::Term>& terms);
  int selectedTerm() const { return selected_; }
  const std::vector<core::fuzzy::Term>& terms() const { return terms_; }

  QRectF plotRect() const;
  QPointF toWidget(double x, double degree) const;
  double toValue(double widget_x) const;
  // Where the handles of a term's vertices are drawn (empty if it has none).
  std::vector<QPointF> handlePositions(int term) const;
  // Where each term's name (and degree at the input) is written, one per term; no two
  // overlap while the plot is tall enough to stack them. Empty for a term with no curve.
  std::vector<QRectF> termLabelRects() const { return termLabelRects(curves()); }
  QString termLabel(int index) const;

  QSize sizeHint() const override { return {360, 150}; }
  QSize minimumSizeHint() const override { return {200, 110}; }

 signals:
  void termSelected(int index);
  void termDragged(int index, const std::vector<double>& params);
  void termEdited(int index, const std::vector<double>& before, const std::vector<double>& after);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  void drawAxes(QPainter& p) const;
  std::vector<QPolygonF> curves() const;  // termCurves of its terms
  std::vector<QRectF> termLabelRects(const std::vector<QPolygonF>& curves) const;
  void drawTerm(QPainter& p, int index, const QPolygonF& curve, const QRectF& label) const;
  void drawReference(QPainter& p) const;
  void drawInput(QPainter& p) const;
  void drawHandles(QPainter& p) const;
  int termAt(const QPointF& at) const;

  QString name_, unit_;
  double minimum_ = 0, maximum_ = 1;
  std::vector<core::fuzzy::Term> terms_;
  std::vector<core::fuzzy::Term> reference_;
  std::optional<double> input_;
  bool editable_ = false;
  int selected_ = -1;
  int drag_vertex_ = -1;
  std::vector<double> drag_before_;
};

// A term's membership as a polyline over [minimum, maximum] in value / degree coordinates
// (exact corners for piecewise-linear shapes).
QPolygonF termCurve(const core::fuzzy::Term& term, double minimum, double maximum,
                    int samples = 240);
// termCurve of each of `terms`, in order (what a plot draws and lays its labels out on).
std::vector<QPolygonF> termCurves(const std::vector<core::fuzzy::Term>& terms, double minimum,
                                  double maximum);
// The top of a curve from termCurve: its highest degree and the value range it is reached
// over (a plateau's ends; one point for a peak).
struct CurveTop {
  double degree = 0, x0 = 0, x1 = 0;
};
CurveTop curveTop(const QPolygonF& curve);
QColor termColor(int index);
// Units of interest.fll's variables for the axes ("m" for Distance …); FLL carries none.
const std::map<QString, QString>& interestUnits();

}  // namespace heed::widgets
