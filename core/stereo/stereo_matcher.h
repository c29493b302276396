#pragma once
// StereoMatcher (core/README.md §2): disparity by cv::StereoSGBM on a rectified pair, and
// conversion of the disparity to camera depth Z = fx·B/(d + doffs). Buffers are reused between
// frames, so after the first frame of a given size it does not allocate. Not thread-safe: one per
// pipeline.
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/result.h"
#include "core/geometry/camera_model.h"
#include "core/stereo/stereo_options.h"

namespace cv {
class StereoSGBM;
}

namespace heed::core {

class StereoMatcher {
 public:
  static Result<StereoMatcher> create(const StereoOptions& options);
  // Move-only: a copy would share the cv::StereoSGBM and its buffers.
  StereoMatcher(StereoMatcher&&) noexcept = default;
  StereoMatcher& operator=(StereoMatcher&&) noexcept = default;
  StereoMatcher(const StereoMatcher&) = delete;
  StereoMatcher& operator=(const StereoMatcher&) = delete;

  // Disparity (CV_16SC1, 16× fixed point, invalid < min_disparity·16) of a rectified pair:
  // CV_8UC1 or CV_8UC3, same size.
  Status computeDisparity(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity16);
  // Depth (CV_32FC1, m) from a 16× fixed point disparity; invalid pixels → NaN.
  static void disparityToDepth(const cv::Mat& disparity16, const StereoCalibration& calib,
                               cv::Mat& depth, int min_disparity = 0);
  // 3-D points (CV_32FC3, camera optical frame, m) of a disparity in pixels (CV_32FC1, e.g.
  // a ground truth; non-finite or d + doffs ≤ 0 → NaN): Z = fx·B/(d + doffs),
  // X = (u − cx)·Z/fx, Y = (v − cy)·Z/fy.
  static void disparityToPoints(const cv::Mat& disparity, const StereoCalibration& calib,
                                cv::Mat& points);
  // Both steps; `depth` is reused.
  Status computeDepth(const cv::Mat& left, const cv::Mat& right, const StereoCalibration& calib,
                      cv::Mat& depth);
  const cv::Mat& disparity() const { return disparity_; }
  const StereoOptions& options() const { return options_; }

  // A cv::StereoSGBM with exactly the options' settings (for comparisons against plain
  // OpenCV): channels = 1 for grey input, 3 for colour.
  static cv::Ptr<cv::StereoSGBM> makeSgbm(const StereoOptions& options, int channels);

 private:
  explicit StereoMatcher(const StereoOptions& options);
  StereoOptions options_;
  cv::Ptr<cv::StereoSGBM> sgbm_;
  cv::Mat grey_left_, grey_right_, disparity_;
  cv::Mat padded_left_, padded_right_, padded_disparity_;  // pad_left > 0
  // Depth of every 16× fixed-point disparity SGBM can return, for the calibration it was
  // built for (computeDepth looks depth up instead of dividing per pixel).
  std::vector<float> depth_lut_;
  double lut_fb_ = 0, lut_doffs_ = 0;
};

}  // namespace heed::core
