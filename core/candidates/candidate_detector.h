#pragma once
// CandidateDetector (core/README.md §4): likelihood map → person candidates with sub-cell position,
// OR, HR, L; then, in the image, each candidate's bounding box, colour model, head ROI and
// head width. Scratch buffers are reused between frames. Not thread-safe: one per pipeline.
#include <array>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/common/result.h"
#include "core/geometry/camera_model.h"
#include "core/maps/candidate_options.h"
#include "core/maps/likelihood_map.h"
#include "core/maps/person_candidate.h"
#include "core/maps/plan_view_maps.h"

namespace heed::core {

class CandidateDetector {
 public:
  static Result<CandidateDetector> create(const CandidateOptions& options);

  // Fills maps.likelihood and `out` (base position, OR, HR, L, distance from `camera_xy`).
  // `out` is resized; its elements (and their colour buffers) are reused.
  void detect(PlanViewMaps& maps, const Eigen::Vector2d& camera_xy,
              std::vector<PersonCandidate>& out);

  // Image side of the candidates found by the last detect(): the pixels whose map cell
  // lies in a candidate's region give its bbox and colour model; the top head_band of them
  // near its height maximum its head width (the dense run of image columns they fill); the
  // head box projected with `camera_to_base` its head ROI.
  // pixel_cells/pixel_heights: PlanViewBuilder's per-pixel outputs; depth as built (m or
  // 16-bit × depth_scale). bgr may be empty (no colour model) or CV_8UC3 of the same size.
  void describe(const cv::Mat& bgr, const cv::Mat& depth, double depth_scale,
                const cv::Mat& pixel_cells, const cv::Mat& pixel_heights,
                const PinholeIntrinsics& intrinsics, const Eigen::Isometry3d& camera_to_base,
                std::vector<PersonCandidate>& candidates);

  // Head ROI of core/README.md §5 for a candidate at `base` with top at `top` (m); empty if the box is
  // behind the camera or outside the image.
  cv::Rect headRoi(const Eigen::Vector2d& base, double top, const PinholeIntrinsics& k,
                   const Eigen::Isometry3d& camera_to_base) const;

  const LikelihoodMap& likelihoodMap() const { return likelihood_; }
  const CandidateOptions& options() const { return options_; }
  // The distinct head peaks of the last detect() (cells, for display and tests).
  const std::vector<cv::Point>& headPeaks() const { return heads_; }

 private:
  CandidateDetector(const CandidateOptions& o, LikelihoodMap l)
      : options_(o), likelihood_(std::move(l)) {}
  void findHeads(const cv::Mat& height, const cv::Mat& occupancy, double cell);
  bool joinsHead(const cv::Mat& height, cv::Point q, float level, int radius);

  CandidateOptions options_;
  LikelihoodMap likelihood_;
  RegionOps ops_;
  cv::Mat work_l_, peak_max_, cell_label_, pixel_label_, mask_, owner_map_, owner_d2_;
  std::vector<int> order_;
  std::vector<cv::Point> peaks_, heads_;
  std::vector<float> head_height_;
  std::vector<std::array<double, 3>> plateau_;  // Σx, Σy, n of a head's flat top
  std::vector<int> head_owner_;  // candidate index that claimed the head, −1 = free
  std::vector<unsigned> visit_;
  unsigned stamp_ = 0;
  std::vector<int> stack_;
  std::vector<cv::Point> head_cell_;
  struct PixelStats {
    int u0, v0, u1, v1, hu0, hu1, hv0, hv1, hn;
    double hz;
  };
  std::vector<PixelStats> stats_;
  bool headColumns(int i, int width, PixelStats& s) const;
  std::vector<PersonCandidate> spare_;  // candidates no longer in `out`, buffers kept
  std::vector<cv::Point> top_cell_;  // per candidate: the cell of its HR (x = col, y = row)
  std::vector<int> col_count_;       // per candidate × image column: head points
  std::vector<float> col_depth_;     // per candidate × image column: their summed depth (m)
  double cell_size_ = 0.03;
};

}  // namespace heed::core
