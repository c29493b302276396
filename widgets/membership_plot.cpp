#include "widgets/membership_plot.h"

#include <algorithm>
#include <cmath>

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include "widgets/color_bar.h"
#include "widgets/label_layout.h"
#include "widgets/term_vertices.h"

namespace heed::widgets {

namespace {
constexpr double kHandleRadius = 5.0;
constexpr double kGrabRadius = 9.0;
}  // namespace

QColor termColor(int index) {
  static const QColor kColours[] = {
      QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),  QColor(214, 39, 40),
      QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194)};
  constexpr int n = static_cast<int>(std::size(kColours));
  return kColours[((index % n) + n) % n];
}

const std::map<QString, QString>& interestUnits() {
  static const std::map<QString, QString> kUnits = {
      {QStringLiteral("Distance"), QStringLiteral("m")},
      {QStringLiteral("Angle"), QStringLiteral("°, + = left")}};
  return kUnits;
}

QPolygonF termCurve(const core::fuzzy::Term& term, double minimum, double maximum, int samples) {
  // A Takagi-Sugeno Constant is a singleton at its value, not a level: draw it as a spike.
  if (const auto* c = std::get_if<core::fuzzy::Constant>(&term.shape)) {
    if (c->value < minimum || c->value > maximum) return {};
    return QPolygonF{QPointF(c->value, 0.0), QPointF(c->value, 1.0)};
  }
  std::vector<double> xs;
  for (int i = 0; i <= samples; ++i) xs.push_back(minimum + (maximum - minimum) * i / samples);
  for (const auto& v : termVertices(term))
    if (v.x >= minimum && v.x <= maximum) xs.push_back(v.x);
  std::sort(xs.begin(), xs.end());
  QPolygonF curve;
  for (double x : xs) {
    // Vertical edges (Rectangle, coincident vertices) need both sides of the jump.
    const double left = term.membership(std::nextafter(x, minimum - 1));
    const double here = term.membership(x);
    // Linear and Function terms read the engine's inputs: no curve of their own.
    if (!std::isfinite(here)) continue;
    if (x > minimum && std::isfinite(left) && std::abs(left - here) > 1e-9)
      curve << QPointF(x, left);
    curve << QPointF(x, here);
  }
  return curve;
}

std::vector<QPolygonF> termCurves(const std::vector<core::fuzzy::Term>& terms, double minimum,
                                  double maximum) {
  std::vector<QPolygonF> out;
  out.reserve(terms.size());
  for (const auto& t : terms) out.push_back(termCurve(t, minimum, maximum));
  return out;
}

CurveTop curveTop(const QPolygonF& curve) {
  CurveTop top;
  top.degree = -1;
  for (const QPointF& v : curve) {
    if (v.y() > top.degree + 1e-9)
      top = {v.y(), v.x(), v.x()};
    else if (std::abs(v.y() - top.degree) <= 1e-9)
      top.x0 = std::min(top.x0, v.x()), top.x1 = std::max(top.x1, v.x());
  }
  return top;
}

MembershipPlot::MembershipPlot(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setMouseTracking(true);
}

void MembershipPlot::setVariable(const QString& name, double minimum, double maximum,
                                 const std::vector<core::fuzzy::Term>& terms) {
  name_ = name;
  minimum_ = minimum;
  maximum_ = maximum > minimum ? maximum : minimum + 1;
  terms_ = terms;
  if (selected_ >= static_cast<int>(terms_.size())) selected_ = -1;
  update();
}

void MembershipPlot::setTerms(const std::vector<core::fuzzy::Term>& terms) {
  terms_ = terms;
  update();
}

void MembershipPlot::setReferenceTerms(const std::vector<core::fuzzy::Term>& terms) {
  reference_ = terms;
  update();
}

