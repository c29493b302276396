#pragma once
// CandidateDetector (core/README.md §4–5): the candidate stage as the pipeline runs it — the
// map side (MapCandidateDetector: likelihood map → candidates with position, OR, HR, L, one
// per distinct head) and then the image side (CandidateDescriber: bbox, colour model, head
// ROI and head width) on the regions the map side found. Not thread-safe: one per pipeline.
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/candidates/candidate_describer.h"
#include "core/candidates/candidate_options.h"
#include "core/candidates/map_candidate_detector.h"
#include "core/candidates/person_candidate.h"
#include "core/common/result.h"
#include "core/geometry/camera_model.h"

namespace heed::core {

class CandidateDetector {
 public:
  static Result<CandidateDetector> create(const CandidateOptions& options);

  // Fills maps.likelihood and `out` (base position, OR, HR, L, distance from `camera_xy`).
  // `out` is resized; its elements (and their colour buffers) are reused.
  void detect(PlanViewMaps& maps, const Eigen::Vector2d& camera_xy,
              std::vector<PersonCandidate>& out) {
    map_.detect(maps, camera_xy, out);
  }
  // Image side of the candidates found by the last detect() (CandidateDescriber::describe).
  void describe(const cv::Mat& bgr, const cv::Mat& depth, double depth_scale,
                const cv::Mat& pixel_cells, const cv::Mat& pixel_heights,
                const PinholeIntrinsics& intrinsics, const Eigen::Isometry3d& camera_to_base,
                std::vector<PersonCandidate>& candidates) {
    image_.describe(map_.regions(), bgr, depth, depth_scale, pixel_cells, pixel_heights, intrinsics,
                    camera_to_base, candidates);
  }
  // The same for candidates another source found (`regions`, `pixel_cells` of its pixels).
  void describe(const CandidateRegions& regions, const cv::Mat& bgr, const cv::Mat& depth,
                double depth_scale, const cv::Mat& pixel_cells, const cv::Mat& pixel_heights,
                const PinholeIntrinsics& intrinsics, const Eigen::Isometry3d& camera_to_base,
                std::vector<PersonCandidate>& candidates) {
    image_.describe(regions, bgr, depth, depth_scale, pixel_cells, pixel_heights, intrinsics,
                    camera_to_base, candidates);
  }
  cv::Rect headRoi(const Eigen::Vector2d& base, double top, const PinholeIntrinsics& k,
                   const Eigen::Isometry3d& camera_to_base) const {
    return image_.headRoi(base, top, k, camera_to_base);
  }

  const LikelihoodMap& likelihoodMap() const { return map_.likelihoodMap(); }
  const CandidateOptions& options() const { return map_.options(); }
  // The distinct head peaks of the last detect() (cells, for display and tests).
  const std::vector<cv::Point>& headPeaks() const { return map_.headPeaks(); }

 private:
  explicit CandidateDetector(MapCandidateDetector m) : map_(std::move(m)), image_(map_.options()) {}
  MapCandidateDetector map_;
  CandidateDescriber image_;
};

}  // namespace heed::core
