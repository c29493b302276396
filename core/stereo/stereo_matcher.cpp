#include "core/stereo/stereo_matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/external_call.h"

namespace heed::core {

namespace {
int cvMode(SgbmMode m) {
  switch (m) {
    case SgbmMode::Hh:
      return cv::StereoSGBM::MODE_HH;
    case SgbmMode::Sgbm3Way:
      return cv::StereoSGBM::MODE_SGBM_3WAY;
    case SgbmMode::Hh4:
      return cv::StereoSGBM::MODE_HH4;
    case SgbmMode::Sgbm:
      break;
  }
  return cv::StereoSGBM::MODE_SGBM;
}

Status checkImage(const cv::Mat& m, const char* which) {
  if (m.empty()) return makeError(std::string("stereo: the ") + which + " image is empty");
  if (m.type() != CV_8UC1 && m.type() != CV_8UC3)
    return makeError(std::string("stereo: the ") + which +
                     " image must be 8-bit grey or BGR (CV_8UC1 or CV_8UC3), got type " +
                     std::to_string(m.type()));
  return {};
}

// A pixel of the left strip whose disparity puts its match left of column 0 was matched to the
// black padding, which is never right: no disparity there, as SGBM alone would give.
void invalidateMatchesIntoThePad(cv::Mat& disparity16, int min_disparity, int strip) {
  const short invalid = static_cast<short>((min_disparity - 1) * 16);
  const int w = std::min(strip, disparity16.cols);
  for (int v = 0; v < disparity16.rows; ++v) {
    short* d = disparity16.ptr<short>(v);
    for (int u = 0; u < w; ++u)
      if (d[u] > invalid && d[u] > u * 16) d[u] = invalid;
  }
}

}  // namespace

StereoMatcher::StereoMatcher(const StereoOptions& options) : options_(options) {
  sgbm_ = makeSgbm(options_, options_.grey ? 1 : 3);
}

Result<StereoMatcher> StereoMatcher::create(const StereoOptions& options) {
  if (auto s = options.validate(); !s) return s.error();
  return StereoMatcher(options);
}

cv::Ptr<cv::StereoSGBM> StereoMatcher::makeSgbm(const StereoOptions& o, int channels) {
  const int area = o.block_size * o.block_size;
  const int p1 = o.p1 > 0 ? o.p1 : 8 * channels * area;
  const int p2 = o.p2 > 0 ? o.p2 : 32 * channels * area;
  return cv::StereoSGBM::create(o.min_disparity, o.num_disparities, o.block_size, p1, p2,
                                o.disp12_max_diff, o.pre_filter_cap, o.uniqueness_ratio,
                                o.speckle_window_size, o.speckle_range, cvMode(o.mode));
}

Status StereoMatcher::computeDisparity(const cv::Mat& left, const cv::Mat& right,
                                       cv::Mat& disparity16) {
  if (auto s = checkImage(left, "left"); !s) return s;
  if (auto s = checkImage(right, "right"); !s) return s;
  if (left.size() != right.size())
    return makeError("stereo: left and right images differ in size (" + std::to_string(left.cols) +
                     "x" + std::to_string(left.rows) + " vs " + std::to_string(right.cols) + "x" +
                     std::to_string(right.rows) + ")");
  if (left.type() != right.type())
    return makeError("stereo: left and right images differ in type (one grey, one colour)");
  if (left.cols <= options_.num_disparities + options_.min_disparity)
    return makeError("stereo: the image (" + std::to_string(left.cols) +
                     " px wide) must be wider than num_disparities (" +
                     std::to_string(options_.num_disparities) + ")");
  const cv::Mat* l = &left;
  const cv::Mat* r = &right;
  if (options_.grey && left.channels() == 3) {
    cv::cvtColor(left, grey_left_, cv::COLOR_BGR2GRAY);
    cv::cvtColor(right, grey_right_, cv::COLOR_BGR2GRAY);
    l = &grey_left_;
    r = &grey_right_;
  } else if (!options_.grey && left.channels() == 1) {
    cv::cvtColor(left, grey_left_, cv::COLOR_GRAY2BGR);
    cv::cvtColor(right, grey_right_, cv::COLOR_GRAY2BGR);
    l = &grey_left_;
    r = &grey_right_;
  }
  {
    // OpenCV 4.6's SGBM allocates its cost buffers (cv::utils::BufferArea) and medianBlur's
    // in-place copy on every call; it takes no scratch memory from the caller.
    ExternalCallScope opencv;
    const int pad = options_.padColumns();
    if (pad > 0) {
      cv::copyMakeBorder(*l, padded_left_, 0, 0, pad, 0, cv::BORDER_CONSTANT, cv::Scalar::all(0));
      cv::copyMakeBorder(*r, padded_right_, 0, 0, pad, 0, cv::BORDER_CONSTANT, cv::Scalar::all(0));
      sgbm_->compute(padded_left_, padded_right_, padded_disparity_);
      padded_disparity_(cv::Rect(pad, 0, l->cols, l->rows)).copyTo(disparity16);
      invalidateMatchesIntoThePad(disparity16, options_.min_disparity,
                                  options_.min_disparity + options_.num_disparities);
    } else {
      sgbm_->compute(*l, *r, disparity16);
    }
  }
  return {};
}

void StereoMatcher::disparityToDepth(const cv::Mat& disparity16, const StereoCalibration& calib,
                                     cv::Mat& depth, int min_disparity) {
  depth.create(disparity16.size(), CV_32FC1);
  const double fb = calib.left.fx * calib.baseline;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const int invalid_below = min_disparity * 16;
  for (int v = 0; v < disparity16.rows; ++v) {
    const short* d = disparity16.ptr<short>(v);
    float* z = depth.ptr<float>(v);
    for (int u = 0; u < disparity16.cols; ++u) {
      const double disp = d[u] * (1.0 / 16.0) + calib.doffs;
      // SGBM marks invalid pixels with (min_disparity − 1)·16; a non-positive total
      // disparity has no finite depth either.
      z[u] = (d[u] >= invalid_below && disp > 0) ? static_cast<float>(fb / disp) : nan;
    }
  }
}

void StereoMatcher::disparityToPoints(const cv::Mat& disparity, const StereoCalibration& calib,
                                      cv::Mat& points) {
  CV_Assert(disparity.type() == CV_32FC1);
  points.create(disparity.size(), CV_32FC3);
  const auto& k = calib.left;
  const double fb = k.fx * calib.baseline;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < disparity.rows; ++v) {
    const float* d = disparity.ptr<float>(v);
    cv::Vec3f* p = points.ptr<cv::Vec3f>(v);
    for (int u = 0; u < disparity.cols; ++u) {
      const double disp = static_cast<double>(d[u]) + calib.doffs;
      if (!std::isfinite(disp) || disp <= 0) {
        p[u] = cv::Vec3f(nan, nan, nan);
        continue;
      }
      const double z = fb / disp;
      p[u] = cv::Vec3f(static_cast<float>((u - k.cx) * z / k.fx),
                       static_cast<float>((v - k.cy) * z / k.fy), static_cast<float>(z));
    }
  }
}

