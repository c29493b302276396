#pragma once
// Options of the candidate stage (core/README.md §4, §5 head ROI): likelihood map, greedy
// extraction, the head-peak rule that separates people standing closer than ζ_R, and what is
// measured in the image for each candidate. Plain value.
#include "core/color/color_model.h"
#include "core/common/result.h"
#include "core/maps/likelihood_options.h"

namespace heed::core {

struct CandidateOptions {
  LikelihoodOptions likelihood;
  double theta_min = 0.4;   // θ_min: stop when the best remaining L is below
  int max_candidates = 32;  // hard cap per frame (≤ 250)
  // Head peaks: how people closer than ζ_R are told apart (rule in head_peaks.cpp).
  bool separate_heads = true;
  double head_peak_radius = 0.15;     // m
  double min_head_height = 1.1;       // m, lower maxima are not heads
  double max_head_height = 2.25;      // m, keep below PlanViewOptions::h_max (cut-off tops)
  double saddle_drop = 0.15;          // m, a second head stands this much above the saddle
  double min_head_separation = 0.25;  // m, two heads are never closer (head width ~0.2 m)
  // A lower head whose region failed θ_min beside a higher head whose region failed too is
  // no head (a near shoulder or arm): dropped, and the pass rerun (map_candidate_detector.cpp).
  bool rejoin_failed_splits = true;
  // A head is solid (rule in head_peaks.cpp): the cells within head_peak_radius
  // of a maximum that reach within saddle_drop of it hold at least this much O.
  double min_head_occupancy = 0.008;  // m²
  int refine_iterations = 3;          // O-weighted centroid re-centring steps
  // The O-weighted centroid lies on the visible surface. O weighs each point by the
  // fronto-parallel area it covers, so for a body of radius ρ seen from afar that centroid
  // lies ∫ρcos²φ dφ / ∫cos φ dφ = (π/4)·ρ in front of the body's axis; a torso of half-depth
  // ρ ≈ 0.15 m gives 0.12 m. The candidate is moved that far away from the camera along
  // the floor ray, so that its position is the person's centre (what tracking and ground
  // truth use). 0 reports the centroid itself.
  double surface_offset = 0.12;  // m
  // Head ROI (core/README.md §5): a box head_box_width × head_box_height whose top is at HR.
  double head_box_width = 0.25;   // m
  double head_box_height = 0.30;  // m
  double head_roi_scale = 1.3;
  double head_band = 0.20;  // m, top slice of the candidate's points measured as head
  // The head is measured where it is: only points of the top slice within head_reach (on
  // the floor) of the cell of the candidate's height maximum, and only the dense run of
  // image columns they fill — columns holding at least head_column_fraction of the fullest
  // column's points. Stray stereo points elsewhere in the region (a textureless wall
  // matched too near, flying pixels at depth edges) would otherwise widen a 0.15 m head to
  // 0.4–0.8 m and fail the head-size check below.
  double head_reach = 0.20;  // m
  double head_column_fraction = 0.25;
  // A run narrower than head_width_min is measured again over every column holding a head
  // point (a sparse head: black hair gives stereo few points; candidate_describer.cpp).
  bool sparse_head_fallback = true;
  double head_width_min = 0.10;  // m
  double head_width_max = 0.35;  // m
  ColorModelOptions color;
  Status validate() const;
};

}  // namespace heed::core
