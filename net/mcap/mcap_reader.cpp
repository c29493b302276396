#include "net/mcap/mcap_reader.h"

#include <algorithm>
#include <cstring>
#include <set>

#include "net/detail/crc32.h"
#include "net/detail/zstd_util.h"
#include "net/mcap/byte_source.h"
#include "net/mcap/mcap_records.h"

namespace heed::net {

namespace {
namespace d = detail::mcap;
using mcap::OpCode;

constexpr std::uint64_t kMaxChunk = 1ull << 31;  // refuse chunks claiming more than 2 GiB
constexpr std::uint64_t kMaxMetadata = 64u << 20;
constexpr std::uint64_t kMaxHeader = 1u << 20;
constexpr std::size_t kMaxWarnings = 1000;
constexpr std::uint64_t kRecordHead = 1 + 8;  // opcode + length
constexpr std::uint64_t kFooterRecord = kRecordHead + mcap::Footer::kContentLength;

std::string at(std::uint64_t off) { return "offset " + std::to_string(off); }
constexpr std::uint8_t op(OpCode c) { return static_cast<std::uint8_t>(c); }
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
  // What a summary's Statistics record (or, without one, the chunk indexes) says.
  struct SummaryTotals {
    std::map<std::uint16_t, std::uint64_t> counts;
    bool stats = false;
  };

  std::unique_ptr<mcap::ByteSource> src;
  std::uint64_t size = 0;
  std::string library;
  bool summary = false;
  std::vector<McapChannelInfo> channel_list;
  std::map<std::uint16_t, std::size_t> channel_at;  // id → index in channel_list
  std::map<std::uint16_t, mcap::Schema> schemas;
  std::vector<Chunk> chunks;
  std::vector<Loc> scanned;  // every message location, when the file was scanned
  std::uint64_t t0 = 0, t1 = 0, count = 0;
  std::vector<std::string> warnings;
  std::map<std::string, std::map<std::string, std::string>> metadata;
  std::vector<Loc> locs;
  std::size_t cursor = 0;
  long cached = -1;
  std::string cache, raw;

  void warn(std::string w) {
    if (warnings.size() < kMaxWarnings) warnings.push_back(std::move(w));
  }
  bool readAt(std::uint64_t off, std::uint64_t n, std::string& out) {
    return src->read(off, n, out);
  }

  // ---- schemas, channels, metadata: the first of each id (name) wins ----

  void addSchema(mcap::Schema s) {
    if (s.id != 0 && !schemas.count(s.id)) schemas[s.id] = std::move(s);
  }
  void addChannel(mcap::Channel c) {
    if (channel_at.count(c.id)) return;
    McapChannelInfo ch;
    ch.id = c.id;
    ch.schema_id = c.schema_id;
    ch.topic = std::move(c.topic);
    ch.message_encoding = std::move(c.message_encoding);
    ch.metadata = std::move(c.metadata);
    channel_at[ch.id] = channel_list.size();
    channel_list.push_back(std::move(ch));
  }
  void addMetadata(mcap::Metadata m) { metadata[m.name] = std::move(m.metadata); }
  // Adds a Schema, Channel or Metadata record; a malformed one is left out.
  void addDefinition(std::uint8_t opcode, std::string_view content) {
    if (opcode == op(OpCode::Schema)) {
      if (auto s = mcap::parse<mcap::Schema>(content)) addSchema(std::move(*s));
    } else if (opcode == op(OpCode::Channel)) {
      if (auto c = mcap::parse<mcap::Channel>(content)) addChannel(std::move(*c));
    } else if (opcode == op(OpCode::Metadata)) {
      if (auto m = mcap::parse<mcap::Metadata>(content)) addMetadata(std::move(*m));
    }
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

  // ---- chunks ----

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
    d::Cursor c{raw};
    const auto rec = mcap::readRecord(c);
    if (!rec || rec->opcode != op(OpCode::Chunk) || rec->content.size() != ck.length - kRecordHead)
      return fail("is not a chunk record");
    const auto chunk = mcap::parse<mcap::Chunk>(rec->content, ck.offset);
    if (!chunk) return fail("has a truncated header");
    if (auto why = decompress(*chunk, out); !why.empty()) return fail(why);
    return true;
  }
  // The chunk's records into `out`, CRC checked; else why not.
  static std::string decompress(const mcap::Chunk& ck, std::string& out) {
    const auto usize = ck.uncompressed_size;
    if (usize > kMaxChunk) return "claims " + std::to_string(usize) + " uncompressed bytes";
    if (ck.compression == "zstd") {
      if (auto st = detail::zstdDecompressExact(ck.records, static_cast<std::size_t>(usize), out);
          !st)
        return "does not decompress (" + st.message() + ")";
    } else if (ck.compression.empty()) {
      if (ck.records.size() != usize) return "size differs from its uncompressed size";
      out.assign(ck.records);
    } else {
      return "uses unsupported compression '" + ck.compression + "'";
    }
    if (ck.uncompressed_crc != 0 &&
        detail::crc32(0, out.data(), out.size()) != ck.uncompressed_crc)
      return "CRC mismatch";
    return {};
  }

