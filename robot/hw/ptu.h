#pragma once
// Ptu (core/README.md §10): the pan-tilt unit carrying the camera. Absolute position commands,
// speed limited motion, limits from core::PtuLimits (pan ±139°, tilt −47°…+31°). Implementations
// are thread-safe.
#include <string>

#include "core/common/result.h"
#include "core/geometry/frames.h"

namespace heed::robot {

struct PtuSpeed {
  double pan = 2.0;   // rad/s, maximum pan speed
  double tilt = 1.5;  // rad/s, maximum tilt speed
};

struct PtuState {
  double stamp = 0;        // s
  core::PtuAngles angles;  // where the unit is now
  core::PtuAngles target;  // where it is going
  bool moving = false;
};

class Ptu {
 public:
  virtual ~Ptu() = default;
  // Go to an absolute position. A target outside limits() is refused with the reason (the
  // unit keeps its previous target); an absent unit returns an error.
  virtual core::Status setTarget(const core::PtuAngles& target) = 0;
  // Lower the speed used for the following motion (clamped to maxSpeed()).
  virtual core::Status setSpeed(const PtuSpeed& speed) = 0;
  virtual core::Result<PtuState> state() const = 0;
  virtual core::PtuLimits limits() const = 0;
  virtual PtuSpeed maxSpeed() const = 0;
  virtual std::string name() const = 0;
};

}  // namespace heed::robot
