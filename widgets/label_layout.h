#pragma once
// Keeps a plot's text labels from printing over each other: each label is moved down a line
// at a time, left to right, until it overlaps none placed before it, nor any fixed
// rectangle (another label that must stay where it is), while it stays above `bottom`.
// Null rectangles are labels not drawn and are left alone.
#include <vector>

#include <QRectF>

namespace heed::widgets {

// A label `width` × `height` centred above `anchor` (its bottom 4 px over it), moved
// sideways to stay inside `plot` and never above the widget's top.
QRectF labelAbove(const QPointF& anchor, double width, double height, const QRectF& plot);

void stackLabels(std::vector<QRectF>& labels, const std::vector<QRectF>& fixed, double line,
                 double bottom);

}  // namespace heed::widgets