  // Records inside a decompressed chunk: schemas, channels and message locations.
  void parseChunkRecords(std::size_t i, const std::string& records, std::vector<Loc>* out) {
    d::Cursor c{records};
    while (c.left() > 0) {
      const std::size_t start = c.pos;
      const auto rec = mcap::readRecord(c);
      if (!rec) {
        warn("chunk at " + at(chunks[i].offset) + ": record at " + std::to_string(start) +
             " of its data is truncated; rest of the chunk skipped");
        return;
      }
      if (rec->opcode == op(OpCode::Schema) || rec->opcode == op(OpCode::Channel)) {
        addDefinition(rec->opcode, rec->content);
      } else if (rec->opcode == op(OpCode::Message) && out) {
        if (auto m = mcap::parse<mcap::Message>(rec->content))
          out->push_back({m->log_time, static_cast<std::uint32_t>(i),
                          static_cast<std::uint32_t>(start), m->channel_id});
      }
    }
  }

  // ---- summary ----

  // The footer, when the file ends with one (else the file is scanned).
  std::optional<mcap::Footer> readFooter() {
    if (size < 8 + kRecordHead + kFooterRecord + 8) return std::nullopt;
    std::string tail;
    if (!readAt(size - 8 - kFooterRecord, kFooterRecord + 8, tail)) return std::nullopt;
    if (std::memcmp(tail.data() + kFooterRecord, d::kMagic, 8) != 0) return std::nullopt;
    auto f = mcap::parseRecord<mcap::Footer>(std::string_view(tail).substr(0, kFooterRecord));
    if (!f) return std::nullopt;
    return *f;
  }

  // The summary section's bytes (up to the footer), CRC checked; nullopt: scan the file.
  std::optional<std::string> readSummaryBytes(const mcap::Footer& f, std::uint64_t footer_at) {
    const auto start = f.summary_start;
    if (start == 0) return std::nullopt;
    if (start < 8 || start > footer_at) {
      warn("footer at " + at(footer_at) + ": summary offset out of range; file scanned instead");
      return std::nullopt;
    }
    // The CRC covers the summary and the footer up to its own CRC field.
    std::string s;
    if (!readAt(start, footer_at - start + kFooterRecord - 4, s)) return std::nullopt;
    if (f.summary_crc != 0 && detail::crc32(0, s.data(), s.size()) != f.summary_crc) {
      warn("summary at " + at(start) + ": CRC mismatch; file scanned instead");
      return std::nullopt;
    }
    s.resize(static_cast<std::size_t>(footer_at - start));
    return s;
  }

  void addMetadataAt(const mcap::MetadataIndex& mi) {
    std::string rec;
    if (mi.length < kRecordHead || mi.length >= kMaxMetadata || !readAt(mi.offset, mi.length, rec))
      return;
    d::Cursor r{rec};
    if (r.u8() != op(OpCode::Metadata) || r.u64() != mi.length - kRecordHead) {
      warn("metadata at " + at(mi.offset) + ": not a metadata record; skipped");
      return;
    }
    addDefinition(op(OpCode::Metadata), r.rest());
  }

  void addChunkIndex(const mcap::ChunkIndex& ci) {
    Chunk ck;
    ck.start = ci.message_start_time;
    ck.end = ci.message_end_time;
    ck.offset = ci.chunk_start_offset;
    ck.length = ci.chunk_length;
    ck.index_offsets = ci.message_index_offsets;
    ck.index_length = ci.message_index_length;
    chunks.push_back(std::move(ck));
  }

