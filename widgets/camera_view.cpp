#include "widgets/camera_view.h"

#include <algorithm>

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include "widgets/colormap.h"
#include "widgets/cv_image.h"
#include "widgets/track_palette.h"

namespace heed::widgets {

namespace {

QPen pen(const QColor& c, double w, Qt::PenStyle s = Qt::SolidLine) { return QPen(c, w, s); }

void labelBox(QPainter& p, const QPointF& bottom_left, const QString& text, const QColor& fill) {
  const QFontMetricsF fm(p.font());
  const QRectF box(bottom_left.x(), bottom_left.y() - fm.height() - 2,
                   fm.horizontalAdvance(text) + 8, fm.height() + 2);
  p.fillRect(box, fill);
  p.setPen(fill.lightness() > 150 ? Qt::black : Qt::white);
  p.drawText(box, Qt::AlignCenter, text);
}

}  // namespace

CameraView::CameraView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setMinimumSize(160, 120);
}

void CameraView::setImage(const cv::Mat& bgr) { setQImage(toQImage(bgr)); }

void CameraView::setQImage(const QImage& image) {
  image_ = image;
  update();
}

void CameraView::setPerception(const std::vector<core::PersonCandidate>& candidates,
                               const std::vector<core::Track>& tracks,
                               const std::vector<core::FaceCrop>& faces) {
  candidates_ = candidates;
  tracks_ = tracks;
  faces_ = faces;
  update();
}

void CameraView::setResult(const core::PerceptionResult& result) {
  setPerception(result.candidates, result.tracks, result.faces);
}

void CameraView::selectPerson(int track_id) {
  selected_ = track_id;
  update();
}

QRectF CameraView::imageRect() const {
  if (image_.isNull()) return QRectF(rect());
  const QSizeF s = QSizeF(image_.size()).scaled(QSizeF(size()), Qt::KeepAspectRatio);
  return {(width() - s.width()) / 2, (height() - s.height()) / 2, s.width(), s.height()};
}

QPointF CameraView::toWidget(const QPointF& px) const {
  if (image_.isNull()) return px;
  const QRectF r = imageRect();
  return {r.left() + px.x() * r.width() / image_.width(),
          r.top() + px.y() * r.height() / image_.height()};
}

QPointF CameraView::toImage(const QPointF& w) const {
  if (image_.isNull()) return w;
  const QRectF r = imageRect();
  return {(w.x() - r.left()) * image_.width() / r.width(),
          (w.y() - r.top()) * image_.height() / r.height()};
}

QRectF CameraView::toWidget(const cv::Rect& r) const {
  return QRectF(toWidget(QPointF(r.x, r.y)), toWidget(QPointF(r.x + r.width, r.y + r.height)));
}

int CameraView::personAt(const QPointF& widget_px) const {
  const QPointF px = toImage(widget_px);
  int best = -1;
  double best_area = 0;
  for (const auto& t : tracks_) {
    const QRectF box(t.bbox.x, t.bbox.y, t.bbox.width, t.bbox.height);
    const double area = box.width() * box.height();
    if (box.isEmpty() || !box.contains(px)) continue;
    if (best < 0 || area < best_area) best = t.id, best_area = area;
  }
  return best;
}

void CameraView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(24, 24, 26));
  if (image_.isNull()) {
    p.setPen(Qt::lightGray);
    p.drawText(rect(), Qt::AlignCenter, tr("no image yet"));
    return;
  }
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(imageRect(), image_);
  p.setRenderHint(QPainter::Antialiasing);
  drawCandidates(p);
  for (const auto& t : tracks_)
    if (t.id != selected_) drawTrack(p, t);
  for (const auto& t : tracks_)  // the selected person on top
    if (t.id == selected_) drawTrack(p, t);
}

