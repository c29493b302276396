#include "core/color/color_model.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/color/hsv_pixel.h"

namespace heed::core {

Status ColorModelOptions::validate() const {
  auto bad = [](const std::string& what) {
    return Status(makeError("ColorModelOptions: " + what));
  };
  if (hue_bins < 1 || hue_bins > 180)
    return bad("hue_bins must be in [1, 180], got " + std::to_string(hue_bins));
  if (sat_bins < 1 || sat_bins > 255)
    return bad("sat_bins must be in [1, 255], got " + std::to_string(sat_bins));
  if (grey_bins < 1 || grey_bins > 256)
    return bad("grey_bins must be in [1, 256], got " + std::to_string(grey_bins));
  if (!std::isfinite(min_saturation) || min_saturation < 0 || min_saturation >= 255)
    return bad("min_saturation must be in [0, 255) (0-255 scale), got " +
               std::to_string(min_saturation));
  if (!std::isfinite(min_value) || min_value < 0 || min_value >= 255)
    return bad("min_value must be in [0, 255) (0-255 scale), got " + std::to_string(min_value));
  if (!std::isfinite(update_rate) || update_rate < 0 || update_rate > 1)
    return bad("update_rate (lambda_c) must be in [0, 1], got " + std::to_string(update_rate));
  return {};
}

void computeColorModel(const cv::Mat& bgr, const cv::Mat& mask, const ColorModelOptions& o,
                       ColorModel& out) {
  const bool grey_input = bgr.type() == CV_8UC1;
  const bool mask_ok = mask.empty() || (mask.type() == CV_8UC1 && mask.size() == bgr.size());
  if (bgr.empty() || (bgr.type() != CV_8UC3 && !grey_input) || !mask_ok || o.hue_bins < 1 ||
      o.sat_bins < 1 || o.grey_bins < 1) {
    out.bins.clear();  // keeps capacity
    return;
  }
  const int chroma = o.hue_bins * o.sat_bins;
  out.bins.assign(static_cast<size_t>(chroma + o.grey_bins), 0.0f);
  float* bins = out.bins.data();

  // Saturation bins span [min_saturation, 255]: pixels below it go to the grey bins anyway.
  const float s_min = float(o.min_saturation / 255.0);
  const float s_scale = float(o.sat_bins) / std::max(1e-6f, 1.0f - s_min);
  const float h_scale = float(o.hue_bins) / 360.0f;
  const float v_scale = float(o.grey_bins) / 256.0f;
  const float v_min = float(o.min_value);
  double total = 0;
  for (int r = 0; r < bgr.rows; ++r) {
    const std::uint8_t* px = bgr.ptr<std::uint8_t>(r);
    const std::uint8_t* m = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(r);
    for (int c = 0; c < bgr.cols; ++c) {
      if (m && !m[c]) continue;
      int bin;
      if (grey_input) {
        bin = chroma + std::min(o.grey_bins - 1, int(float(px[c]) * v_scale));
      } else {
        const std::uint8_t* p = px + 3 * c;
        const HsvPixel hsv = bgrToHsv(p[0], p[1], p[2]);
        if (hsv.s < s_min || hsv.v < v_min) {
          bin = chroma + std::min(o.grey_bins - 1, int(hsv.v * v_scale));
        } else {
          const int hb = std::min(o.hue_bins - 1, int(hsv.h * h_scale));
          const int sb = std::min(o.sat_bins - 1, std::max(0, int((hsv.s - s_min) * s_scale)));
          bin = hb * o.sat_bins + sb;
        }
      }
      bins[bin] += 1.0f;
      total += 1.0;
    }
  }
  if (total <= 0) {
    out.bins.clear();
    return;
  }
  const float inv = float(1.0 / total);
  for (float& b : out.bins) b *= inv;
}

double bhattacharyya(const ColorModel& a, const ColorModel& b) {
  if (a.empty() || b.empty() || a.bins.size() != b.bins.size()) return 1.0;
  double bc = 0;
  for (size_t i = 0; i < a.bins.size(); ++i)
    bc += std::sqrt(std::max(0.0, double(a.bins[i])) * std::max(0.0, double(b.bins[i])));
  const double d = 1.0 - bc;
  return d <= 0 ? 0.0 : std::min(1.0, std::sqrt(d));
}

void blendColorModel(ColorModel& p, const ColorModel& q, double lambda) {
  if (q.empty()) return;
  if (p.empty() || p.bins.size() != q.bins.size()) {
    p.bins = q.bins;
    return;
  }
  lambda = std::clamp(lambda, 0.0, 1.0);
  double sum = 0;
  for (size_t i = 0; i < p.bins.size(); ++i) {
    p.bins[i] = float((1.0 - lambda) * p.bins[i] + lambda * q.bins[i]);
    sum += p.bins[i];
  }
  if (sum <= 0) return;
  const float inv = float(1.0 / sum);
  for (float& b : p.bins) b *= inv;
}

}  // namespace heed::core
