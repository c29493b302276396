#pragma once
// A person candidate found in the likelihood map (core/README.md §4), before or after face check.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/color/color_model.h"

namespace heed::core {

struct PersonCandidate {
  Eigen::Vector2d base{0, 0};   // sub-cell position on the floor, base_link (m)
  Eigen::Vector2d odom{0, 0};   // the same in odom (m)
  double occupancy_region = 0;  // OR (m²)
  double height_region = 0;     // HR (m): top of the person above the floor
  double likelihood = 0;        // L ∈ [0, 1]
  double distance = 0;          // m, from the camera's vertical axis in base_link
  cv::Rect bbox;                // image bounding box of its points (px)
  ColorModel color;             // of the pixels whose points fall in its region
  cv::Rect head_roi;            // projected head ROI (px), empty if outside the image
  double head_width = 0;        // m, width of the top head_band of its points (0 = unknown)
  cv::Rect head_rect;           // image extent of the points head_width was measured on (px)
  bool head_sized = false;      // head_width within the head limits: worth a face check
  bool face = false;            // a face was verified in the head ROI this frame
  cv::Rect face_rect;           // image coordinates of the face (px)
};

}  // namespace heed::core