void CameraView::drawCandidates(QPainter& p) const {
  for (size_t i = 0; i < candidates_.size(); ++i) {
    const core::PersonCandidate& c = candidates_[i];
    // Candidates that became a track are drawn with the track; the rest dashed white.
    const bool tracked = std::any_of(tracks_.begin(), tracks_.end(), [&](const core::Track& t) {
      return t.matched && t.candidate_index == static_cast<int>(i);
    });
    if (!tracked && c.bbox.area() > 0) {
      p.setPen(pen(QColor(255, 255, 255, 200), 1.2, Qt::DashLine));
      p.setBrush(Qt::NoBrush);
      p.drawRect(toWidget(c.bbox));
    }
    if (c.head_roi.area() > 0) {  // where the face was (or will be) looked for
      p.setPen(pen(QColor(255, 215, 0), 1.2, Qt::DotLine));
      p.drawRect(toWidget(c.head_roi));
    }
    if (c.face && c.face_rect.area() > 0) {
      p.setPen(pen(QColor(60, 230, 60), 2.2));
      p.drawRect(toWidget(c.face_rect));
    }
  }
  for (const auto& f : faces_) {
    if (f.rect.area() <= 0) continue;
    p.setPen(pen(QColor(60, 230, 60), 2.2));
    p.setBrush(Qt::NoBrush);
    p.drawRect(toWidget(f.rect));
  }
}

void CameraView::drawTrack(QPainter& p, const core::Track& t) const {
  if (t.bbox.area() <= 0) return;
  const QColor colour = trackColor(t.id);
  const bool selected = t.id == selected_;
  const QRectF box = toWidget(t.bbox);
  // Dashed while the box is not this frame's: a lost track, or one predicted without a match.
  const bool lost = t.state == core::TrackState::Lost || !t.matched;
  p.setBrush(Qt::NoBrush);
  if (selected) {
    p.setPen(pen(Qt::white, 5));
    p.drawRect(box);
  }
  p.setPen(pen(colour, selected ? 3 : 2, lost ? Qt::DashLine : Qt::SolidLine));
  p.drawRect(box);
  // Confirmed is the usual case: only the other states are spelled out.
  const QString state =
      t.state == core::TrackState::Confirmed
          ? QString()
          : QStringLiteral(" ") + QString::fromLatin1(core::toString(t.state)).toLower();
  const QString label =
      QStringLiteral("#%1%2 · %3 m").arg(t.id).arg(state).arg(t.base.norm(), 0, 'f', 1);
  // Label above the box and interest bar below it, moved inside the box where a person
  // stands at the image's edge, so that neither is cut off.
  const QRectF visible = imageRect().intersected(QRectF(rect()));
  const QFontMetricsF fm(p.font());
  const double label_h = fm.height() + 2;
  const double label_x = std::max(
      visible.left(), std::min(box.left(), visible.right() - fm.horizontalAdvance(label) - 8));
  const double label_y = box.top() - label_h < visible.top() ? box.top() + label_h + 1 : box.top();
  labelBox(p, QPointF(label_x, label_y), label, colour);
  QFont small = p.font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  const double text_h = QFontMetricsF(small).height() + 2;
  const double bar_w = std::max(48.0, box.width());
  double bar_y = box.bottom() + 3;
  if (bar_y + 9 + text_h + 2 > visible.bottom())
    bar_y = std::max(box.top(), box.bottom() - 9 - text_h - 4);
  const QRectF bar(std::max(visible.left(), std::min(box.left(), visible.right() - bar_w)), bar_y,
                   bar_w, 9);
  p.setPen(pen(Qt::black, 1));
  p.setBrush(QColor(235, 235, 235, 200));  // light: viridis' dark low end stays visible
  p.drawRect(bar);
  if (t.interest >= 0) {
    p.setBrush(QColor::fromRgb(Colormap(ColormapKind::Viridis).at(t.interest)));
    p.setPen(Qt::NoPen);
    p.drawRect(QRectF(bar.left() + 1, bar.top() + 1, (bar.width() - 2) * std::min(1.0, t.interest),
                      bar.height() - 2));
  }
  const QString text =
      t.interest >= 0 ? QStringLiteral("interest %1").arg(t.interest, 0, 'f', 2) : tr("interest —");
  p.save();
  p.setFont(small);
  labelBox(p, QPointF(bar.left(), bar.bottom() + text_h + 1), text, QColor(0, 0, 0, 170));
  p.restore();
}

void CameraView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  const int id = personAt(event->position());
  if (id < 0) return;
  selectPerson(id);
  emit personSelected(id);
}

}  // namespace heed::widgets
