#pragma once
// Head peaks (core/README.md §4, the rule written at the top of head_peaks.cpp): the distinct
// heads in the height map H, by which people standing closer than ζ_R are told apart.
// Scratch buffers are reused between frames. Not thread-safe: one per detector.
#include <array>
#include <vector>

#include <opencv2/core.hpp>

#include "core/candidates/candidate_options.h"
#include "core/maps/region_ops.h"

namespace heed::core {

class HeadPeaks {
 public:
  // Finds the distinct heads of `height` (H, m) with `occupancy` (O) on cells of `cell` m.
  void find(const cv::Mat& height, const cv::Mat& occupancy, double cell,
            const CandidateOptions& options);
  void clear();
  // Removes the heads whose `drop` entry is non-zero (drop.size() == heads().size()).
  void erase(const std::vector<char>& drop);
  // The heads found (cells, x = column, y = row), highest first, and each one's height.
  const std::vector<cv::Point>& heads() const { return heads_; }
  const std::vector<float>& heights() const { return head_height_; }

 private:
  void collectPeaks(const cv::Mat& height, const cv::Mat& occupancy, int rh,
                    const CandidateOptions& o);
  bool solid(const cv::Mat& height, const cv::Mat& occupancy, int x, int y, int rh,
             const CandidateOptions& o) const;
  bool joinsHead(const cv::Mat& height, cv::Point q, float level, int radius);
  void reserveFor(size_t cells);

  RegionOps ops_;
  cv::Mat peak_max_;
  std::vector<cv::Point> peaks_, heads_;
  std::vector<float> head_height_;
  std::vector<std::array<double, 3>> plateau_;  // Σx, Σy, n of a head's flat top
  std::vector<unsigned> visit_;                 // flood-fill marks, one stamp per fill
  unsigned stamp_ = 0;
  std::vector<int> stack_;
  std::vector<cv::Point> head_cell_;
};

}  // namespace heed::core
