#include "net/mcap/mcap_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <set>

#include "net/detail/crc32.h"
#include "net/detail/mcap_format.h"
#include "net/detail/zstd_util.h"

namespace heed::net {

namespace m = detail::mcap;

namespace {
constexpr std::uint64_t kMaxChunk = 1ull << 31;  // refuse chunks claiming more than 2 GiB
constexpr std::size_t kMaxWarnings = 1000;

std::string at(std::uint64_t off) { return "offset " + std::to_string(off); }

// A record's kind for messages: "chunk record", "record (opcode 42)".
std::string recordName(std::uint8_t op) {
  static const char* const kNames[] = {"",           "header",          "footer",
                                       "schema",     "channel",         "message",
                                       "chunk",      "message index",   "chunk index",
                                       "attachment", "attachment index", "statistics",
                                       "metadata",   "metadata index",  "summary offset",
                                       "data end"};
  if (op > 0 && op < std::size(kNames)) return std::string(kNames[op]) + " record";
  return "record (opcode " + std::to_string(op) + ")";
}
}  // namespace

struct McapReader::Impl {
  struct Chunk {
    std::uint64_t offset = 0, length = 0, start = 0, end = 0;
    std::uint64_t index_length = 0;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
    bool bad = false;
  };
  struct Loc {
    std::uint64_t time;
    std::uint32_t chunk;
    std::uint32_t offset;  // within the uncompressed records (chunks ≤ 2 GiB)
    std::uint16_t channel;
  };

  int fd = -1;
  std::string memory;  // the file's bytes, when opened from memory (fd < 0)
  std::uint64_t size = 0;
  std::string library;
  bool summary = false;
  std::vector<McapChannelInfo> channel_list;
  std::map<std::uint16_t, std::size_t> channel_at;  // id → index in channel_list
  struct Schema { std::string name, encoding, data; };
  std::map<std::uint16_t, Schema> schemas;
  std::vector<Chunk> chunks;
  std::vector<Loc> scanned;  // every message location, when the file was scanned
  std::uint64_t t0 = 0, t1 = 0, count = 0;
  std::vector<std::string> warnings;
  std::map<std::string, std::map<std::string, std::string>> metadata;
  std::vector<Loc> locs;
  std::size_t cursor = 0;
  long cached = -1;
  std::string cache, raw;

  ~Impl() { if (fd >= 0) ::close(fd); }

  void warn(std::string w) {
    if (warnings.size() < kMaxWarnings) warnings.push_back(std::move(w));
  }

  bool readAt(std::uint64_t off, std::uint64_t n, std::string& out) {
    if (off > size || n > size - off) return false;
    if (fd < 0) {
      out.assign(memory, static_cast<std::size_t>(off), static_cast<std::size_t>(n));
      return true;
    }
    out.resize(static_cast<std::size_t>(n));
    std::size_t done = 0;
    while (done < n) {
      const ssize_t r = ::pread(fd, out.data() + done, n - done, static_cast<off_t>(off + done));
      if (r <= 0) { if (r < 0 && errno == EINTR) continue; return false; }
      done += static_cast<std::size_t>(r);
    }
    return true;
  }

  void addSchema(m::Cursor& c) {
    const auto id = c.u16();
    Schema s{std::string(c.str()), std::string(c.str()), std::string(c.str())};
    if (c.ok && id != 0 && !schemas.count(id)) schemas[id] = std::move(s);
  }
  void addChannel(m::Cursor& c) {
    McapChannelInfo ch;
    ch.id = c.u16();
    ch.schema_id = c.u16();
    ch.topic = c.str();
    ch.message_encoding = c.str();
    m::Cursor mc{c.str()};
    while (mc.ok && mc.left() > 0) {
      std::string k(mc.str()), v(mc.str());
      if (mc.ok) ch.metadata[k] = v;
    }
    if (!c.ok || channel_at.count(ch.id)) return;
    channel_at[ch.id] = channel_list.size();
    channel_list.push_back(std::move(ch));
  }
  void addMetadata(m::Cursor& c) {
    const std::string name(c.str());
    m::Cursor mc{c.str()};
    std::map<std::string, std::string> values;
    while (mc.ok && mc.left() > 0) {
      std::string k(mc.str()), v(mc.str());
      if (mc.ok) values[k] = v;
    }
    if (c.ok) metadata[name] = std::move(values);
  }
  void resolveSchemas() {
    for (auto& ch : channel_list) {
      auto it = schemas.find(ch.schema_id);
      if (it == schemas.end()) continue;
      ch.schema_name = it->second.name;
      ch.schema_encoding = it->second.encoding;
      ch.schema_data = it->second.data;
    }
  }

