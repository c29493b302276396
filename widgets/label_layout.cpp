#include "widgets/label_layout.h"

#include <algorithm>
#include <numeric>

namespace heed::widgets {

QRectF labelAbove(const QPointF& anchor, double width, double height, const QRectF& plot) {
  const double left =
      std::clamp(anchor.x() - width / 2, plot.left(), std::max(plot.left(), plot.right() - width));
  return {left, std::max(0.0, anchor.y() - 4 - height), width, height};
}

void stackLabels(std::vector<QRectF>& labels, const std::vector<QRectF>& fixed, double line,
                 double bottom) {
  std::vector<size_t> order(labels.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return labels[a].left() < labels[b].left(); });
  std::vector<QRectF> placed = fixed;
  for (size_t i : order) {
    QRectF& q = labels[i];
    if (q.isNull()) continue;
    auto overlaps = [&] {
      return std::any_of(placed.begin(), placed.end(),
                         [&](const QRectF& o) { return o.intersects(q); });
    };
    while (overlaps() && q.bottom() + line <= bottom) q.translate(0, line);
    placed.push_back(q);
  }
}

}  // namespace heed::widgets
