#pragma once
// Region operations of core/README.md §4 over a k × k window centred on each cell (k odd), clipped
// at the map border: OR = windowed sum via an integral image, HR = windowed maximum via the
// separable van Herk / Gil-Werman running max. Both cost O(cells) whatever k is. The
// RegionOps object only holds scratch buffers: one per pipeline, not thread-safe.
#include <vector>

#include <opencv2/core.hpp>

namespace heed::core {

class RegionOps {
 public:
  // Window side in cells for a region of side zeta_r metres on cells of `cell` metres:
  // the odd number nearest to zeta_r / cell, ties rounded up (0.6 m / 0.03 m → 21).
  static int windowCells(double zeta_r, double cell);

  // dst(c) = Σ src over the window centred on c (CV_32FC1 in, CV_32FC1 out).
  void regionSum(const cv::Mat& src, int k, cv::Mat& dst);
  // dst(c) = max src over the window centred on c (CV_32FC1 in, CV_32FC1 out).
  void regionMax(const cv::Mat& src, int k, cv::Mat& dst);

 private:
  cv::Mat integral_, tmp_, gv_, hv_;
  std::vector<float> g_, h_, line_, ninf_;
};

}  // namespace heed::core