  // Decompresses chunk i into `out` and checks its CRC. Marks it bad on failure.
  bool loadChunk(std::size_t i, std::string& out) {
    Chunk& ck = chunks[i];
    if (ck.bad) return false;
    auto fail = [&](const std::string& why) {
      warn("chunk at " + at(ck.offset) + ": " + why + "; its messages are skipped");
      ck.bad = true;
      return false;
    };
    if (ck.length > kMaxChunk + 1024) return fail("claims an implausible length");
    if (!readAt(ck.offset, ck.length, raw)) return fail("truncated (the file ends inside it)");
    m::Cursor c{raw};
    const auto op = c.u8();
    const auto len = c.u64();
    if (op != m::kChunk || len != ck.length - 9) return fail("is not a chunk record");
    c.u64();
    c.u64();
    const auto usize = c.u64();
    const auto crc = c.u32();
    const std::string comp(c.str());
    const auto rlen = c.u64();
    const auto records = c.bytes(rlen);
    if (!c.ok) return fail("has a truncated header");
    if (usize > kMaxChunk) return fail("claims " + std::to_string(usize) + " uncompressed bytes");
    if (comp == "zstd") {
      if (auto st = detail::zstdDecompressExact(records, static_cast<std::size_t>(usize), out); !st)
        return fail("does not decompress (" + st.message() + ")");
    } else if (comp.empty()) {
      if (records.size() != usize) return fail("size differs from its uncompressed size");
      out.assign(records);
    } else {
      return fail("uses unsupported compression '" + comp + "'");
    }
    if (crc != 0 && detail::crc32(0, out.data(), out.size()) != crc) return fail("CRC mismatch");
    return true;
  }

  // Records inside a decompressed chunk: schemas, channels and message locations.
  void parseChunkRecords(std::size_t i, const std::string& rec, std::vector<Loc>* out) {
    m::Cursor c{rec};
    while (c.left() > 0) {
      const std::size_t start = c.pos;
      const auto op = c.u8();
      const auto len = c.u64();
      m::Cursor body{c.bytes(len)};
      if (!c.ok) {
        warn("chunk at " + at(chunks[i].offset) + ": record at " + std::to_string(start) +
             " of its data is truncated; rest of the chunk skipped");
        return;
      }
      if (op == m::kSchema) addSchema(body);
      else if (op == m::kChannel) addChannel(body);
      else if (op == m::kMessage && out) {
        const auto ch = body.u16();
        body.u32();
        const auto t = body.u64();
        if (body.ok) out->push_back({t, static_cast<std::uint32_t>(i),
                                     static_cast<std::uint32_t>(start), ch});
      }
    }
  }

