#pragma once
// Texture: an image with a mip pyramid for the ray caster, sampled bilinearly at the level
// that matches a pixel's footprint (keeps distant brick and faces from aliasing, so that
// stereo matching and the face cascade see what a real camera would). Immutable once
// loaded; sampling is thread-safe.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/result.h"

namespace heed::robot::sim {

class Texture {
 public:
  // Reads a grey or colour image; grey images are replicated to three channels.
  static core::Result<Texture> load(const std::string& path);
  static Texture fromImage(const cv::Mat& bgr);  // CV_8UC3

  int width() const { return levels_.empty() ? 0 : levels_[0].cols; }
  int height() const { return levels_.empty() ? 0 : levels_[0].rows; }
  float meanGrey() const { return mean_grey_; }
  const cv::Mat& level(int i) const { return levels_[i]; }

  // u, v in texels of level 0 (wrapping or clamped); texels_per_pixel picks the mip level
  // (nearest, by its power of two); returns BGR 0..1.
  void sample(float u, float v, float texels_per_pixel, float out[3], bool wrap = true) const;

  // Box-filtered: the mean of 2×2 samples spread over the pixel's footprint, each from the
  // sharp level for half the footprint — what a camera pixel integrates, for small detailed
  // things such as faces far away.
  void sampleBox(float u, float v, float texels_per_pixel, float out[3], bool wrap = true) const;

 private:
  void sampleLevel(int level, float u, float v, float out[3], bool wrap) const;
  std::vector<cv::Mat> levels_;  // CV_32FC3, 0..1
  float mean_grey_ = 0.5f;
  bool pow2_ = false;
};

}  // namespace heed::robot::sim
