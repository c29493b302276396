#pragma once
// One telemetry payload into a ConsoleSnapshot: the latest value per stream replaces the one
// before; events, command notices and logs are appended (at most kKeepEvents of each per
// hand-over, in case the GUI stalls). Shared by the live link and the recording player.
// Pure function of its arguments; no locking (the caller owns the snapshot).
#include <cstddef>
#include <string_view>

#include "app/console/console_snapshot.h"

namespace heed::app::console {

inline constexpr std::size_t kKeepEvents = 200;

// false: the payload does not decode as its topic's message. Topics the console does not
// show (sensor frames, heartbeats, unknown ones) are left alone: true.
bool decodeInto(ConsoleSnapshot& box, std::string_view topic, std::string_view payload);

}  // namespace heed::app::console