  bool readSummary() {
    constexpr std::uint64_t kFooterRecord = 1 + 8 + 8 + 8 + 4;
    if (size < 8 + 9 + kFooterRecord + 8) return false;
    std::string tail;
    if (!readAt(size - 8 - kFooterRecord, kFooterRecord + 8, tail)) return false;
    if (std::memcmp(tail.data() + kFooterRecord, m::kMagic, 8) != 0) return false;
    m::Cursor f{tail};
    if (f.u8() != m::kFooter || f.u64() != 20) return false;
    const auto summary_start = f.u64();
    f.u64();
    const auto crc = f.u32();
    const std::uint64_t footer_at = size - 8 - kFooterRecord;
    if (summary_start == 0) return false;
    if (summary_start < 8 || summary_start > footer_at) {
      warn("footer at " + at(footer_at) + ": summary offset out of range; file scanned instead");
      return false;
    }
    std::string s;
    if (!readAt(summary_start, footer_at - summary_start + 1 + 8 + 16, s)) return false;
    if (crc != 0 && detail::crc32(0, s.data(), s.size()) != crc) {
      warn("summary at " + at(summary_start) + ": CRC mismatch; file scanned instead");
      return false;
    }
    m::Cursor c{std::string_view(s).substr(0, static_cast<std::size_t>(footer_at - summary_start))};
    std::map<std::uint16_t, std::uint64_t> counts;
    bool stats = false;
    while (c.left() > 0) {
      const auto op = c.u8();
      const auto len = c.u64();
      m::Cursor b{c.bytes(len)};
      if (!c.ok) { warn("summary at " + at(summary_start) + ": truncated record"); return false; }
      if (op == m::kSchema) addSchema(b);
      else if (op == m::kChannel) addChannel(b);
      else if (op == m::kChunkIndex) {
        Chunk ck;
        ck.start = b.u64();
        ck.end = b.u64();
        ck.offset = b.u64();
        ck.length = b.u64();
        m::Cursor io{b.str()};
        while (io.ok && io.left() > 0) {
          const auto ch = io.u16();
          const auto off = io.u64();
          if (io.ok) ck.index_offsets[ch] = off;
        }
        ck.index_length = b.u64();
        if (b.ok) chunks.push_back(std::move(ck));
      } else if (op == m::kMetadataIndex) {
        const auto off = b.u64();
        const auto len = b.u64();
        std::string rec;
        if (b.ok && len >= 9 && len < (64u << 20) && readAt(off, len, rec)) {
          m::Cursor r{rec};
          if (r.u8() == m::kMetadata && r.u64() == len - 9) {
            m::Cursor body{r.rest()};
            addMetadata(body);
          } else {
            warn("metadata at " + at(off) + ": not a metadata record; skipped");
          }
        }
      } else if (op == m::kStatistics) {
        count = b.u64();
        b.u16(); b.u32(); b.u32(); b.u32(); b.u32();
        t0 = b.u64();
        t1 = b.u64();
        m::Cursor mc{b.str()};
        while (mc.ok && mc.left() > 0) {
          const auto ch = mc.u16();
          const auto n = mc.u64();
          if (mc.ok) counts[ch] = n;
        }
        stats = b.ok;
      }
    }
    std::sort(chunks.begin(), chunks.end(),
              [](const Chunk& a, const Chunk& b) { return a.offset < b.offset; });
    for (auto& ch : channel_list) ch.message_count = counts.count(ch.id) ? counts[ch.id] : 0;
    if (!stats && !chunks.empty()) {
      t0 = chunks.front().start;
      t1 = 0;
      for (const auto& ck : chunks) { t0 = std::min(t0, ck.start); t1 = std::max(t1, ck.end); }
    }
    return true;
  }

