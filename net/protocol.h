#pragma once
// The heed wire protocol: its version and the telemetry topic names. Constants only.
#include <cstdint>

namespace heed::net {

// Bumped on an incompatible change of net/proto/heed/v1 (heed.v1.ProtocolVersion).
inline constexpr std::uint32_t kProtocolVersion = 1;

// Telemetry topics ([topic][payload] on the PUB socket) and the MCAP channel topics.
namespace topics {
inline constexpr const char* kSensorFrame = "heed/sensor_frame";  // heed.v1.SensorFrame
inline constexpr const char* kPerception = "heed/perception";     // heed.v1.Perception
inline constexpr const char* kMaps = "heed/maps";                 // heed.v1.PlanViewMaps
inline constexpr const char* kFaces = "heed/faces";               // heed.v1.FaceCrops
inline constexpr const char* kImage = "heed/image";               // heed.v1.CameraImage
inline constexpr const char* kRobotState = "heed/robot_state";    // heed.v1.RobotState
inline constexpr const char* kEvent = "heed/event";               // heed.v1.Event
inline constexpr const char* kLog = "heed/log";                   // heed.v1.Log
inline constexpr const char* kHeartbeat = "heed/heartbeat";       // heed.v1.Heartbeat
inline constexpr const char* kStats = "heed/stats";               // heed.v1.Stats
inline constexpr const char* kCommandNotice = "heed/command";     // heed.v1.CommandNotice
}  // namespace topics

}  // namespace heed::net
