#pragma once
// What every harness of tests/fuzz shares: the libFuzzer entry point's signature and the input
// as text. A harness calls one parser exactly as heed does on outside data and ignores the
// Result: failing politely is the expected outcome; a crash, a sanitizer report or a hang is
// the bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace heed::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// The first byte picks one of `n` decoders of a codec; the rest is the message.
inline std::size_t pick(const std::uint8_t*& data, std::size_t& size, std::size_t n) {
  if (size == 0) return n;  // nothing to decode
  const std::size_t which = data[0] % n;
  ++data;
  --size;
  return which;
}

}  // namespace heed::fuzz
