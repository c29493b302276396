#pragma once
// The fuzzy paper's candidate source (its §III–IV, core/README.md §4b): after registering the
// background height map (BackgroundHeightMap, in odom), each frame's points standing above
// it make a foreground occupancy map O on the plan-view grid; O is closed morphologically
// and its connected objects whose area (Σ O, m² of visible surface) reaches θ_min and whose
// top can hold a head become candidates — one per object, at its O-weighted centroid moved
// by the surface offset, with OR = its area, HR = its top, L = 1. The image side
// (CandidateDescriber) then works on the foreground pixels only. While registering, no
// candidates. Not thread-safe: one per pipeline.
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/candidates/background_height_map.h"
#include "core/candidates/background_options.h"
#include "core/candidates/candidate_options.h"
#include "core/candidates/head_peaks.h"
#include "core/candidates/map_candidate_detector.h"
#include "core/candidates/person_candidate.h"
#include "core/common/result.h"
#include "core/maps/plan_view_maps.h"

namespace heed::core {

// What one frame gives the background source besides the plan-view maps.
struct BackgroundFrame {
  DepthImage depth;
  const PinholeIntrinsics& intrinsics;
  const Eigen::Isometry3d& camera_to_base;
  const Pose2D& pose;            // robot in odom
  const cv::Mat& pixel_cells;    // PlanViewBuilder::pixelCells()
  const cv::Mat& pixel_heights;  // PlanViewBuilder::pixelHeights()
};

class BackgroundCandidateDetector {
 public:
  static Result<BackgroundCandidateDetector> create(const BackgroundOptions& background,
                                                    const CandidateOptions& candidates);

  // Registers the frame (no candidates) until registration_frames have been, then finds
  // objects. Fills maps.likelihood with 1 on the cells of the objects kept, 0 elsewhere.
  void detect(const BackgroundFrame& f, PlanViewMaps& maps, const Eigen::Vector2d& camera_xy,
              std::vector<PersonCandidate>& out);
  // Starts a new registration at the next frame (the room changed, the robot moved far).
  void reregister() { background_.clear(); }
  bool registering() const { return !background_.ready(); }
  int registeredFrames() const { return background_.frames(); }

  const CandidateRegions& regions() const { return regions_; }
  // The last frame's pixel cells with background pixels −1 (for the describer).
  const cv::Mat& foregroundCells() const { return fg_cells_; }
  // The last frame's foreground occupancy O (m², plan-view grid) before the closing.
  const cv::Mat& foregroundOccupancy() const { return occ_; }
  const BackgroundHeightMap& background() const { return background_; }
  const BackgroundOptions& options() const { return background_.options(); }

 private:
  BackgroundCandidateDetector(BackgroundHeightMap b, const CandidateOptions& c)
      : background_(std::move(b)), candidates_(c) {}
  // Per connected object: its area, top, O-weighted centre and the cell of its top.
  struct Object {
    double area = 0, height = 0, row = 0, col = 0;
    cv::Point top;  // the cell of its top, or of its highest solid head peak
    bool head = false;
  };
  void accumulate(const BackgroundFrame& f, const PlanViewGeometry& grid);
  void measureObjects(int count);
  void placeHeads();
  void keepObjects(PlanViewMaps& maps, const Eigen::Vector2d& camera_xy,
                   std::vector<PersonCandidate>& out);

  BackgroundHeightMap background_;
  CandidateOptions candidates_;
  CandidateRegions regions_;
  HeadPeaks heads_;
  cv::Mat fg_cells_, occ_, hgt_, mask_, closed_, labels_, kernel_;
  std::vector<Object> objects_;
  std::vector<int> kept_;           // object index per candidate
  std::vector<short> label_index_;  // candidate index per object, −1 dropped
  std::vector<PersonCandidate> spare_;
};

}  // namespace heed::core
