#pragma once
// The map side of the candidate stage (core/README.md §4): likelihood map → person candidates
// with sub-cell position, OR, HR and L, each anchored to one distinct head (head_peaks.h).
// Scratch buffers are reused between frames. Not thread-safe: one per pipeline.
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/candidates/candidate_options.h"
#include "core/candidates/head_peaks.h"
#include "core/candidates/person_candidate.h"
#include "core/common/result.h"
#include "core/maps/likelihood_map.h"
#include "core/maps/plan_view_maps.h"

namespace heed::core {

// Where the last detection's candidates lie on the map, for the image side.
struct CandidateRegions {
  cv::Mat cell_label;               // CV_16SC1: the candidate index of each cell, −1 for none
  std::vector<cv::Point> top_cell;  // per candidate: the cell its head is measured around
  double cell = 0.03;               // m, the map's cell size
};

class MapCandidateDetector {
 public:
  static Result<MapCandidateDetector> create(const CandidateOptions& options);

  // Fills maps.likelihood and `out` (base position, OR, HR, L, distance from `camera_xy`;
  // the image-side fields cleared). `out` is resized; its elements (and their colour
  // buffers) are reused.
  void detect(PlanViewMaps& maps, const Eigen::Vector2d& camera_xy,
              std::vector<PersonCandidate>& out);

  const CandidateRegions& regions() const { return regions_; }
  const LikelihoodMap& likelihoodMap() const { return likelihood_; }
  const CandidateOptions& options() const { return options_; }
  const std::vector<cv::Point>& headPeaks() const { return heads_.heads(); }

 private:
  MapCandidateDetector(const CandidateOptions& o, LikelihoodMap l)
      : options_(o), likelihood_(std::move(l)) {}
  // One greedy step's region: its re-centred position and what it holds.
  struct Region {
    cv::Point centre;
    double row = 0, col = 0;  // O-weighted centroid (cells)
    double sum_o = 0;         // O of the last centroid step (0: no occupied cell)
    double occupancy = 0;     // OR
    float height = 0;         // HR
    cv::Point top;            // the cell of HR
  };
  struct Workspace {
    cv::Mat l;                           // L, suppressed cells marked
    cv::Mat owner;                       // CV_16SC1: the head each cell belongs to, −1 none
    cv::Mat owner_d2;                    // squared distance (cells²) to that head
    std::vector<int> order;              // cells with L ≥ θ_min, highest L first
    std::vector<int> head_owner;         // per head: the candidate that claimed it, or a mark
    std::vector<char> drop;              // per head: dropped by dropFailedSplits()
    std::vector<PersonCandidate> spare;  // candidates no longer in `out`, buffers kept
  };
  int greedyPass(PlanViewMaps& maps, const Eigen::Vector2d& camera_xy,
                 std::vector<PersonCandidate>& out);
  bool dropFailedSplits(double cell);
  void paintOwners(double own);
  void orderCells();
  int owner(int y, int x) const { return ws_.owner.at<short>(y, x); }
  bool mine(int y, int x, int anchor) const;
  void suppress(cv::Point centre, int anchor, int r);
  Region grow(cv::Point c, int anchor, int r, const cv::Mat& occ, const cv::Mat& hgt) const;
  void label(cv::Point centre, int anchor, int r, int n);
  void fill(PersonCandidate& cand, const Region& g, double likelihood, const PlanViewGeometry& grid,
            const Eigen::Vector2d& camera_xy) const;

  CandidateOptions options_;
  LikelihoodMap likelihood_;
  HeadPeaks heads_;
  CandidateRegions regions_;
  Workspace ws_;
};

}  // namespace heed::core
