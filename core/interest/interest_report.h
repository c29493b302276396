#pragma once
// Interest of one tracked person (core/README.md §9): the fuzzy inputs, the crisp interest, and the
// reasoning behind it. Plain value attached to each frame's PerceptionResult.
#include <cstdint>

#include "core/fuzzy/fuzzy_trace.h"

namespace heed::core {

struct InterestReport {
  int track_id = 0;
  double distance = 0;   // m, base_link
  double angle_deg = 0;  // deg, + = left
  double attention = 0;  // input used (see InterestEstimator for the no-evidence rule)
  bool attention_known = false;
  double approach = 0;               // m/s toward the robot (an input only if the rule base has it)
  double interest = 0;               // crisp ∈ [0, 1]
  std::uint64_t system_version = 0;  // FuzzySystem::version() of the rule base used
  fuzzy::FuzzyTrace trace;
};

}  // namespace heed::core