  void scan() {
    std::uint64_t pos = 8;
    std::string rec;
    std::size_t good = 0;
    while (pos < size) {
      std::string head;
      if (!readAt(pos, 9, head)) {
        warn("record at " + at(pos) + " is truncated (the file ends inside its header)");
        break;
      }
      m::Cursor h{head};
      const auto op = h.u8();
      const auto len = h.u64();
      if (len > size - pos - 9) {
        warn(recordName(op) + " at " + at(pos) + " claims " + std::to_string(len) +
             " bytes, the file has " + std::to_string(size - pos - 9) +
             " left (truncated or damaged): skipped; reading stops at the last complete chunk");
        break;
      }
      if (op == m::kDataEnd || op == m::kFooter) break;
      if (op == m::kChunk) {
        Chunk ck;
        ck.offset = pos;
        ck.length = 9 + len;
        chunks.push_back(ck);
        const std::size_t i = chunks.size() - 1;
        if (loadChunk(i, rec)) {
          const std::size_t before = scanned.size();
          parseChunkRecords(i, rec, &scanned);
          if (scanned.size() > before) ++good;
        }
      } else if (op == m::kSchema || op == m::kChannel || op == m::kMetadata) {
        if (len < kMaxChunk && readAt(pos + 9, len, rec)) {
          m::Cursor b{rec};
          if (op == m::kSchema) addSchema(b);
          else if (op == m::kChannel) addChannel(b);
          else addMetadata(b);
        }
      } else if (op == m::kHeader || op == m::kMessageIndex || op == m::kAttachment) {
        // not needed to read messages
      } else if (op == m::kMessage) {
        warn("message at " + at(pos) + " outside a chunk: not supported, skipped");
      } else if (op == 0) {
        warn("invalid record (opcode 0) at " + at(pos) + "; reading stops");
        break;
      }
      pos += 9 + len;
    }
    warn("no summary (the file was not closed, e.g. cut off while recording): scanned " +
         std::to_string(chunks.size()) + " chunks, " + std::to_string(good) +
         " readable, up to " + at(pos));
    std::stable_sort(scanned.begin(), scanned.end(),
                     [](const Loc& a, const Loc& b) { return a.time < b.time; });
    count = scanned.size();
    t0 = scanned.empty() ? 0 : scanned.front().time;
    t1 = scanned.empty() ? 0 : scanned.back().time;
    for (const auto& l : scanned)
      if (auto it = channel_at.find(l.channel); it != channel_at.end())
        ++channel_list[it->second].message_count;
  }

  void select(const McapReadOptions& o) {
    std::set<std::uint16_t> want;
    for (const auto& ch : channel_list)
      if (o.topics.empty() ||
          std::find(o.topics.begin(), o.topics.end(), ch.topic) != o.topics.end())
        want.insert(ch.id);
    locs.clear();
    cursor = 0;
    auto keep = [&](const Loc& l) {
      return want.count(l.channel) && l.time >= o.start_time && l.time <= o.end_time;
    };
    if (!summary) {
      for (const auto& l : scanned)
        if (keep(l)) locs.push_back(l);
      return;
    }
    std::string buf, rec;
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      const Chunk& ck = chunks[i];
      if (ck.end < o.start_time || ck.start > o.end_time || ck.bad) continue;
      bool any = false;
      for (const auto& [ch, off] : ck.index_offsets) any = any || want.count(ch);
      if (!any && !ck.index_offsets.empty()) continue;
      const std::uint64_t first = ck.offset + ck.length;
      if (ck.index_offsets.empty() || !readAt(first, ck.index_length, buf)) {
        // No usable message index: find the messages by reading the chunk itself.
        std::vector<Loc> found;
        if (loadChunk(i, rec)) parseChunkRecords(i, rec, &found);
        for (const auto& l : found)
          if (keep(l)) locs.push_back(l);
        continue;
      }
      m::Cursor c{buf};
      while (c.left() > 0) {
        const auto op = c.u8();
        const auto len = c.u64();
        m::Cursor b{c.bytes(len)};
        if (!c.ok) {
          warn("message index after chunk at " + at(ck.offset) + " is truncated");
          break;
        }
        if (op != m::kMessageIndex) continue;
        const auto ch = b.u16();
        m::Cursor e{b.str()};
        while (e.ok && e.left() >= 16) {
          const auto t = e.u64();
          const auto off = e.u64();
          Loc l{t, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(off), ch};
          if (e.ok && off < kMaxChunk && keep(l)) locs.push_back(l);
        }
      }
    }
    std::stable_sort(locs.begin(), locs.end(), [](const Loc& a, const Loc& b) {
      return a.time != b.time ? a.time < b.time
                              : (a.chunk != b.chunk ? a.chunk < b.chunk : a.offset < b.offset);
    });
  }

