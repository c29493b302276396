#include "widgets/colormap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace heed::widgets {

QString Colormap::name() const { return names().at(static_cast<int>(kind_)); }

QStringList Colormap::names() { return {QStringLiteral("viridis"), QStringLiteral("inferno")}; }

ColormapKind Colormap::fromName(const QString& name) {
  return name.compare(QStringLiteral("inferno"), Qt::CaseInsensitive) == 0 ? ColormapKind::Inferno
                                                                           : ColormapKind::Viridis;
}

const std::array<std::uint32_t, 256>& Colormap::table() const {
  return kind_ == ColormapKind::Inferno ? detail::kInferno : detail::kViridis;
}

QRgb Colormap::entry(int index) const {
  return 0xff000000u | table()[static_cast<size_t>(std::clamp(index, 0, 255))];
}

QRgb Colormap::at(double t) const {
  if (!(t >= 0)) return entry(0);  // also NaN
  return entry(static_cast<int>(std::min(1.0, t) * 255.0 + 0.5));
}

QImage colorize(const cv::Mat& map, const Colormap& colormap, double lo, double hi) {
  QImage image;
  colorizeInto(image, map, colormap, lo, hi);
  return image;
}

void colorizeInto(QImage& image, const cv::Mat& map, const Colormap& colormap, double lo, double hi,
                  bool flip_rows) {
  if (map.empty() || map.type() != CV_32FC1) {
    image = QImage();
    return;
  }
  if (image.width() != map.cols || image.height() != map.rows ||
      image.format() != QImage::Format_RGB32)
    image = QImage(map.cols, map.rows, QImage::Format_RGB32);
  const double span = hi > lo ? hi - lo : 1.0;
  const double scale = 255.0 / span;
  std::array<QRgb, 256> lut;
  for (int i = 0; i < 256; ++i) lut[static_cast<size_t>(i)] = colormap.entry(i);
  for (int r = 0; r < map.rows; ++r) {
    const float* in = map.ptr<float>(flip_rows ? map.rows - 1 - r : r);
    // scanLine() copies the pixels first only when a painted copy still shares them.
    auto* out = reinterpret_cast<QRgb*>(image.scanLine(r));
    for (int c = 0; c < map.cols; ++c) {
      const double v = (static_cast<double>(in[c]) - lo) * scale;
      const int index = v >= 0 ? static_cast<int>(std::min(255.0, v + 0.5)) : 0;  // NaN → 0
      out[c] = lut[static_cast<size_t>(index)];
    }
  }
}

ValueRange finiteRange(const cv::Mat& map, double min_span) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  if (!map.empty() && map.type() == CV_32FC1) {
    for (int r = 0; r < map.rows; ++r) {
      const float* p = map.ptr<float>(r);
      for (int c = 0; c < map.cols; ++c) {
        if (!std::isfinite(p[c])) continue;
        lo = std::min(lo, static_cast<double>(p[c]));
        hi = std::max(hi, static_cast<double>(p[c]));
      }
    }
  }
  if (!(lo <= hi)) return {};
  if (hi - lo < min_span) hi = lo + min_span;
  return {lo, hi};
}

}  // namespace heed::widgets
