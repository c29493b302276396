#pragma once
// DepthImage: one depth image as heed reads it — CV_32FC1 in metres, or CV_16UC1 × scale
// (RGB-D sensors' millimetres). Depths outside [z_min, z_max] (and 0, NaN, inf) are not
// points; metresAt() returns the raw value, callers judge it with valid().
#include <cmath>

#include <opencv2/core.hpp>

namespace heed::core {

struct DepthImage {
  const cv::Mat& depth;
  double scale = 1.0;
  double z_min = 0.3, z_max = 8.0;

  // Whether the image has a type heed reads.
  bool readable() const { return depth.type() == CV_32FC1 || depth.type() == CV_16UC1; }
  // Depth of pixel (u, v) in metres.
  float metresAt(int v, int u) const {
    if (depth.type() == CV_32FC1) return depth.ptr<float>(v)[u];
    return static_cast<float>(depth.ptr<unsigned short>(v)[u] * scale);
  }
  // Whether z is a point: finite, positive and within [z_min, z_max].
  bool valid(float z) const { return std::isfinite(z) && z > 0 && z >= z_min && z <= z_max; }
};

}  // namespace heed::core
