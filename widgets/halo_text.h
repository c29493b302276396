#pragma once
// Text with a dark halo, so that it reads on any colormap colour (plan-view grid labels and
// track ids). Each label is rendered once — its outline stroked and filled as a path, which is
// slow — into an image kept by text, colour, font and device pixel ratio, and blitted after
// that: labels repeat from frame to frame ("x 2 m", a track's id).
// GUI thread only (the cache is one per process, unguarded).
#include <QColor>
#include <QPainter>
#include <QPointF>
#include <QString>

namespace heed::widgets {

// Draws `text` with its baseline starting at `at`, in `color` with a 3 px dark halo, in the
// painter's font and transform.
void drawHaloText(QPainter& p, const QPointF& at, const QString& text, const QColor& color);

// The same, stroked and filled as a path on every call (what the cache renders once).
void drawHaloTextUncached(QPainter& p, const QPointF& at, const QString& text, const QColor& color);

// Labels the cache holds; it forgets them all when it would grow past kHaloTextCacheSize.
int haloTextCacheSize();
inline constexpr int kHaloTextCacheSize = 512;

}  // namespace heed::widgets
