#pragma once
// Telemetry the benchmarks publish as a robot would: a camera-like 640×480 image and a
// perception result with maps, four confirmed people and their interest traces. Deterministic
// for a seed. Plain functions.
#include <opencv2/core.hpp>

#include "core/pipeline/perception_result.h"

namespace heed::app::bench {

cv::Mat syntheticCameraImage(int seed);
// Maps of map_cols × map_rows cells over 6 m (200 × 200 is the robot's default size).
core::PerceptionResult syntheticPerception(long frame, double stamp, int seed, int map_cols = 200,
                                           int map_rows = 200);

}  // namespace heed::app::bench