  void addSummaryRecord(const mcap::RecordView& rec, SummaryTotals& totals) {
    switch (static_cast<OpCode>(rec.opcode)) {
      case OpCode::Schema:
      case OpCode::Channel:
        addDefinition(rec.opcode, rec.content);
        break;
      case OpCode::ChunkIndex:
        if (auto ci = mcap::parse<mcap::ChunkIndex>(rec.content)) addChunkIndex(*ci);
        break;
      case OpCode::MetadataIndex:
        if (auto mi = mcap::parse<mcap::MetadataIndex>(rec.content)) addMetadataAt(*mi);
        break;
      case OpCode::Statistics:
        if (auto st = mcap::parse<mcap::Statistics>(rec.content)) {
          count = st->message_count;
          t0 = st->message_start_time;
          t1 = st->message_end_time;
          totals.counts = st->channel_message_counts;
          totals.stats = true;
        }
        break;
      default:
        break;
    }
  }

  bool readSummary() {
    const auto footer = readFooter();
    if (!footer) return false;
    const std::uint64_t footer_at = size - 8 - kFooterRecord;
    const auto bytes = readSummaryBytes(*footer, footer_at);
    if (!bytes) return false;
    d::Cursor c{*bytes};
    SummaryTotals totals;
    while (c.left() > 0) {
      const auto rec = mcap::readRecord(c, footer->summary_start);
      if (!rec) {
        warn("summary at " + at(footer->summary_start) + ": truncated record");
        return false;
      }
      addSummaryRecord(*rec, totals);
    }
    std::sort(chunks.begin(), chunks.end(),
              [](const Chunk& a, const Chunk& b) { return a.offset < b.offset; });
    for (auto& ch : channel_list)
      ch.message_count = totals.counts.count(ch.id) ? totals.counts[ch.id] : 0;
    if (!totals.stats && !chunks.empty()) {
      t0 = chunks.front().start;
      t1 = 0;
      for (const auto& ck : chunks) {
        t0 = std::min(t0, ck.start);
        t1 = std::max(t1, ck.end);
      }
    }
    return true;
  }

  // ---- scan (no summary) ----

  // Handles the record at `pos` with content length `len`; false: reading stops here.
  bool scanRecord(std::uint8_t opcode, std::uint64_t pos, std::uint64_t len, std::size_t& good) {
    std::string rec;
    switch (static_cast<OpCode>(opcode)) {
      case OpCode::DataEnd:
      case OpCode::Footer:
        return false;
      case OpCode::Chunk: {
        Chunk ck;
        ck.offset = pos;
        ck.length = kRecordHead + len;
        chunks.push_back(ck);
        const std::size_t i = chunks.size() - 1;
        if (loadChunk(i, rec)) {
          const std::size_t before = scanned.size();
          parseChunkRecords(i, rec, &scanned);
          if (scanned.size() > before) ++good;
        }
        return true;
      }
      case OpCode::Schema:
      case OpCode::Channel:
      case OpCode::Metadata:
        if (len < kMaxChunk && readAt(pos + kRecordHead, len, rec)) addDefinition(opcode, rec);
        return true;
      case OpCode::Message:
        warn("message at " + at(pos) + " outside a chunk: not supported, skipped");
        return true;
      default:
        if (opcode != 0) return true;  // not needed to read messages
        warn("invalid record (opcode 0) at " + at(pos) + "; reading stops");
        return false;
    }
  }

