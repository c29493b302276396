#pragma once
// Camera models: pinhole intrinsics, stereo calibration, RGB-D calibration. Plain values.
#include <string>

#include "core/common/result.h"

namespace heed::core {

// The largest image side heed accepts from a file or the network (a camera of 16384 pixels
// across is larger than any it drives; a claim beyond is damage, refused before allocating).
inline constexpr int kMaxImageSide = 16384;

struct PinholeIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
  Status validate() const;
};

// Rectified stereo pair: Z = fx * baseline / (d + doffs), doffs = cx_right - cx_left.
struct StereoCalibration {
  PinholeIntrinsics left;
  double baseline = 0;  // m
  double doffs = 0;     // px
  Status validate() const;
  double depthFromDisparity(double d) const { return left.fx * baseline / (d + doffs); }
};

// Colour + registered depth image. depth_scale converts a 16-bit depth unit to metres.
struct RgbdCalibration {
  PinholeIntrinsics intrinsics;
  double depth_scale = 0.001;
  Status validate() const;
};

// Reads Middlebury 2014 calib.txt (cam0, doffs, baseline in mm, width, height, ndisp).
struct MiddleburyCalib {
  StereoCalibration calib;
  int ndisp = 0;
};
// Files above 64 KB are refused; width, height and ndisp must lie in 0..kMaxImageSide.
Result<MiddleburyCalib> loadMiddleburyCalib(const std::string& path);
// The same from the file's text; `path` names it in messages.
Result<MiddleburyCalib> parseMiddleburyCalib(const std::string& text, const std::string& path);

}  // namespace heed::core
