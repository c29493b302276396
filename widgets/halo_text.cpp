#include "widgets/halo_text.h"

#include <cmath>

#include <QFontMetricsF>
#include <QHash>
#include <QImage>
#include <QPaintDevice>
#include <QPainterPath>

namespace heed::widgets {

namespace {

constexpr double kHalo = 3.0;  // px, the dark outline's pen width

struct LabelKey {
  QString text;
  QRgb color;
  QString font;
  double dpr;
  bool operator==(const LabelKey& o) const {
    return text == o.text && color == o.color && font == o.font && dpr == o.dpr;
  }
};

size_t qHash(const LabelKey& k, size_t seed = 0) {
  return qHashMulti(seed, k.text, k.color, k.font, k.dpr);
}

struct Label {
  QImage image;    // premultiplied ARGB, devicePixelRatio set
  QPointF offset;  // from the baseline point to the image's top left, logical px
};

QHash<LabelKey, Label>& cache() {
  static QHash<LabelKey, Label> labels;
  return labels;
}

void strokeAndFill(QPainter& p, const QPainterPath& path, const QColor& color) {
  p.setPen(QPen(QColor(0, 0, 0, 200), kHalo, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  p.setBrush(Qt::NoBrush);
  p.drawPath(path);
  p.fillPath(path, color);
}

Label render(const QString& text, const QColor& color, const QFont& font, double dpr) {
  QPainterPath path;
  path.addText(QPointF(0, 0), font, text);
  const double m = kHalo / 2 + 1;
  const QRectF box = path.boundingRect().adjusted(-m, -m, m, m);
  const QPointF offset(std::floor(box.left()), std::floor(box.top()));
  const QSize size(int(std::ceil((box.right() - offset.x()) * dpr)),
                   int(std::ceil((box.bottom() - offset.y()) * dpr)));
  Label l{QImage(size.expandedTo(QSize(1, 1)), QImage::Format_ARGB32_Premultiplied), offset};
  l.image.setDevicePixelRatio(dpr);
  l.image.fill(Qt::transparent);
  QPainter q(&l.image);
  q.setRenderHint(QPainter::Antialiasing);
  q.translate(-offset);
  strokeAndFill(q, path, color);
  return l;
}

}  // namespace

void drawHaloTextUncached(QPainter& p, const QPointF& at, const QString& text,
                          const QColor& color) {
  QPainterPath path;
  path.addText(at, p.font(), text);
  p.save();
  strokeAndFill(p, path, color);
  p.restore();
}

void drawHaloText(QPainter& p, const QPointF& at, const QString& text, const QColor& color) {
  const double dpr = p.device() ? p.device()->devicePixelRatioF() : 1.0;
  const LabelKey key{text, color.rgba(), p.font().key(), dpr};
  auto& labels = cache();
  auto it = labels.constFind(key);
  if (it == labels.constEnd()) {
    if (labels.size() >= kHaloTextCacheSize) labels.clear();
    it = labels.insert(key, render(text, color, p.font(), dpr));
  }
  // At whole pixels, as the glyphs were rendered: the label stays crisp.
  const QPointF top_left = at + it->offset;
  p.drawImage(QPointF(std::round(top_left.x()), std::round(top_left.y())), it->image);
}

int haloTextCacheSize() { return int(cache().size()); }

}  // namespace heed::widgets