Status StereoMatcher::computeDepth(const cv::Mat& left, const cv::Mat& right,
                                   const StereoCalibration& calib, cv::Mat& depth) {
  if (auto s = calib.validate(); !s) return s;
  if (auto s = computeDisparity(left, right, disparity_); !s) return s;
  // Same values as disparityToDepth, looked up: SGBM's output is one of
  // (min_disparity − 1)·16 … (min_disparity + num_disparities)·16.
  const double fb = calib.left.fx * calib.baseline;
  const int lo = (options_.min_disparity - 1) * 16;
  const int hi = (options_.min_disparity + options_.num_disparities) * 16;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  if (depth_lut_.size() != static_cast<size_t>(hi - lo + 1) || lut_fb_ != fb ||
      lut_doffs_ != calib.doffs) {
    depth_lut_.resize(static_cast<size_t>(hi - lo + 1));
    for (int d = lo; d <= hi; ++d) {
      const double disp = d * (1.0 / 16.0) + calib.doffs;
      depth_lut_[static_cast<size_t>(d - lo)] =
          (d >= options_.min_disparity * 16 && disp > 0) ? static_cast<float>(fb / disp) : nan;
    }
    lut_fb_ = fb;
    lut_doffs_ = calib.doffs;
  }
  depth.create(disparity_.size(), CV_32FC1);
  const float* lut = depth_lut_.data();
  for (int v = 0; v < disparity_.rows; ++v) {
    const short* d = disparity_.ptr<short>(v);
    float* z = depth.ptr<float>(v);
    for (int u = 0; u < disparity_.cols; ++u) {
      const int i = d[u] - lo;
      z[u] = (i >= 0 && d[u] <= hi) ? lut[i] : nan;
    }
  }
  return {};
}

}  // namespace heed::core
