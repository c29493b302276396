#include "core/attention/skin_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/color/hsv_pixel.h"
#include "core/common/depth_image.h"

namespace heed::core {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kHueScale = 60.0;  // degrees of hue that weigh as much as Δs = 1
constexpr int kHueBins = 720;       // 0.5° histogram for the circular median
constexpr int kSatBins = 1000;

std::string percent(int part, int whole) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f %%", whole > 0 ? 100.0 * part / whole : 0.0);
  return buf;
}

// Median of a histogram (bin index, fractional within the bin is ignored).
int histMedian(const int* h, int n, long total) {
  long acc = 0;
  for (int i = 0; i < n; ++i) {
    acc += h[i];
    if (2 * acc >= total) return i;
  }
  return n - 1;
}
}  // namespace

Status SkinModelOptions::validate() const {
  auto bad = [](const std::string& w) { return Status(makeError("SkinModelOptions: " + w)); };
  if (!(dark_limit >= 0 && dark_limit < 255))
    return bad("dark_limit must be in [0, 255), got " + std::to_string(dark_limit));
  if (!(bright_limit > dark_limit && bright_limit <= 255))
    return bad("bright_limit must be in (dark_limit, 255], got " + std::to_string(bright_limit));
  if (!(min_saturation >= 0 && min_saturation < 1))
    return bad("min_saturation must be in [0, 1), got " + std::to_string(min_saturation));
  if (!(relative_dark >= 0 && relative_dark < 1))
    return bad("relative_dark must be in [0, 1), got " + std::to_string(relative_dark));
  if (min_pixels < 1) return bad("min_pixels must be >= 1, got " + std::to_string(min_pixels));
  if (!(min_usable_fraction >= 0 && min_usable_fraction <= 1))
    return bad("min_usable_fraction must be in [0, 1], got " + std::to_string(min_usable_fraction));
  return {};
}

namespace {
// Why a face crop gave too few usable pixels: the largest of the three rejections.
std::string unusableReason(int dark, int clipped, int grey, int total, const SkinModelOptions& o) {
  if (dark >= clipped && dark >= grey)
    return "too dark: " + percent(dark, total) + " of the face pixels have V < " +
           std::to_string(int(o.dark_limit));
  if (clipped >= grey)
    return "saturated: " + percent(clipped, total) +
           " of the face pixels are clipped (a channel >= " + std::to_string(int(o.bright_limit)) +
           ")";
  return "no colour: " + percent(grey, total) + " of the face pixels are grey (S < " +
         std::to_string(o.min_saturation) + ")";
}
}  // namespace

