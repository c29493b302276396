#include "core/maps/likelihood_map.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace heed::core {

Status LikelihoodOptions::validate() const {
  if (!std::isfinite(zeta_r) || zeta_r <= 0 || zeta_r > 5)
    return makeError("likelihood: zeta_r (region size) must be in (0, 5] m (got " +
                     std::to_string(zeta_r) + ")");
  if (!std::isfinite(mu_o) || mu_o < 0)
    return makeError("likelihood: mu_o must be finite and >= 0 m² (got " + std::to_string(mu_o) +
                     ")");
  if (!std::isfinite(sigma_o) || sigma_o <= 0)
    return makeError("likelihood: sigma_o must be finite and > 0 m² (got " +
                     std::to_string(sigma_o) + ")");
  if (!std::isfinite(max_height) || max_height <= 0)
    return makeError("likelihood: max_height must be finite and > 0 m (got " +
                     std::to_string(max_height) + ")");
  if (!std::isfinite(mu_h))
    return makeError("likelihood: mu_h must be finite (got " + std::to_string(mu_h) + ")");
  if (!std::isfinite(sigma_h) || sigma_h <= 0)
    return makeError("likelihood: sigma_h must be finite and > 0 m (got " +
                     std::to_string(sigma_h) + ")");
  if (!std::isfinite(min_visible_fraction) || min_visible_fraction <= 0 || min_visible_fraction > 1)
    return makeError("likelihood: min_visible_fraction must be in (0, 1] (got " +
                     std::to_string(min_visible_fraction) + ")");
  return {};
}

Result<LikelihoodMap> LikelihoodMap::create(const LikelihoodOptions& options) {
  if (auto s = options.validate(); !s) return s.error();
  return LikelihoodMap(options);
}

double LikelihoodMap::likelihood(double orv, double hrv) const {
  const double a = (orv - options_.mu_o) / options_.sigma_o;
  const double b = (hrv - options_.mu_h) / options_.sigma_h;
  return std::exp(-0.5 * (a * a + b * b));
}

void LikelihoodMap::correctForVisibility(const PlanViewMaps& maps) {
  // O'(c) = O(c) / f(c), f = visible part of [h_min, H(c)] over its length. H(c) is the top
  // of what stands in c (seen, so above visible_low); the column below visible_low is out of
  // view. f is floored at min_visible_fraction.
  corrected_.create(maps.occupancy.size(), CV_32FC1);
  const float f_min = static_cast<float>(options_.min_visible_fraction);
  const float h_min = static_cast<float>(maps.h_min);
  for (int y = 0; y < maps.occupancy.rows; ++y) {
    const float* o = maps.occupancy.ptr<float>(y);
    const float* h = maps.height.ptr<float>(y);
    const float* v = maps.visible_low.ptr<float>(y);
    float* out = corrected_.ptr<float>(y);
    for (int x = 0; x < maps.occupancy.cols; ++x) {
      float value = o[x];
      if (value > 0 && v[x] > h_min) {
        const float full = h[x] - h_min;
        const float f = full > 0 ? std::max(f_min, std::min(1.0f, (h[x] - v[x]) / full)) : 1.0f;
        value /= f;
      }
      out[x] = value;
    }
  }
  occ_ = corrected_;
}

void LikelihoodMap::capHeight(const PlanViewMaps& maps) {
  // H'(c) = H(c) below max_height, else the band's floor h_min (no height); one pass.
  hgt_.create(maps.height.size(), CV_32FC1);
  const float cap = static_cast<float>(options_.max_height);
  const float floor = static_cast<float>(maps.h_min);
  for (int y = 0; y < hgt_.rows; ++y) {
    const float* in = maps.height.ptr<float>(y);
    float* out = hgt_.ptr<float>(y);
    for (int x = 0; x < hgt_.cols; ++x) out[x] = in[x] >= cap ? floor : in[x];
  }
}

void LikelihoodMap::compute(PlanViewMaps& maps) {
  const int k = windowCells(maps.grid.cell);
  occ_ = maps.occupancy;
  if (options_.visibility_correction && !maps.visible_low.empty() &&
      maps.visible_low.size() == maps.occupancy.size() && maps.visible_low.type() == CV_32FC1)
    correctForVisibility(maps);
  ops_.regionSum(occ_, k, or_);
  capHeight(maps);
  ops_.regionMax(hgt_, k, hr_);
  maps.likelihood.create(maps.occupancy.size(), CV_32FC1);
  const float mu_o = static_cast<float>(options_.mu_o);
  const float mu_h = static_cast<float>(options_.mu_h);
  const float ko = static_cast<float>(0.5 / (options_.sigma_o * options_.sigma_o));
  const float kh = static_cast<float>(0.5 / (options_.sigma_h * options_.sigma_h));
  for (int y = 0; y < or_.rows; ++y) {
    const float* o = or_.ptr<float>(y);
    const float* h = hr_.ptr<float>(y);
    float* l = maps.likelihood.ptr<float>(y);
    for (int x = 0; x < or_.cols; ++x) {
      const float a = o[x] - mu_o, b = h[x] - mu_h;
      l[x] = std::exp(-(a * a * ko + b * b * kh));
    }
  }
}

}  // namespace heed::core
