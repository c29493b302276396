#pragma once
// Options of the stereo stage (core/README.md §2): cv::StereoSGBM's parameters. Plain value.
#include "core/common/result.h"

namespace heed::core {

enum class SgbmMode { Sgbm, Hh, Sgbm3Way, Hh4 };

struct StereoOptions {
  int min_disparity = 0;
  int num_disparities = 64;  // > 0, multiple of 16
  int block_size = 5;        // odd, 1..31
  int p1 = 0;                // 0 = 8·channels·block_size²
  int p2 = 0;                // 0 = 32·channels·block_size²
  int disp12_max_diff = 1;   // < 0 disables the left-right check
  int pre_filter_cap = 63;
  int uniqueness_ratio = 10;  // percent
  int speckle_window_size = 100;
  int speckle_range = 2;  // in disparity units (×16 internally by OpenCV)
  // 5-path SGBM. Sgbm3Way is ~15 % faster on one core at 640×480 with the same Middlebury
  // bad-2px (tests/core/tst_stereo.cpp), but its horizontal streaks at depth edges widen
  // heads by up to 0.15 m, so a third of the head-size checks at 1.5 m fail with it
  // (robot.tst_pipeline_face_schedule: face in 29 of 45 frames against 45 of 45).
  SgbmMode mode = SgbmMode::Sgbm;
  bool grey = true;  // match on grey images (faster); false = on colour
  // Black columns put to the left of both images before matching and cut off after. SGBM
  // gives no disparity in the leftmost min_disparity + num_disparities columns (their match
  // could lie left of the right image): people at the image's left edge had no points.
  // Padding by p columns gives columns [nd − p, nd) disparities up to p, i.e. the far part of
  // the range, at (width + p) / width of the matching time. −1 = num_disparities / 2 (at
  // 320×240 and 64 disparities: 32 columns, people beyond 1.0 m). A quarter (16 columns,
  // people beyond 2.1 m) took Table I at 2.5 m from 94 to 100 %; half took the crowd's MOTA
  // from 68.4 to 73.0 % (people 20–30° to the left had no points; README "Accuracy").
  // 0 = none (plain SGBM).
  int pad_left = -1;
  int padColumns() const { return pad_left < 0 ? num_disparities / 2 : pad_left; }
  Status validate() const;
};

}  // namespace heed::core
