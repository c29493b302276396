#include "net/mcap/file_index.h"

#include <algorithm>
#include <cstring>

#include "net/detail/crc32.h"
#include "net/detail/zstd_util.h"

namespace heed::net::mcap {

namespace {
namespace d = detail::mcap;

constexpr std::uint64_t kMaxMetadata = 64u << 20;
constexpr std::uint64_t kMaxHeader = 1u << 20;
constexpr std::size_t kMaxWarnings = 1000;
constexpr std::uint64_t kRecordHead = 1 + 8;  // opcode + length
constexpr std::uint64_t kFooterRecord = kRecordHead + Footer::kContentLength;

std::string at(std::uint64_t off) { return "offset " + std::to_string(off); }
constexpr std::uint8_t op(OpCode c) { return static_cast<std::uint8_t>(c); }

// The chunk's records into `out`, CRC checked; else why not.
std::string decompress(const Chunk& ck, std::string& out) {
  const auto usize = ck.uncompressed_size;
  if (usize > FileIndex::kMaxChunk)
    return "claims " + std::to_string(usize) + " uncompressed bytes";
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
  if (ck.uncompressed_crc != 0 && detail::crc32(0, out.data(), out.size()) != ck.uncompressed_crc)
    return "CRC mismatch";
  return {};
}

}  // namespace

void FileIndex::warn(std::string w) {
  if (warnings.size() < kMaxWarnings) warnings.push_back(std::move(w));
}

bool FileIndex::readAt(std::uint64_t off, std::uint64_t n, std::string& out) {
  return src->read(off, n, out);
}

void FileIndex::addSchema(Schema s) {
  if (s.id != 0 && !schemas.count(s.id)) schemas[s.id] = std::move(s);
}

void FileIndex::addChannel(Channel c) {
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

void FileIndex::addMetadata(Metadata m) { metadata[m.name] = std::move(m.metadata); }

// Adds a Schema, Channel or Metadata record; a malformed one is left out.
void FileIndex::addDefinition(std::uint8_t opcode, std::string_view content) {
  if (opcode == op(OpCode::Schema)) {
    if (auto s = parse<Schema>(content)) addSchema(std::move(*s));
  } else if (opcode == op(OpCode::Channel)) {
    if (auto c = parse<Channel>(content)) addChannel(std::move(*c));
  } else if (opcode == op(OpCode::Metadata)) {
    if (auto m = parse<Metadata>(content)) addMetadata(std::move(*m));
  }
}

void FileIndex::resolveSchemas() {
  for (auto& ch : channel_list) {
    auto it = schemas.find(ch.schema_id);
    if (it == schemas.end()) continue;
    ch.schema_name = it->second.name;
    ch.schema_encoding = it->second.encoding;
    ch.schema_data = it->second.data;
  }
}

// Decompresses chunk i into `out` and checks its CRC. Marks it bad on failure.
bool FileIndex::loadChunk(std::size_t i, std::string& out) {
  ChunkEntry& ck = chunks[i];
  if (ck.bad) return false;
  auto fail = [&](const std::string& why) {
    warn("chunk at " + at(ck.offset) + ": " + why + "; its messages are skipped");
    ck.bad = true;
    return false;
  };
  if (ck.length > kMaxChunk + 1024) return fail("claims an implausible length");
  if (!readAt(ck.offset, ck.length, raw)) return fail("truncated (the file ends inside it)");
  d::Cursor c{raw};
  const auto rec = readRecord(c);
  if (!rec || rec->opcode != op(OpCode::Chunk) || rec->content.size() != ck.length - kRecordHead)
    return fail("is not a chunk record");
  const auto chunk = parse<Chunk>(rec->content, ck.offset);
  if (!chunk) return fail("has a truncated header");
  if (auto why = decompress(*chunk, out); !why.empty()) return fail(why);
  return true;
}

// Records inside a decompressed chunk: schemas, channels and message locations.
void FileIndex::parseChunkRecords(std::size_t i, const std::string& records,
                                  std::vector<Loc>* out) {
  d::Cursor c{records};
  while (c.left() > 0) {
    const std::size_t start = c.pos;
    const auto rec = readRecord(c);
    if (!rec) {
      warn("chunk at " + at(chunks[i].offset) + ": record at " + std::to_string(start) +
           " of its data is truncated; rest of the chunk skipped");
      return;
    }
    if (rec->opcode == op(OpCode::Schema) || rec->opcode == op(OpCode::Channel)) {
      addDefinition(rec->opcode, rec->content);
    } else if (rec->opcode == op(OpCode::Message) && out) {
      if (auto m = parse<Message>(rec->content))
        out->push_back({m->log_time, static_cast<std::uint32_t>(i),
                        static_cast<std::uint32_t>(start), m->channel_id});
    }
  }
}

// The footer, when the file ends with one (else the file is scanned).
std::optional<Footer> FileIndex::readFooter() {
  if (size < 8 + kRecordHead + kFooterRecord + 8) return std::nullopt;
  std::string tail;
  if (!readAt(size - 8 - kFooterRecord, kFooterRecord + 8, tail)) return std::nullopt;
  if (std::memcmp(tail.data() + kFooterRecord, d::kMagic, 8) != 0) return std::nullopt;
  auto f = parseRecord<Footer>(std::string_view(tail).substr(0, kFooterRecord));
  if (!f) return std::nullopt;
  return *f;
}

// The summary section's bytes (up to the footer), CRC checked; nullopt: scan the file.
std::optional<std::string> FileIndex::readSummaryBytes(const Footer& f, std::uint64_t footer_at) {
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

void FileIndex::addMetadataAt(const MetadataIndex& mi) {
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

void FileIndex::addChunkIndex(const ChunkIndex& ci) {
  ChunkEntry ck;
  ck.start = ci.message_start_time;
  ck.end = ci.message_end_time;
  ck.offset = ci.chunk_start_offset;
  ck.length = ci.chunk_length;
  ck.index_offsets = ci.message_index_offsets;
  ck.index_length = ci.message_index_length;
  chunks.push_back(std::move(ck));
}

void FileIndex::addSummaryRecord(const RecordView& rec, SummaryTotals& totals) {
  switch (static_cast<OpCode>(rec.opcode)) {
    case OpCode::Schema:
    case OpCode::Channel:
      addDefinition(rec.opcode, rec.content);
      break;
    case OpCode::ChunkIndex:
      if (auto ci = parse<ChunkIndex>(rec.content)) addChunkIndex(*ci);
      break;
    case OpCode::MetadataIndex:
      if (auto mi = parse<MetadataIndex>(rec.content)) addMetadataAt(*mi);
      break;
    case OpCode::Statistics:
      if (auto st = parse<Statistics>(rec.content)) {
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

bool FileIndex::readSummary() {
  const auto footer = readFooter();
  if (!footer) return false;
  const std::uint64_t footer_at = size - 8 - kFooterRecord;
  const auto bytes = readSummaryBytes(*footer, footer_at);
  if (!bytes) return false;
  d::Cursor c{*bytes};
  SummaryTotals totals;
  while (c.left() > 0) {
    const auto rec = readRecord(c, footer->summary_start);
    if (!rec) {
      warn("summary at " + at(footer->summary_start) + ": truncated record");
      return false;
    }
    addSummaryRecord(*rec, totals);
  }
  std::sort(chunks.begin(), chunks.end(),
            [](const ChunkEntry& a, const ChunkEntry& b) { return a.offset < b.offset; });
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

// Handles the record at `pos` with content length `len`; false: reading stops here.
bool FileIndex::scanRecord(std::uint8_t opcode, std::uint64_t pos, std::uint64_t len,
                           std::size_t& good) {
  std::string rec;
  switch (static_cast<OpCode>(opcode)) {
    case OpCode::DataEnd:
    case OpCode::Footer:
      return false;
    case OpCode::Chunk: {
      ChunkEntry ck;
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

void FileIndex::scan() {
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
      warn(recordName(opcode) + " at " + at(pos) + " claims " + std::to_string(len) +
           " bytes, the file has " + std::to_string(size - pos - kRecordHead) +
           " left (truncated or damaged): skipped; reading stops at the last complete chunk");
      break;
    }
    if (!scanRecord(opcode, pos, len, good)) break;
    pos += kRecordHead + len;
  }
  warn("no summary (the file was not closed, e.g. cut off while recording): scanned " +
       std::to_string(chunks.size()) + " chunks, " + std::to_string(good) + " readable, up to " +
       at(pos));
  std::stable_sort(scanned.begin(), scanned.end(),
                   [](const Loc& a, const Loc& b) { return a.time < b.time; });
  count = scanned.size();
  t0 = scanned.empty() ? 0 : scanned.front().time;
  t1 = scanned.empty() ? 0 : scanned.back().time;
  for (const auto& l : scanned)
    if (auto it = channel_at.find(l.channel); it != channel_at.end())
      ++channel_list[it->second].message_count;
}

// Header.library, when the file starts with a readable header record.
void FileIndex::readHeader() {
  std::string head, content;
  if (!readAt(8, kRecordHead, head)) return;
  d::Cursor h{head};
  const auto opcode = h.u8();
  const auto len = h.u64();
  if (opcode != op(OpCode::Header) || len >= kMaxHeader || !readAt(8 + kRecordHead, len, content))
    return;
  if (auto header = parse<Header>(content)) library = header->library;
}

}  // namespace heed::net::mcap
