#include "robot/agents/agent_message.h"

#include <cstdint>
#include <cstring>

namespace heed::robot {

double AgentMessage::number(const std::string& key, double fallback) const {
  auto it = numbers.find(key);
  return it == numbers.end() ? fallback : it->second;
}

std::string AgentMessage::text(const std::string& key, const std::string& fallback) const {
  auto it = texts.find(key);
  return it == texts.end() ? fallback : it->second;
}

namespace {

constexpr std::uint32_t kMagic = 0x4d414548;  // "HEAM"
constexpr std::uint32_t kMaxCount = 4096;     // fields per map
constexpr std::uint32_t kMaxText = 1u << 20;  // bytes per string

void putU32(std::string& out, std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); }
void putF64(std::string& out, double v) { out.append(reinterpret_cast<const char*>(&v), 8); }
void putStr(std::string& out, const std::string& s) {
  putU32(out, static_cast<std::uint32_t>(s.size()));
  out += s;
}

struct Cursor {
  std::string_view in;
  std::size_t at = 0;
  std::string error;
  bool take(void* dst, std::size_t n, const char* what) {
    if (!error.empty()) return false;
    if (in.size() - at < n) {
      error = std::string("agent message cut off while reading ") + what + " at byte " +
              std::to_string(at);
      return false;
    }
    std::memcpy(dst, in.data() + at, n);
    at += n;
    return true;
  }
  bool u32(std::uint32_t& v, const char* what) { return take(&v, 4, what); }
  bool f64(double& v, const char* what) { return take(&v, 8, what); }
  bool str(std::string& s, const char* what) {
    std::uint32_t n = 0;
    if (!u32(n, what)) return false;
    if (n > kMaxText || n > in.size() - at) {
      error = std::string("agent message: ") + what + " claims " + std::to_string(n) +
              " bytes, more than the message holds";
      return false;
    }
    s.assign(in.data() + at, n);
    at += n;
    return true;
  }
};

}  // namespace

std::string encode(const AgentMessage& m) {
  std::string out;
  putU32(out, kMagic);
  putStr(out, m.type);
  putStr(out, m.sender);
  putF64(out, m.stamp);
  putU32(out, static_cast<std::uint32_t>(m.numbers.size()));
  for (const auto& [k, v] : m.numbers) {
    putStr(out, k);
    putF64(out, v);
  }
  putU32(out, static_cast<std::uint32_t>(m.texts.size()));
  for (const auto& [k, v] : m.texts) {
    putStr(out, k);
    putStr(out, v);
  }
  return out;
}

core::Result<AgentMessage> decodeAgentMessage(std::string_view bytes) {
  Cursor c{bytes, 0, {}};
  AgentMessage m;
  std::uint32_t magic = 0, count = 0;
  if (!c.u32(magic, "the magic number")) return core::makeError(c.error);
  if (magic != kMagic) return core::makeError("not an agent message (wrong magic number)");
  c.str(m.type, "the type");
  c.str(m.sender, "the sender");
  c.f64(m.stamp, "the stamp");
  c.u32(count, "the number count");
  if (c.error.empty() && count > kMaxCount)
    return core::makeError("agent message claims " + std::to_string(count) + " numbers (limit " +
                           std::to_string(kMaxCount) + ")");
  for (std::uint32_t i = 0; c.error.empty() && i < count; ++i) {
    std::string k;
    double v = 0;
    if (c.str(k, "a number's name") && c.f64(v, "a number")) m.numbers[k] = v;
  }
  c.u32(count, "the text count");
  if (c.error.empty() && count > kMaxCount)
    return core::makeError("agent message claims " + std::to_string(count) + " texts (limit " +
                           std::to_string(kMaxCount) + ")");
  for (std::uint32_t i = 0; c.error.empty() && i < count; ++i) {
    std::string k, v;
    if (c.str(k, "a text's name") && c.str(v, "a text")) m.texts[k] = v;
  }
  if (!c.error.empty()) return core::makeError(c.error);
  if (c.at != bytes.size())
    return core::makeError("agent message has " + std::to_string(bytes.size() - c.at) +
                           " bytes after its end");
  if (m.type.empty()) return core::makeError("agent message without a type");
  return m;
}

}  // namespace heed::robot
