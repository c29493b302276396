#include "core/maps/likelihood_map.h"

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
  if (!std::isfinite(mu_h))
    return makeError("likelihood: mu_h must be finite (got " + std::to_string(mu_h) + ")");
  if (!std::isfinite(sigma_h) || sigma_h <= 0)
    return makeError("likelihood: sigma_h must be finite and > 0 m (got " +
                     std::to_string(sigma_h) + ")");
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

void LikelihoodMap::compute(PlanViewMaps& maps) {
  const int k = windowCells(maps.grid.cell);
  ops_.regionSum(maps.occupancy, k, or_);
  ops_.regionMax(maps.height, k, hr_);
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
