#pragma once
// MCAP record encoding helpers (private to net/): little-endian writers into a byte string
// and a bounds-checked reader that never reads past its view.
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <string_view>

namespace heed::net::detail::mcap {

inline constexpr char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

// Record opcodes (the spec's table); records of other opcodes are skipped by readers.
enum class OpCode : std::uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  AttachmentIndex = 0x0A,
  Statistics = 0x0B,
  Metadata = 0x0C,
  MetadataIndex = 0x0D,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
};

inline void put8(std::string& s, std::uint8_t v) { s.push_back(static_cast<char>(v)); }
inline void put16(std::string& s, std::uint16_t v) {
  s.append(reinterpret_cast<const char*>(&v), 2);
}
inline void put32(std::string& s, std::uint32_t v) {
  s.append(reinterpret_cast<const char*>(&v), 4);
}
inline void put64(std::string& s, std::uint64_t v) {
  s.append(reinterpret_cast<const char*>(&v), 8);
}
inline void putStr(std::string& s, std::string_view v) {
  put32(s, static_cast<std::uint32_t>(v.size()));
  s.append(v);
}
inline void putMap(std::string& s, const std::map<std::string, std::string>& m) {
  std::string body;
  for (const auto& [k, v] : m) {
    putStr(body, k);
    putStr(body, v);
  }
  putStr(s, body);
}
// Starts a record: opcode + placeholder length; returns the position to patch.
inline std::size_t beginRecord(std::string& s, OpCode op) {
  put8(s, static_cast<std::uint8_t>(op));
  const std::size_t at = s.size();
  put64(s, 0);
  return at;
}
inline void endRecord(std::string& s, std::size_t at) {
  const std::uint64_t len = s.size() - at - 8;
  std::memcpy(s.data() + at, &len, 8);
}

// Bounds-checked little-endian reader; any failure sets ok = false and yields zeros.
struct Cursor {
  std::string_view d;
  std::size_t pos = 0;
  bool ok = true;
  bool need(std::size_t n) {
    if (!ok || pos > d.size() || d.size() - pos < n) {
      ok = false;
      return false;
    }
    return true;
  }
  template <typename T>
  T get() {
    T v{};
    if (need(sizeof(T))) {
      std::memcpy(&v, d.data() + pos, sizeof(T));
      pos += sizeof(T);
    }
    return v;
  }
  std::uint8_t u8() { return get<std::uint8_t>(); }
  std::uint16_t u16() { return get<std::uint16_t>(); }
  std::uint32_t u32() { return get<std::uint32_t>(); }
  std::uint64_t u64() { return get<std::uint64_t>(); }
  std::string_view bytes(std::uint64_t n) {
    if (n > d.size()) ok = false;
    if (!need(static_cast<std::size_t>(std::min<std::uint64_t>(n, d.size())))) return {};
    auto v = d.substr(pos, static_cast<std::size_t>(n));
    pos += static_cast<std::size_t>(n);
    return v;
  }
  std::string_view str() { return bytes(u32()); }
  std::string_view rest() {
    auto v = d.substr(std::min(pos, d.size()));
    pos = d.size();
    return v;
  }
  std::size_t left() const { return d.size() - pos; }
};

}  // namespace heed::net::detail::mcap
