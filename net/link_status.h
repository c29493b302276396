#pragma once
// What a console knows about its command link to the robot: up or down, round trip, clock
// offset and counters. A plain value (CommandClient::link() fills it), so views can show it
// without the socket's header.
#include <cstdint>

namespace heed::net {

struct LinkStatus {
  bool up = false;            // heard from the server within liveness × interval
  double rtt_ms = -1;         // last heartbeat round trip, −1 before the first
  double clock_offset_s = 0;  // server clock − client clock (smoothed)
  std::uint64_t heartbeats_sent = 0;
  std::uint64_t heartbeats_answered = 0;
  std::uint64_t server_heartbeats = 0;  // the server's own heartbeats received
  std::uint64_t reconnects = 0;
  std::uint64_t timeouts = 0;       // tries without an answer
  std::uint64_t commands_sent = 0;  // command tries put on the wire (retries included)
};

}  // namespace heed::net
