#include "widgets/clothes_swatch.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include <QPainter>

namespace heed::widgets {

QColor binColor(int bin, const core::ColorModelOptions& o) {
  const int chroma = o.hue_bins * o.sat_bins;
  if (bin >= chroma) {
    const double v = (bin - chroma + 0.5) * 256.0 / o.grey_bins;
    const int g = std::clamp(static_cast<int>(v), 0, 255);
    return QColor(g, g, g);
  }
  const int hb = bin / o.sat_bins, sb = bin % o.sat_bins;
  const double s_min = o.min_saturation / 255.0;
  const double hue = (hb + 0.5) * 360.0 / o.hue_bins;
  const double sat = s_min + (sb + 0.5) * (1.0 - s_min) / o.sat_bins;
  return QColor::fromHsvF(static_cast<float>(hue / 360.0), static_cast<float>(sat), 0.75f);
}

QImage clothesSwatch(const core::ColorModel& model, const core::ColorModelOptions& o, QSize size,
                     int stripes) {
  if (model.empty() || static_cast<int>(model.bins.size()) != o.binCount()) return {};
  std::vector<int> order(model.bins.size());
  std::iota(order.begin(), order.end(), 0);
  const int n = std::min<int>(stripes, static_cast<int>(order.size()));
  std::partial_sort(order.begin(), order.begin() + n, order.end(),
                    [&](int a, int b) { return model.bins[size_t(a)] > model.bins[size_t(b)]; });
  double total = 0;
  for (int i = 0; i < n; ++i) total += model.bins[size_t(order[size_t(i)])];
  QImage image(size, QImage::Format_RGB32);
  image.fill(Qt::black);
  if (total <= 0) return image;
  QPainter p(&image);
  double x = 0;
  for (int i = 0; i < n; ++i) {
    const double w = size.width() * model.bins[size_t(order[size_t(i)])] / total;
    p.fillRect(QRectF(x, 0, w + 0.5, size.height()), binColor(order[size_t(i)], o));
    x += w;
  }
  return image;
}

}  // namespace heed::widgets