Result<SkinModel> SkinModel::fromFace(const cv::Mat& face, const SkinModelOptions& o) {
  if (auto st = o.validate(); !st) return st.error();
  if (face.empty()) return makeError("no skin model: the face crop is empty");
  if (face.type() != CV_8UC3)
    return makeError("no skin model: the face crop must be 8-bit BGR (CV_8UC3)");
  const cv::Rect core(face.cols / 5, face.rows / 4, std::max(1, face.cols * 3 / 5),
                      std::max(1, face.rows * 3 / 5));
  const cv::Mat c = face(core & cv::Rect(0, 0, face.cols, face.rows));

  // On the stack: building a model allocates nothing (core/README.md §12).
  std::array<int, kHueBins> hue_hist{};
  std::array<int, kSatBins> sat_hist{};
  std::array<int, 256> val_hist{};
  int total = 0, dark = 0, clipped = 0, grey = 0, usable = 0;
  double sx = 0, sy = 0;  // circular mean direction of the hue
  for (int r = 0; r < c.rows; ++r) {
    const std::uint8_t* p = c.ptr<std::uint8_t>(r);
    for (int x = 0; x < c.cols; ++x, p += 3) {
      ++total;
      const HsvPixel hsv = bgrToHsv(p[0], p[1], p[2]);
      if (std::max({p[0], p[1], p[2]}) >= o.bright_limit) {
        ++clipped;
        continue;
      }
      if (hsv.v < o.dark_limit) {
        ++dark;
        continue;
      }
      if (hsv.s < o.min_saturation) {
        ++grey;
        continue;
      }
      ++usable;
      hue_hist[std::min(kHueBins - 1, int(hsv.h * kHueBins / 360.0f))]++;
      sat_hist[std::min(kSatBins - 1, int(hsv.s * kSatBins))]++;
      val_hist[std::min(255, int(hsv.v))]++;
      const double a = hsv.h * kPi / 180.0;
      sx += std::cos(a);
      sy += std::sin(a);
    }
  }
  const int needed = std::max(o.min_pixels, int(std::ceil(o.min_usable_fraction * total)));
  if (usable < needed) {
    const std::string why = unusableReason(dark, clipped, grey, total, o);
    return makeError("no skin model: " + why + "; " + std::to_string(usable) +
                     " usable pixels of " + std::to_string(total) + ", need " +
                     std::to_string(needed));
  }

  // Circular median: cut the circle opposite the mean direction, take the linear median.
  double mean_deg = std::atan2(sy, sx) * 180.0 / kPi;
  if (mean_deg < 0) mean_deg += 360.0;
  const int cut = int(std::fmod(mean_deg + 180.0, 360.0) * kHueBins / 360.0) % kHueBins;
  long acc = 0;
  int med_bin = cut;
  for (int k = 0; k < kHueBins; ++k) {
    const int b = (cut + k) % kHueBins;
    acc += hue_hist[size_t(b)];
    if (2 * acc >= usable) {
      med_bin = b;
      break;
    }
  }
  SkinModel m;
  m.hue_ = (med_bin + 0.5) * 360.0 / kHueBins;
  m.sat_ = (histMedian(sat_hist.data(), kSatBins, usable) + 0.5) / kSatBins;
  m.value_ = histMedian(val_hist.data(), 256, usable) + 0.5;
  m.pixels_ = usable;
  m.options_ = o;
  return m;
}

double SkinModel::distance(double hue_deg, double saturation) const {
  const double dh = hueDistance(float(hue_deg), float(hue_)) / kHueScale;
  const double ds = saturation - sat_;
  return std::sqrt(dh * dh + ds * ds);
}

int SkinModel::countSkin(const cv::Mat& roi, double tau) const {
  return countSkin(roi, tau, cv::Mat(), 1.0, 0.0, 0.0);
}

int SkinModel::countSkin(const cv::Mat& roi, double tau, const cv::Mat& depth, double depth_scale,
                         double z_lo, double z_hi) const {
  if (roi.empty() || roi.type() != CV_8UC3 || !(tau > 0) || pixels_ == 0) return 0;
  const DepthImage d{depth, depth_scale};
  const bool gated = depth.size() == roi.size() && d.readable() && z_hi > z_lo;
  const float lo = float(z_lo), hi = float(z_hi);
  const float v_min = float(std::max(options_.dark_limit, options_.relative_dark * value_));
  const float t2 = float(tau * tau);
  const float hue = float(hue_), sat = float(sat_);
  int n = 0;
  for (int r = 0; r < roi.rows; ++r) {
    const std::uint8_t* p = roi.ptr<std::uint8_t>(r);
    for (int x = 0; x < roi.cols; ++x, p += 3) {
      if (gated) {
        const float z = d.metresAt(r, x);
        if (!(z >= lo && z <= hi)) continue;  // elsewhere, or unknown (NaN, 0)
      }
      if (std::max({p[0], p[1], p[2]}) >= options_.bright_limit) continue;
      const HsvPixel hsv = bgrToHsv(p[0], p[1], p[2]);
      if (hsv.v < v_min) continue;
      const float dh = hueDistance(hsv.h, hue) / float(kHueScale);
      const float ds = hsv.s - sat;
      if (dh * dh + ds * ds <= t2) ++n;
    }
  }
  return n;
}

double faceAttention(int n_skin, double z, double fx, double fy, double face_area) {
  auto ok = [](double v) { return std::isfinite(v) && v > 0; };
  if (!ok(z) || !ok(fx) || !ok(fy) || !ok(face_area) || n_skin <= 0) return 0.0;
  const double a_img = face_area * fx * fy / (z * z);
  return std::min(1.0, double(n_skin) / a_img);
}

}  // namespace heed::core