void MembershipPlot::drawReference(QPainter& p) const {
  bool any = false;
  for (size_t i = 0; i < reference_.size() && i < terms_.size(); ++i) {
    if (reference_[i].parameters() == terms_[i].parameters()) continue;
    any = true;
    QPolygonF line;
    for (const QPointF& v : termCurve(reference_[i], minimum_, maximum_))
      line << toWidget(v.x(), v.y());
    p.setPen(QPen(QColor(90, 90, 90), 1.5, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(line);
  }
  if (!any) return;
  const QString note = tr("dashed: as on the robot");
  const QFontMetrics fm(font());
  p.setPen(QColor(90, 90, 90));
  p.drawText(QPointF(plotRect().right() - fm.horizontalAdvance(note), height() - fm.descent() - 2),
             note);
}

void MembershipPlot::setInput(std::optional<double> value) {
  input_ = value;
  update();
}

void MembershipPlot::setEditable(bool editable) {
  editable_ = editable;
  update();
}

void MembershipPlot::setSelectedTerm(int index) {
  selected_ = index;
  update();
}

QRectF MembershipPlot::plotRect() const {
  const QFontMetrics fm(font());
  const double left = fm.horizontalAdvance(QStringLiteral("0.5")) + 10;
  const double top = fm.height() + 8;         // room for the term names above the peaks
  const double bottom = 2 * fm.height() + 6;  // x ticks and the variable's name
  return {left, top, std::max(10.0, width() - left - 12), std::max(10.0, height() - top - bottom)};
}

QPointF MembershipPlot::toWidget(double x, double degree) const {
  const QRectF r = plotRect();
  return {r.left() + (x - minimum_) / (maximum_ - minimum_) * r.width(),
          r.bottom() - degree * r.height()};
}

double MembershipPlot::toValue(double widget_x) const {
  const QRectF r = plotRect();
  return minimum_ + (widget_x - r.left()) / r.width() * (maximum_ - minimum_);
}

std::vector<QPointF> MembershipPlot::handlePositions(int term) const {
  std::vector<QPointF> out;
  if (term < 0 || term >= static_cast<int>(terms_.size())) return out;
  for (const auto& v : termVertices(terms_[size_t(term)])) out.push_back(toWidget(v.x, v.degree));
  return out;
}

void MembershipPlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().color(QPalette::Base));
  p.setRenderHint(QPainter::Antialiasing);
  drawAxes(p);
  drawReference(p);
  const std::vector<QPolygonF> curve = curves();
  const std::vector<QRectF> labels = termLabelRects(curve);
  for (int i = 0; i < static_cast<int>(terms_.size()); ++i)
    if (i != selected_) drawTerm(p, i, curve[size_t(i)], labels[size_t(i)]);
  if (selected_ >= 0 && selected_ < static_cast<int>(terms_.size()))
    drawTerm(p, selected_, curve[size_t(selected_)], labels[size_t(selected_)]);
  drawInput(p);
  if (editable_) drawHandles(p);
}

void MembershipPlot::drawAxes(QPainter& p) const {
  const QRectF r = plotRect();
  const QFontMetrics fm(font());
  const QColor text = palette().color(QPalette::Text);
  p.setPen(QColor(0, 0, 0, 40));
  for (double d : {0.5, 1.0}) p.drawLine(toWidget(minimum_, d), toWidget(maximum_, d));
  p.setPen(text);
  p.drawLine(r.bottomLeft(), r.bottomRight());
  p.drawLine(r.bottomLeft(), r.topLeft());
  for (double d : {0.0, 0.5, 1.0}) {
    const QPointF at = toWidget(minimum_, d);
    const QString s = QString::number(d, 'g', 2);
    p.drawText(QPointF(at.x() - fm.horizontalAdvance(s) - 5, at.y() + fm.ascent() / 2.0 - 1), s);
  }
  const auto ticks = niceTicks(minimum_, maximum_, std::max(2, static_cast<int>(r.width() / 60)));
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : maximum_ - minimum_;
  for (double v : ticks) {
    const QPointF at = toWidget(v, 0);
    p.drawLine(at, at + QPointF(0, 3));
    const QString s = tickText(v, step);
    p.drawText(QPointF(at.x() - fm.horizontalAdvance(s) / 2.0, at.y() + fm.ascent() + 4), s);
  }
  const QString label = unit_.isEmpty() ? name_ : QStringLiteral("%1 (%2)").arg(name_, unit_);
  QFont bold = font();
  bold.setBold(true);
  p.setFont(bold);
  p.drawText(QRectF(r.left(), r.bottom() + fm.height() + 4, r.width(), fm.height() + 2),
             Qt::AlignCenter, label);
  p.setFont(font());
}

std::vector<QPolygonF> MembershipPlot::curves() const {
  return termCurves(terms_, minimum_, maximum_);
}

void MembershipPlot::drawTerm(QPainter& p, int index, const QPolygonF& curve,
                              const QRectF& label) const {
  const auto& term = terms_[size_t(index)];
  const QColor colour = termColor(index);
  QPolygonF line;
  for (const QPointF& v : curve) line << toWidget(v.x(), v.y());
  if (line.isEmpty()) {
    // No curve of its own (Linear, a Function of the inputs, a Constant outside the range):
    // its name and type in the plot's top-left corner, one line per such term.
    const QFontMetrics fm(font());
    p.setPen(colour.darker(130));
    p.drawText(QPointF(plotRect().left() + 6, plotRect().top() + (index + 1) * fm.height()),
               QStringLiteral("%1 (%2 %3)")
                   .arg(QString::fromStdString(term.name), QString::fromLatin1(term.typeName()),
                        QString::fromStdString(term.parameterText())));
    return;
  }
  QPolygonF area = line;
  area << toWidget(maximum_, 0) << toWidget(minimum_, 0);
  if (std::holds_alternative<core::fuzzy::Constant>(term.shape)) area.clear();  // a spike: no area
  QColor fill = colour;
  fill.setAlpha(index == selected_ ? 70 : 30);
  p.setPen(Qt::NoPen);
  p.setBrush(fill);
  p.drawPolygon(area);
  p.setPen(QPen(colour, index == selected_ ? 3.0 : 2.0));
  p.setBrush(Qt::NoBrush);
  p.drawPolyline(line);
  p.setPen(colour.darker(130));
  p.drawText(label, Qt::AlignCenter, termLabel(index));
}

