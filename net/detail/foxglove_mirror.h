#pragma once
// heed values written a second time in Foxglove's schemas (foxglove.Grid, CompressedImage,
// SceneUpdate, FrameTransform, Log) so that Foxglove's panels show a recording with no
// plugin (private to net/). Frames: "odom" → "base_link" → "heed_map" (yaw = PTU pan).
#include <string>

#include "core/geometry/frames.h"
#include "core/pipeline/perception_result.h"
#include "net/telemetry_messages.h"

namespace heed::net::detail {

inline constexpr const char* kMapFrame = "heed_map";

// float32 fields likelihood, occupancy, height per cell; empty string if no maps.
std::string foxgloveGrid(const core::PlanViewMaps& maps, double stamp);
// One entity per track: a cylinder (colour by state) and a text label, in "odom".
std::string foxgloveScene(const core::PerceptionResult& result);
std::string foxgloveTransform(double stamp, const char* parent, const char* child, double x,
                              double y, double z, double yaw);
std::string foxgloveImage(const std::string& jpeg, double stamp, const char* frame_id);
std::string foxgloveLog(const LogMessage& log);

}  // namespace heed::net::detail
