#pragma once
// LikelihoodMap (core/README.md §4): OR = region sum of O, HR = region max of H over ζ_M × ζ_M
// cells, L = exp(−((OR−μo)²/(2σo²) + (HR−μh)²/(2σh²))) ∈ [0, 1]. O(cells) whatever ζ_R. With
// LikelihoodOptions::visibility_correction, O is first divided per cell by the visible fraction of
// its column (see likelihood_options.h); occupancy() is the O actually summed. Cells whose top
// reaches LikelihoodOptions::max_height give no height (height() is the H actually maximised:
// such cells at the band's floor). Keeps its OR/HR
// buffers for the candidate stage. Not thread-safe: one per pipeline.
#include <opencv2/core.hpp>

#include "core/common/result.h"
#include "core/maps/likelihood_options.h"
#include "core/maps/plan_view_maps.h"
#include "core/maps/region_ops.h"

namespace heed::core {

class LikelihoodMap {
 public:
  static Result<LikelihoodMap> create(const LikelihoodOptions& options);

  // Fills maps.likelihood (CV_32FC1) from maps.occupancy and maps.height.
  void compute(PlanViewMaps& maps);
  double likelihood(double occupancy_region, double height_region) const;

  const cv::Mat& regionOccupancy() const { return or_; }  // OR (m²)
  // The per-cell O of the last compute(): maps.occupancy, or its visibility-corrected copy.
  const cv::Mat& occupancy() const { return occ_; }
  // The per-cell H of the last compute(): maps.height with cells at or above max_height set
  // to the band's floor.
  const cv::Mat& height() const { return hgt_; }
  const cv::Mat& regionHeight() const { return hr_; }  // HR (m)
  int windowCells(double cell) const { return RegionOps::windowCells(options_.zeta_r, cell); }
  const LikelihoodOptions& options() const { return options_; }

 private:
  explicit LikelihoodMap(const LikelihoodOptions& o) : options_(o) {}
  LikelihoodOptions options_;
  RegionOps ops_;
  void correctForVisibility(const PlanViewMaps& maps);
  void capHeight(const PlanViewMaps& maps);
  cv::Mat or_, hr_, corrected_, occ_, hgt_;
};

}  // namespace heed::core
