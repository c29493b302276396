#pragma once
// What the console's bridge hands the GUI at most ~30 times a second: the latest value of each
// telemetry stream that changed since the last hand-over (events and notices: all of them),
// already decoded. Plain value; crosses threads by queued signal.
#include <QMetaType>

#include <optional>
#include <vector>

#include "core/pipeline/perception_result.h"
#include "net/codec/sensor_codec.h"
#include "net/telemetry_messages.h"

namespace heed::app::console {

struct ConsoleSnapshot {
  std::optional<core::PerceptionResult> perception;  // without maps (they come apart)
  std::optional<core::PlanViewMaps> maps;
  std::optional<net::CameraImage> image;
  std::optional<std::vector<core::FaceCrop>> faces;
  std::optional<net::RobotState> state;
  std::optional<net::Stats> stats;
  std::vector<net::EventMessage> events;
  std::vector<net::CommandNotice> notices;
  std::vector<net::LogMessage> logs;
  double end_to_end_ms = -1;    // last perception: robot's send → here (clock offset applied)
  std::uint64_t malformed = 0;  // undecodable messages so far
  std::uint32_t robot_protocol = 0;  // 0 until a message arrived
  bool empty() const {
    return !perception && !maps && !image && !faces && !state && !stats && events.empty() &&
           notices.empty() && logs.empty();
  }
};

}  // namespace heed::app::console

Q_DECLARE_METATYPE(heed::app::console::ConsoleSnapshot)
