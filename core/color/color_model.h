#pragma once
// HSV colour model of a person's clothes (core/README.md §6): n_h × n_s chromatic bins plus n_v
// grey bins for pixels too dark or unsaturated to carry hue; normalised to sum 1.
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/result.h"

namespace heed::core {

struct ColorModelOptions {
  int hue_bins = 8;
  int sat_bins = 8;
  int grey_bins = 8;
  double min_saturation = 0.1 * 255;  // below: grey bin
  double min_value = 0.2 * 255;       // below: grey bin
  double update_rate = 0.1;           // λc
  Status validate() const;
  int binCount() const { return hue_bins * sat_bins + grey_bins; }
};

struct ColorModel {
  std::vector<float> bins;  // empty = no model
  bool empty() const { return bins.empty(); }
};

// Histogram of the BGR pixels of `image` where `mask` is non-zero (mask may be empty = all).
// `out` is reused (no allocation once sized).
void computeColorModel(const cv::Mat& bgr, const cv::Mat& mask, const ColorModelOptions& o,
                       ColorModel& out);
// Bhattacharyya distance sqrt(1 − Σ sqrt(a_u b_u)) ∈ [0, 1]; 1 if either is empty.
double bhattacharyya(const ColorModel& a, const ColorModel& b);
// p ← normalise((1−λ)·p + λ·q).
void blendColorModel(ColorModel& p, const ColorModel& q, double lambda);

}  // namespace heed::core
