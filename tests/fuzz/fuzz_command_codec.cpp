// The command codec: commands (what a console sends the robot) and replies (what the robot
// answers).
#include "fuzz_input.h"
#include "net/codec/command_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::size_t which = heed::fuzz::pick(data, size, 2);
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (which == 0) {
    if (auto c = heed::net::decodeCommand(bytes)) (void)heed::net::encodeCommand(*c);
  } else if (which == 1) {
    if (auto r = heed::net::decodeReply(bytes)) (void)heed::net::encodeReply(*r);
  }
  return 0;
}