  std::optional<McapMessage> next() {
    while (cursor < locs.size()) {
      const Loc l = locs[cursor++];
      if (chunks[l.chunk].bad) continue;
      if (cached != static_cast<long>(l.chunk)) {
        cached = -1;
        if (!loadChunk(l.chunk, cache)) continue;
        cached = static_cast<long>(l.chunk);
      }
      m::Cursor c{cache};
      c.pos = l.offset;
      const auto op = c.u8();
      const auto len = c.u64();
      m::Cursor b{c.bytes(len)};
      McapMessage msg;
      msg.channel_id = b.u16();
      msg.sequence = b.u32();
      msg.log_time = b.u64();
      msg.publish_time = b.u64();
      msg.data = b.rest();
      if (!c.ok || !b.ok || op != m::kMessage || msg.channel_id != l.channel) {
        warn("chunk at " + at(chunks[l.chunk].offset) + ": no valid message at " +
             std::to_string(l.offset) + " of its data (bad message index); skipped");
        continue;
      }
      return msg;
    }
    return std::nullopt;
  }
};

McapReader::McapReader() : impl_(std::make_unique<Impl>()) {}
McapReader::~McapReader() = default;

core::Result<std::unique_ptr<McapReader>> McapReader::open(const std::string& path) {
  std::unique_ptr<McapReader> r(new McapReader());
  auto& I = *r->impl_;
  I.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (I.fd < 0) return core::makeError("cannot open " + path + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(I.fd, &st) != 0) return core::makeError("cannot stat " + path);
  I.size = static_cast<std::uint64_t>(st.st_size);
  if (auto s = r->readStructure(path); !s) return s.error();
  return r;
}

core::Result<std::unique_ptr<McapReader>> McapReader::openBytes(std::string bytes,
                                                                const std::string& name) {
  std::unique_ptr<McapReader> r(new McapReader());
  r->impl_->memory = std::move(bytes);
  r->impl_->size = r->impl_->memory.size();
  if (auto s = r->readStructure(name); !s) return s.error();
  return r;
}

core::Status McapReader::readStructure(const std::string& name) {
  auto& I = *impl_;
  std::string head;
  if (!I.readAt(0, 8, head) || std::memcmp(head.data(), m::kMagic, 8) != 0)
    return core::makeError(name + " is not an MCAP file (magic bytes missing)");
  std::string hrec;
  if (I.readAt(8, 9, hrec)) {
    m::Cursor h{hrec};
    const auto op = h.u8();
    const auto len = h.u64();
    if (op == m::kHeader && len < (1u << 20) && I.readAt(17, len, hrec)) {
      m::Cursor b{hrec};
      b.str();
      I.library = b.str();
    }
  }
  I.summary = I.readSummary();
  if (!I.summary) {
    I.metadata.clear();
    I.channel_list.clear();
    I.channel_at.clear();
    I.schemas.clear();
    I.chunks.clear();
    I.scan();
  }
  I.resolveSchemas();
  select({});
  return {};
}

const std::vector<McapChannelInfo>& McapReader::channels() const { return impl_->channel_list; }
const McapChannelInfo* McapReader::channel(std::uint16_t id) const {
  auto it = impl_->channel_at.find(id);
  return it == impl_->channel_at.end() ? nullptr : &impl_->channel_list[it->second];
}
const McapChannelInfo* McapReader::channelByTopic(const std::string& topic) const {
  for (const auto& c : impl_->channel_list)
    if (c.topic == topic) return &c;
  return nullptr;
}
std::uint64_t McapReader::startTime() const { return impl_->t0; }
std::uint64_t McapReader::endTime() const { return impl_->t1; }
std::uint64_t McapReader::messageCount() const { return impl_->count; }
bool McapReader::hasSummary() const { return impl_->summary; }
std::string McapReader::library() const { return impl_->library; }
const std::map<std::string, std::map<std::string, std::string>>& McapReader::metadata() const {
  return impl_->metadata;
}
const std::vector<std::string>& McapReader::warnings() const { return impl_->warnings; }
void McapReader::select(const McapReadOptions& options) { impl_->select(options); }
std::optional<McapMessage> McapReader::next() { return impl_->next(); }
void McapReader::seek(std::uint64_t t) {
  auto& L = impl_->locs;
  impl_->cursor = static_cast<std::size_t>(
      std::lower_bound(L.begin(), L.end(), t,
                       [](const Impl::Loc& l, std::uint64_t v) { return l.time < v; }) -
      L.begin());
}
std::size_t McapReader::selectedCount() const { return impl_->locs.size(); }

}  // namespace heed::net
