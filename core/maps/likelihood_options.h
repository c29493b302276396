#pragma once
// Parameters of the likelihood map (SPEC §4). Plain value.
#include "core/common/result.h"

namespace heed::core {

struct LikelihoodOptions {
  double zeta_r = 0.6;  // region side ζ_R (m)
  // μo, σo: occupancy of a person's region (m²). O is the fronto-parallel area each pixel
  // covers, so OR is the visible surface of what stands in the region between h_min and
  // the top: a person 0.40–0.50 m wide and 1.6–1.85 m tall shows (1.6−0.5 … 1.85−0.5) m ×
  // 0.40–0.50 m, with a narrower head and arms at the sides: 0.45–0.65 m² facing the camera,
  // 0.35–0.45 m² side-on, less when partly hidden. μo = 0.45 and σo = 0.25 keep a whole
  // and a half-hidden person within one σ; calibrate both from labelled runs.
  double mu_o = 0.45;
  double sigma_o = 0.25;
  double mu_h = 1.5;    // m
  double sigma_h = 0.5; // m
  Status validate() const;
};

}  // namespace heed::core
