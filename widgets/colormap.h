#pragma once
// Perceptual colormaps for scalar maps (viridis, inferno): a 256-entry table looked up by a
// value normalised to [0, 1]. Plain value; const members are safe from any thread.
#include <array>
#include <cstdint>

#include <QImage>
#include <QString>
#include <QStringList>

#include <opencv2/core.hpp>

namespace heed::widgets {

enum class ColormapKind { Viridis, Inferno };

namespace detail {
extern const std::array<std::uint32_t, 256> kViridis;
extern const std::array<std::uint32_t, 256> kInferno;
}  // namespace detail

class Colormap {
 public:
  explicit Colormap(ColormapKind kind = ColormapKind::Viridis) : kind_(kind) {}

  ColormapKind kind() const { return kind_; }
  QString name() const;
  static QStringList names();                         // in ColormapKind order
  static ColormapKind fromName(const QString& name);  // unknown → viridis

  QRgb entry(int index) const;  // index clamped to [0, 255], opaque
  QRgb at(double t) const;      // t ∈ [0, 1] (clamped; NaN → the lowest colour)
  QRgb lowest() const { return entry(0); }
  QRgb highest() const { return entry(255); }

 private:
  const std::array<std::uint32_t, 256>& table() const;
  ColormapKind kind_;
};

// A CV_32FC1 map as a colour image, `lo` at the lowest colour and `hi` at the highest (values
// outside are clamped). Pixel (x, y) of the image is element (row y, col x) of the map.
QImage colorize(const cv::Mat& map, const Colormap& colormap, double lo, double hi);
// The same into `image`, reusing its pixels when it already has the map's size (a view that
// colours a map every frame then allocates nothing); flip_rows: image row y is map row
// rows − 1 − y. An empty or non-CV_32FC1 map gives an empty image.
void colorizeInto(QImage& image, const cv::Mat& map, const Colormap& colormap, double lo, double hi,
                  bool flip_rows = false);

// The finite minimum and maximum of a CV_32FC1 map; {0, 1} when it has no finite value and a
// range of at least `min_span` around a constant map, so that a colour bar stays readable.
struct ValueRange {
  double lo = 0, hi = 1;
};
ValueRange finiteRange(const cv::Mat& map, double min_span = 1e-6);

}  // namespace heed::widgets