  void scan() {
    std::uint64_t pos = 8;
    std::size_t good = 0;
    while (pos < size) {
      std::string head;
      if (!readAt(pos, kRecordHead, head)) {
        warn("record at " + at(pos) + " is truncated (the file ends inside its header)");
        break;
      }
      d::Cursor h{head};
      const auto opcode = h.u8();
      const auto len = h.u64();
      if (len > size - pos - kRecordHead) {
        warn(mcap::recordName(opcode) + " at " + at(pos) + " claims " + std::to_string(len) +
             " bytes, the file has " + std::to_string(size - pos - kRecordHead) +
             " left (truncated or damaged): skipped; reading stops at the last complete chunk");
        break;
      }
      if (!scanRecord(opcode, pos, len, good)) break;
      pos += kRecordHead + len;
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

  // ---- selection and iteration ----

  struct Selection {
    std::set<std::uint16_t> channels;
    std::uint64_t start = 0, end = 0;
    bool keeps(const Loc& l) const {
      return channels.count(l.channel) && l.time >= start && l.time <= end;
    }
  };

  // Adds chunk i's selected messages to locs: from its message indexes, else by reading it.
  void selectInChunk(std::size_t i, const Selection& sel) {
    const Chunk& ck = chunks[i];
    if (ck.end < sel.start || ck.start > sel.end || ck.bad) return;
    bool any = false;
    for (const auto& [ch, off] : ck.index_offsets) any = any || sel.channels.count(ch);
    if (!any && !ck.index_offsets.empty()) return;
    std::string buf;
    if (ck.index_offsets.empty() || !readAt(ck.offset + ck.length, ck.index_length, buf)) {
      // No usable message index: find the messages by reading the chunk itself.
      std::vector<Loc> found;
      std::string rec;
      if (loadChunk(i, rec)) parseChunkRecords(i, rec, &found);
      for (const auto& l : found)
        if (sel.keeps(l)) locs.push_back(l);
      return;
    }
    d::Cursor c{buf};
    while (c.left() > 0) {
      const auto rec = mcap::readRecord(c);
      if (!rec) {
        warn("message index after chunk at " + at(ck.offset) + " is truncated");
        break;
      }
      if (rec->opcode != op(OpCode::MessageIndex)) continue;
      const auto index = mcap::parse<mcap::MessageIndex>(rec->content);
      if (!index) continue;
      for (const auto& [t, off] : index->records) {
        Loc l{t, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(off),
              index->channel_id};
        if (off < kMaxChunk && sel.keeps(l)) locs.push_back(l);
      }
    }
  }

  void select(const McapReadOptions& o) {
    Selection sel{{}, o.start_time, o.end_time};
    for (const auto& ch : channel_list)
      if (o.topics.empty() ||
          std::find(o.topics.begin(), o.topics.end(), ch.topic) != o.topics.end())
        sel.channels.insert(ch.id);
    locs.clear();
    cursor = 0;
    if (!summary) {
      for (const auto& l : scanned)
        if (sel.keeps(l)) locs.push_back(l);
      return;
    }
    for (std::size_t i = 0; i < chunks.size(); ++i) selectInChunk(i, sel);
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
      d::Cursor c{cache};
      c.pos = l.offset;
      const auto rec = mcap::readRecord(c);
      std::optional<mcap::Message> m;
      if (rec && rec->opcode == op(OpCode::Message))
        if (auto parsed = mcap::parse<mcap::Message>(rec->content)) m = *parsed;
      if (!m || m->channel_id != l.channel) {
        warn("chunk at " + at(chunks[l.chunk].offset) + ": no valid message at " +
             std::to_string(l.offset) + " of its data (bad message index); skipped");
        continue;
      }
      return McapMessage{m->channel_id, m->sequence, m->log_time, m->publish_time, m->data};
    }
    return std::nullopt;
  }

  // ---- opening ----

  // Header.library, when the file starts with a readable header record.
  void readHeader() {
    std::string head, content;
    if (!readAt(8, kRecordHead, head)) return;
    d::Cursor h{head};
    const auto opcode = h.u8();
    const auto len = h.u64();
    if (opcode != op(OpCode::Header) || len >= kMaxHeader || !readAt(8 + kRecordHead, len, content))
      return;
    if (auto header = mcap::parse<mcap::Header>(content)) library = header->library;
  }
};

McapReader::McapReader() : impl_(std::make_unique<Impl>()) {}
McapReader::~McapReader() = default;

core::Result<std::unique_ptr<McapReader>> McapReader::open(const std::string& path) {
  auto src = mcap::openFileSource(path);
  if (!src) return src.error();
  std::unique_ptr<McapReader> r(new McapReader());
  r->impl_->src = std::move(*src);
  r->impl_->size = r->impl_->src->size();
  if (auto s = r->readStructure(path); !s) return s.error();
  return r;
}

core::Result<std::unique_ptr<McapReader>> McapReader::openBytes(std::string bytes,
                                                                const std::string& name) {
  std::unique_ptr<McapReader> r(new McapReader());
  r->impl_->src = mcap::memorySource(std::move(bytes));
  r->impl_->size = r->impl_->src->size();
  if (auto s = r->readStructure(name); !s) return s.error();
  return r;
}

core::Status McapReader::readStructure(const std::string& name) {
  auto& I = *impl_;
  std::string head;
  if (!I.readAt(0, 8, head) || std::memcmp(head.data(), d::kMagic, 8) != 0)
    return core::makeError(name + " is not an MCAP file (magic bytes missing)");
  I.readHeader();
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
