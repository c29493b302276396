#pragma once
// Parameters of the likelihood map (core/README.md §4). Plain value.
#include "core/common/result.h"

namespace heed::core {

struct LikelihoodOptions {
  double zeta_r = 0.6;  // region side ζ_R (m)
  // μo, σo: occupancy of a person's region (m²). O is the fronto-parallel area each pixel
  // covers, so OR is the visible surface of what stands in the region above h_min = 0.5 m.
  // A person 0.40–0.50 m wide and 1.6–1.85 m tall facing the camera shows about
  // 0.45 m × (1.75 − 0.5) m ≈ 0.56 m², less the narrower head (≈ 0.06 m²): ≈ 0.5 m²;
  // side-on (≈ 0.3 m deep) ≈ 0.35 m²; half hidden behind someone ≈ 0.25 m². μo = 0.5 and
  // σo = 0.25 put all of these within 1σ, while a thin post or a far panel (OR ≲ 0.1 m²)
  // falls beyond 1.6σ. On the five-people Kinect frame the five people have OR 0.35–0.75 m²
  // (L ≥ 0.55) and the best non-person region 0.1 m² (L ≈ 0.26, below θ_min = 0.4).
  // Calibrate both from labelled runs: `heed-eval calibrate candidates-at-distance crowd`
  // fits μo = 0.38, σo = 0.26 on 6,000 simulated frames, on the visibility-corrected OR the
  // likelihood uses (crowds hide each other; best F1 0.946 against 0.932 for 0.5 / 0.25). Those
  // values are not the default because on the real five-people frame they also lift a 0.1 m²
  // fragment 4.8 m away over θ_min (L 0.48): the simulator's people are cleaner than the real
  // world. Pass them with --mu-o/--sigma-o.
  double mu_o = 0.5;
  double sigma_o = 0.25;
  // Visibility: a camera tilted up at a near person (the PTU keeps the head in view at
  // 1 m) sees them only from ~0.9 m up, so their OR is ~0.2 m² against μo = 0.5 and the
  // near person is lost. With visibility_correction each cell's occupancy is divided by the
  // fraction of its column [h_min, H(c)] that the camera can see (PlanViewMaps::visible_low,
  // from the camera pose and field of view): OR then estimates what the whole column would
  // show, the quantity μo describes. The fraction is floored at min_visible_fraction so that
  // a sliver at the bottom of the image is not blown up. Cells the camera sees fully (every
  // cell beyond ~2 m with the default mount) are unchanged.
  bool visibility_correction = true;
  double min_visible_fraction = 0.3;
  // A cell whose highest point reaches max_height is cut off by the height band rather than
  // topped by a person (no one is 2.25 m tall): a wall, or the smear SGBM makes of a far
  // person's disparity over the textureless wall above their head, which carries their depth
  // and so lands in their own cells up to h_max = 2.3 m. Such a cell counts for OR but gives
  // no height to HR (nor to head peaks). At 5 m that smear put HR at 2.3 m in nearly every
  // missed Table I frame (L ≈ 0.15–0.28 for OR 0.2–0.45 m²). ≥ h_max turns it off.
  double max_height = 2.25;  // m
  double mu_h = 1.5;         // m
  double sigma_h = 0.5;      // m
  Status validate() const;
};

}  // namespace heed::core
