#pragma once
// The image side of the candidate stage (core/README.md §4–5): each candidate's bounding box,
// colour model, head ROI and head width, from the pixels whose map cell lies in its region.
// Scratch buffers are reused between frames. Not thread-safe: one per pipeline.
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/candidates/candidate_options.h"
#include "core/candidates/map_candidate_detector.h"
#include "core/candidates/person_candidate.h"
#include "core/geometry/camera_model.h"

namespace heed::core {

class CandidateDescriber {
 public:
  // `options` should have passed validate() (MapCandidateDetector::create checks it).
  explicit CandidateDescriber(const CandidateOptions& options) : options_(options) {}

  // The pixels whose map cell lies in a candidate's region (`regions`, from the detection
  // that made `candidates`) give its bbox and colour model; the top head_band of them near
  // its height maximum its head width (the dense run of image columns they fill); the head
  // box projected with `camera_to_base` its head ROI.
  // pixel_cells/pixel_heights: PlanViewBuilder's per-pixel outputs; depth as built (m or
  // 16-bit × depth_scale). bgr may be empty (no colour model) or CV_8UC3 of the same size.
  void describe(const CandidateRegions& regions, const cv::Mat& bgr, const cv::Mat& depth,
                double depth_scale, const cv::Mat& pixel_cells, const cv::Mat& pixel_heights,
                const PinholeIntrinsics& intrinsics, const Eigen::Isometry3d& camera_to_base,
                std::vector<PersonCandidate>& candidates);

  // Head ROI of core/README.md §5 for a candidate at `base` with top at `top` (m); empty if
  // the box is behind the camera or outside the image.
  cv::Rect headRoi(const Eigen::Vector2d& base, double top, const PinholeIntrinsics& k,
                   const Eigen::Isometry3d& camera_to_base) const;

 private:
  // Per candidate: its pixels' box, its head points' box and their count and summed depth.
  struct PixelStats {
    int u0, v0, u1, v1, hu0, hu1, hv0, hv1, hn;
    double hz;
  };
  void gatherPixels(const CandidateRegions& regions, const cv::Mat& depth, double depth_scale,
                    const cv::Mat& pixel_cells, const cv::Mat& pixel_heights,
                    const std::vector<PersonCandidate>& candidates);
  // The head's run of columns: those holding at least `fraction` of the fullest column's
  // head points (at least one point).
  bool headColumns(int i, int width, double fraction, PixelStats& s) const;
  void measureHead(int i, int width, const PinholeIntrinsics& k, PixelStats& s,
                   PersonCandidate& cand) const;

  CandidateOptions options_;
  std::vector<PixelStats> stats_;
  cv::Mat pixel_label_, mask_;
  std::vector<int> col_count_;    // per candidate × image column: head points
  std::vector<float> col_depth_;  // per candidate × image column: their summed depth (m)
};

}  // namespace heed::core
