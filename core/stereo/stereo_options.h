#pragma once
// Options of the stereo stage (SPEC §2): cv::StereoSGBM's parameters. Plain value.
#include "core/common/result.h"

namespace heed::core {

enum class SgbmMode { Sgbm, Hh, Sgbm3Way, Hh4 };

struct StereoOptions {
  int min_disparity = 0;
  int num_disparities = 64;    // > 0, multiple of 16
  int block_size = 5;          // odd, 1..31
  int p1 = 0;                  // 0 = 8·channels·block_size²
  int p2 = 0;                  // 0 = 32·channels·block_size²
  int disp12_max_diff = 1;     // < 0 disables the left-right check
  int pre_filter_cap = 63;
  int uniqueness_ratio = 10;   // percent
  int speckle_window_size = 100;
  int speckle_range = 2;       // in disparity units (×16 internally by OpenCV)
  // 3-way SGBM: 3 paths instead of 5, ~15 % faster on one core at 640×480, bad-2px on the
  // Middlebury motorcycle equal to the 5-path mode (tests/core/tst_stereo.cpp).
  SgbmMode mode = SgbmMode::Sgbm3Way;
  bool grey = true;            // match on grey images (faster); false = on colour
  Status validate() const;
};

}  // namespace heed::core
