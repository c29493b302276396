// The telemetry codec: the header every message carries, robot state, events, logs,
// heartbeats, stats and command notices, as a console decodes them off the network.
#include "fuzz_input.h"
#include "net/codec/telemetry_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace net = heed::net;
  const std::size_t which = heed::fuzz::pick(data, size, 7);
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  switch (which) {
    case 0:
      (void)net::peekHeader(bytes);
      break;
    case 1:
      (void)net::decodeRobotState(bytes);
      break;
    case 2:
      (void)net::decodeEvent(bytes);
      break;
    case 3:
      (void)net::decodeLog(bytes);
      break;
    case 4:
      (void)net::decodeHeartbeat(bytes);
      break;
    case 5:
      (void)net::decodeStats(bytes);
      break;
    case 6:
      (void)net::decodeCommandNotice(bytes);
      break;
    default:
      break;
  }
  return 0;
}
