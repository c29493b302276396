#include "core/tracking/track.h"

#include <algorithm>
#include <cmath>

namespace heed::core {

const char* toString(TrackState s) {
  switch (s) {
    case TrackState::Tentative:
      return "tentative";
    case TrackState::Confirmed:
      return "confirmed";
    case TrackState::Lost:
      return "lost";
  }
  return "unknown";
}

const char* toString(TrackEventType t) {
  switch (t) {
    case TrackEventType::PersonDetected:
      return "PersonDetected";
    case TrackEventType::PersonTracked:
      return "PersonTracked";
    case TrackEventType::PersonLost:
      return "PersonLost";
  }
  return "unknown";
}

double Track::sigma() const {
  // Largest eigenvalue of the 2×2 position covariance (closed form).
  const double a = P(0, 0), b = 0.5 * (P(0, 1) + P(1, 0)), d = P(1, 1);
  const double mean = 0.5 * (a + d);
  const double diff = 0.5 * (a - d);
  const double lmax = mean + std::sqrt(diff * diff + b * b);
  return std::sqrt(std::max(0.0, lmax));
}

}  // namespace heed::core
