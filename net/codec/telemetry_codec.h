#pragma once
// Codecs for the net-side telemetry values (net/telemetry_messages.h) and the header every
// telemetry message carries. Pure functions, thread-safe; decoders never throw.
#include <string>
#include <string_view>

#include "core/common/result.h"
#include "net/telemetry_messages.h"

namespace heed::net {

// Reads only the Header (field 1) of any heed.v1 telemetry message, of any protocol version
// (the body decoders refuse another version; the header says which it is).
core::Result<MessageInfo> peekHeader(std::string_view bytes);

std::string encodeRobotState(const RobotState& state);
core::Result<RobotState> decodeRobotState(std::string_view bytes);
std::string encodeEvent(const EventMessage& event);
core::Result<EventMessage> decodeEvent(std::string_view bytes);
std::string encodeLog(const LogMessage& log);
core::Result<LogMessage> decodeLog(std::string_view bytes);
std::string encodeHeartbeat(const Heartbeat& heartbeat, double stamp);
core::Result<Heartbeat> decodeHeartbeat(std::string_view bytes);
std::string encodeStats(const Stats& stats);
core::Result<Stats> decodeStats(std::string_view bytes);
std::string encodeCommandNotice(const CommandNotice& notice);
core::Result<CommandNotice> decodeCommandNotice(std::string_view bytes);

}  // namespace heed::net
