#include "core/candidates/candidate_options.h"

#include <cmath>
#include <string>

namespace heed::core {

Status CandidateOptions::validate() const {
  if (auto s = likelihood.validate(); !s) return makeError("candidates: " + s.message());
  if (!std::isfinite(theta_min) || theta_min < 0 || theta_min > 1)
    return makeError("candidates: theta_min must be in [0, 1] (got " + std::to_string(theta_min) +
                     ")");
  if (max_candidates < 1 || max_candidates > 250)
    return makeError("candidates: max_candidates must be in [1, 250] (got " +
                     std::to_string(max_candidates) + ")");
  for (double v :
       {head_peak_radius, min_head_height, max_head_height, saddle_drop, surface_offset,
        min_head_separation, head_box_width, head_box_height, head_roi_scale, head_band,
        head_width_min, head_width_max, head_reach, head_column_fraction, min_head_occupancy})
    if (!std::isfinite(v) || v < 0)
      return makeError("candidates: head parameters must be finite and >= 0");
  if (head_peak_radius <= 0) return makeError("candidates: head_peak_radius must be > 0 m");
  if (max_head_height <= min_head_height)
    return makeError("candidates: max_head_height must exceed min_head_height");
  if (refine_iterations < 0 || refine_iterations > 20)
    return makeError("candidates: refine_iterations must be in [0, 20]");
  if (head_box_width <= 0 || head_box_height <= 0)
    return makeError("candidates: the head box must have a positive width and height");
  if (head_roi_scale < 1) return makeError("candidates: head_roi_scale must be >= 1");
  if (head_reach <= 0) return makeError("candidates: head_reach must be > 0 m");
  if (head_column_fraction > 1)
    return makeError("candidates: head_column_fraction must be in [0, 1]");
  if (head_width_min > head_width_max)
    return makeError("candidates: head_width_min must not exceed head_width_max");
  if (auto s = color.validate(); !s) return makeError("candidates: " + s.message());
  return {};
}

}  // namespace heed::core
