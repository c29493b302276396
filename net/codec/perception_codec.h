#pragma once
// Codecs for perception results: core::PerceptionResult <-> heed.v1.Perception (candidates,
// tracks, events, interest, timings), core::PlanViewMaps <-> heed.v1.PlanViewMaps (quantised,
// zstd) and face crops <-> heed.v1.FaceCrops (JPEG). Pure functions, thread-safe; decoders
// never throw.
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/pipeline/perception_result.h"

namespace heed::net {

// Perception without maps and faces (they have their own messages).
std::string encodePerception(const core::PerceptionResult& result);
// Fills frame, stamp, candidates, tracks, events, interest, timings; maps and faces empty.
core::Result<core::PerceptionResult> decodePerception(std::string_view bytes);

struct MapCodecOptions {
  int bits = 8;        // 8 or 16 bits per cell; error ≤ (max − min) / (2^bits − 1) / 2
  int zstd_level = 1;  // 0 = no compression, 1..19
  core::Status validate() const;
};

std::string encodePlanViewMaps(const core::PlanViewMaps& maps, double stamp, long frame,
                               const MapCodecOptions& options = {});
// CV_32FC1 maps; a map that was empty stays empty.
core::Result<core::PlanViewMaps> decodePlanViewMaps(std::string_view bytes);

std::string encodeFaceCrops(const std::vector<core::FaceCrop>& faces, double stamp, long frame,
                            int jpeg_quality = 85);
core::Result<std::vector<core::FaceCrop>> decodeFaceCrops(std::string_view bytes);

}  // namespace heed::net