QString MembershipPlot::termLabel(int index) const {
  const auto& term = terms_[size_t(index)];
  QString name = QString::fromStdString(term.name);
  if (input_) name += QStringLiteral(" %1").arg(term.membership(*input_), 0, 'f', 2);
  return name;
}

std::vector<QRectF> MembershipPlot::termLabelRects(const std::vector<QPolygonF>& curves) const {
  // Each name wants to sit above the middle of its term's top, inside the plot; stacked so
  // that neighbouring names ("Low 1.00", "Medium 0.00") never print over each other.
  const QRectF r = plotRect();
  const QFontMetrics fm(font());
  std::vector<QRectF> rects(terms_.size());
  for (size_t i = 0; i < terms_.size(); ++i) {
    if (curves[i].isEmpty()) continue;  // named in the corner instead (drawTerm)
    const CurveTop top = curveTop(curves[i]);
    rects[i] = labelAbove(toWidget((top.x0 + top.x1) / 2, top.degree),
                          fm.horizontalAdvance(termLabel(int(i))) + 2, fm.height(), r);
  }
  stackLabels(rects, {}, fm.height(), r.bottom());
  return rects;
}

void MembershipPlot::drawInput(QPainter& p) const {
  if (!input_) return;
  const double x = std::clamp(*input_, minimum_, maximum_);
  const QColor red(200, 0, 0);
  p.setPen(QPen(red, 2, Qt::DashLine));
  p.drawLine(toWidget(x, 0), toWidget(x, 1.05));
  for (int i = 0; i < static_cast<int>(terms_.size()); ++i) {
    const double mu = terms_[size_t(i)].membership(x);
    if (mu <= 0) continue;
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(termColor(i));
    p.drawEllipse(toWidget(x, mu), 4, 4);
  }
  const QString s = QString::number(*input_, 'g', 4);
  const QFontMetrics fm(font());
  const QRectF r = plotRect();
  const double tx =
      std::clamp(toWidget(x, 0).x() + 4, r.left(), r.right() - fm.horizontalAdvance(s));
  p.setPen(red);
  p.drawText(QPointF(tx, r.bottom() - 4), s);
}

void MembershipPlot::drawHandles(QPainter& p) const {
  for (const QPointF& h : handlePositions(selected_)) {
    p.setPen(QPen(Qt::black, 1.5));
    p.setBrush(Qt::white);
    p.drawRect(
        QRectF(h.x() - kHandleRadius, h.y() - kHandleRadius, 2 * kHandleRadius, 2 * kHandleRadius));
  }
}

int MembershipPlot::termAt(const QPointF& at) const {
  // The term whose curve passes nearest to the point, vertically.
  const double x = toValue(at.x());
  int best = -1;
  double best_d = 1e9;
  for (int i = 0; i < static_cast<int>(terms_.size()); ++i) {
    const double d = std::abs(toWidget(x, terms_[size_t(i)].membership(x)).y() - at.y());
    if (d < best_d) best = i, best_d = d;
  }
  return best_d < 30 ? best : -1;
}

void MembershipPlot::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  const QPointF at = event->position();
  if (editable_) {
    const auto handles = handlePositions(selected_);
    double best = kGrabRadius;
    drag_vertex_ = -1;
    for (int i = 0; i < static_cast<int>(handles.size()); ++i) {
      const double d = std::hypot(handles[size_t(i)].x() - at.x(), handles[size_t(i)].y() - at.y());
      if (d <= best) best = d, drag_vertex_ = i;
    }
    if (drag_vertex_ >= 0) {
      drag_before_ = terms_[size_t(selected_)].parameters();
      return;
    }
  }
  const int term = termAt(at);
  if (term >= 0 && term != selected_) {
    setSelectedTerm(term);
    emit termSelected(term);
  }
}

void MembershipPlot::mouseMoveEvent(QMouseEvent* event) {
  if (drag_vertex_ < 0 || selected_ < 0) {
    if (editable_) {
      bool over = false;
      for (const QPointF& h : handlePositions(selected_))
        over = over || std::hypot(h.x() - event->position().x(), h.y() - event->position().y()) <=
                           kGrabRadius;
      setCursor(over ? Qt::SizeHorCursor : Qt::ArrowCursor);
    }
    return;
  }
  auto& term = terms_[size_t(selected_)];
  // Dragged values land on a round step (about 1/500 of the range): 2.5, not 2.49932.
  const double step = std::pow(10.0, std::floor(std::log10((maximum_ - minimum_) / 500.0)));
  const double x = std::round(toValue(event->position().x()) / step) * step;
  const auto params = moveVertex(term, drag_vertex_, x, minimum_, maximum_);
  term = withParameters(term, params);
  update();
  emit termDragged(selected_, params);
}

void MembershipPlot::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || drag_vertex_ < 0) return;
  drag_vertex_ = -1;
  const auto after = terms_[size_t(selected_)].parameters();
  if (after != drag_before_) emit termEdited(selected_, drag_before_, after);
}

}  // namespace heed::widgets
