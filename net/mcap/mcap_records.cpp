#include "net/mcap/mcap_records.h"

#include <cstring>
#include <iterator>

namespace heed::net::mcap {

namespace d = detail::mcap;

std::string recordName(std::uint8_t opcode) {
  static const char* const kNames[] = {"",           "header",           "footer",
                                       "schema",     "channel",          "message",
                                       "chunk",      "message index",    "chunk index",
                                       "attachment", "attachment index", "statistics",
                                       "metadata",   "metadata index",   "summary offset",
                                       "data end"};
  if (opcode > 0 && opcode < std::size(kNames)) return std::string(kNames[opcode]) + " record";
  return "record (opcode " + std::to_string(opcode) + ")";
}

namespace {

// Reads a record's fields in order and remembers the first one that did not fit, so that
// the error names it.
class Fields {
 public:
  explicit Fields(std::string_view content) : c_{content} {}
  std::uint8_t u8(const char* field) { return note(c_.u8(), field); }
  std::uint16_t u16(const char* field) { return note(c_.u16(), field); }
  std::uint32_t u32(const char* field) { return note(c_.u32(), field); }
  std::uint64_t u64(const char* field) { return note(c_.u64(), field); }
  std::string_view str(const char* field) { return note(c_.str(), field); }  // uint32 length
  std::string_view bytes64(const char* field) {                              // uint64 length
    const auto n = c_.u64();
    return note(c_.bytes(n), field);
  }
  core::Status result(OpCode op, std::uint64_t offset) const {
    if (!failed_) return {};
    return core::makeError(recordName(static_cast<std::uint8_t>(op)) + " at offset " +
                           std::to_string(offset) + ": its '" + failed_ +
                           "' field runs past the record's end (truncated or damaged)");
  }

 private:
  template <typename T>
  T note(T v, const char* field) {
    if (!c_.ok && !failed_) failed_ = field;
    return v;
  }
  d::Cursor c_;
  const char* failed_ = nullptr;
};

KeyValueMap decodeMap(std::string_view body) {
  d::Cursor c{body};
  KeyValueMap m;
  while (c.ok && c.left() > 0) {
    std::string k(c.str()), v(c.str());
    if (c.ok) m[k] = v;
  }
  return m;
}

std::map<std::uint16_t, std::uint64_t> decodeIdMap(std::string_view body) {
  d::Cursor c{body};
  std::map<std::uint16_t, std::uint64_t> m;
  while (c.ok && c.left() > 0) {
    const auto id = c.u16();
    const auto v = c.u64();
    if (c.ok) m[id] = v;
  }
  return m;
}

void putIdMap(std::string& s, const std::map<std::uint16_t, std::uint64_t>& m) {
  std::string body;
  for (const auto& [id, v] : m) {
    d::put16(body, id);
    d::put64(body, v);
  }
  d::putStr(s, body);
}

std::size_t begin(std::string& out, OpCode op) { return d::beginRecord(out, op); }

}  // namespace

std::optional<RecordView> readRecord(d::Cursor& c, std::uint64_t base) {
  RecordView r;
  r.offset = base + c.pos;
  r.opcode = c.u8();
  const auto len = c.u64();
  r.content = c.bytes(len);
  if (!c.ok) return std::nullopt;
  return r;
}

// ---- write ----

void write(std::string& out, const Header& r) {
  const auto at = begin(out, r.kOpCode);
  d::putStr(out, r.profile);
  d::putStr(out, r.library);
  d::endRecord(out, at);
}

void write(std::string& out, const Footer& r) {
  const auto at = begin(out, r.kOpCode);
  d::put64(out, r.summary_start);
  d::put64(out, r.summary_offset_start);
  d::put32(out, r.summary_crc);
  d::endRecord(out, at);
}

void write(std::string& out, const Schema& r) {
  const auto at = begin(out, r.kOpCode);
  d::put16(out, r.id);
  d::putStr(out, r.name);
  d::putStr(out, r.encoding);
  d::putStr(out, r.data);
  d::endRecord(out, at);
}

void write(std::string& out, const Channel& r) {
  const auto at = begin(out, r.kOpCode);
  d::put16(out, r.id);
  d::put16(out, r.schema_id);
  d::putStr(out, r.topic);
  d::putStr(out, r.message_encoding);
  d::putMap(out, r.metadata);
  d::endRecord(out, at);
}

void write(std::string& out, const Message& r) {
  d::put8(out, static_cast<std::uint8_t>(r.kOpCode));
  d::put64(out, Message::kFixedLength + r.data.size());
  d::put16(out, r.channel_id);
  d::put32(out, r.sequence);
  d::put64(out, r.log_time);
  d::put64(out, r.publish_time);
  out.append(r.data);
}

void writeChunkHead(std::string& out, const Chunk& r) {
  const auto at = begin(out, r.kOpCode);
  d::put64(out, r.message_start_time);
  d::put64(out, r.message_end_time);
  d::put64(out, r.uncompressed_size);
  d::put32(out, r.uncompressed_crc);
  d::putStr(out, r.compression);
  d::put64(out, r.records.size());
  const std::uint64_t len = out.size() - at - 8 + r.records.size();
  std::memcpy(out.data() + at, &len, 8);
}

void write(std::string& out, const Chunk& r) {
  writeChunkHead(out, r);
  out.append(r.records);
}

void write(std::string& out, const MessageIndex& r) {
  const auto at = begin(out, r.kOpCode);
  d::put16(out, r.channel_id);
  d::put32(out, static_cast<std::uint32_t>(r.records.size() * 16));
  for (const auto& [t, off] : r.records) {
    d::put64(out, t);
    d::put64(out, off);
  }
  d::endRecord(out, at);
}

void write(std::string& out, const ChunkIndex& r) {
  const auto at = begin(out, r.kOpCode);
  d::put64(out, r.message_start_time);
  d::put64(out, r.message_end_time);
  d::put64(out, r.chunk_start_offset);
  d::put64(out, r.chunk_length);
  putIdMap(out, r.message_index_offsets);
  d::put64(out, r.message_index_length);
  d::putStr(out, r.compression);
  d::put64(out, r.compressed_size);
  d::put64(out, r.uncompressed_size);
  d::endRecord(out, at);
}

void write(std::string& out, const Attachment& r) {
  const auto at = begin(out, r.kOpCode);
  d::put64(out, r.log_time);
  d::put64(out, r.create_time);
  d::putStr(out, r.name);
  d::putStr(out, r.media_type);
  d::put64(out, r.data.size());
  out.append(r.data);
  d::put32(out, r.crc);
  d::endRecord(out, at);
}

void write(std::string& out, const AttachmentIndex& r) {
  const auto at = begin(out, r.kOpCode);
  d::put64(out, r.offset);
  d::put64(out, r.length);
  d::put64(out, r.log_time);
  d::put64(out, r.create_time);
  d::put64(out, r.data_size);
  d::putStr(out, r.name);
  d::putStr(out, r.media_type);
  d::endRecord(out, at);
}

void write(std::string& out, const Statistics& r) {
  const auto at = begin(out, r.kOpCode);
  d::put64(out, r.message_count);
  d::put16(out, r.schema_count);
  d::put32(out, r.channel_count);
  d::put32(out, r.attachment_count);
  d::put32(out, r.metadata_count);
  d::put32(out, r.chunk_count);
  d::put64(out, r.message_start_time);
  d::put64(out, r.message_end_time);
  putIdMap(out, r.channel_message_counts);
  d::endRecord(out, at);
}

void write(std::string& out, const Metadata& r) {
  const auto at = begin(out, r.kOpCode);
  d::putStr(out, r.name);
  d::putMap(out, r.metadata);
  d::endRecord(out, at);
}

void write(std::string& out, const MetadataIndex& r) {
  const auto at = begin(out, r.kOpCode);
  d::put64(out, r.offset);
  d::put64(out, r.length);
  d::putStr(out, r.name);
  d::endRecord(out, at);
}

void write(std::string& out, const SummaryOffset& r) {
  const auto at = begin(out, r.kOpCode);
  d::put8(out, r.group_opcode);
  d::put64(out, r.group_start);
  d::put64(out, r.group_length);
  d::endRecord(out, at);
}

void write(std::string& out, const DataEnd& r) {
  const auto at = begin(out, r.kOpCode);
  d::put32(out, r.data_section_crc);
  d::endRecord(out, at);
}

// ---- parse ----

core::Status parseInto(std::string_view content, std::uint64_t offset, Header& out) {
  Fields f(content);
  out.profile = f.str("profile");
  out.library = f.str("library");
  return f.result(out.kOpCode, offset);
}

core::Status parseInto(std::string_view content, std::uint64_t offset, Footer& out) {
  Fields f(content);
  out.summary_start = f.u64("summary_start");
  out.summary_offset_start = f.u64("summary_offset_start");
  out.summary_crc = f.u32("summary_crc");
  return f.result(out.kOpCode, offset);
}

core::Status parseInto(std::string_view content, std::uint64_t offset, Schema& out) {
  Fields f(content);
  out.id = f.u16("id");
  out.name = f.str("name");
  out.encoding = f.str("encoding");
  out.data = f.str("data");
  return f.result(out.kOpCode, offset);
}

core::Status parseInto(std::string_view content, std::uint64_t offset, Channel& out) {
  Fields f(content);
  out.id = f.u16("id");
  out.schema_id = f.u16("schema_id");
  out.topic = f.str("topic");
  out.message_encoding = f.str("message_encoding");
  out.metadata = decodeMap(f.str("metadata"));
  return f.result(out.kOpCode, offset);
}

core::Status parseInto(std::string_view content, std::uint64_t offset, Message& out) {
  Fields f(content);
  out.channel_id = f.u16("channel_id");
  out.sequence = f.u32("sequence");
  out.log_time = f.u64("log_time");
  out.publish_time = f.u64("publish_time");
  const auto fixed = static_cast<std::size_t>(Message::kFixedLength);
  out.data = content.size() >= fixed ? content.substr(fixed) : std::string_view{};
  return f.result(out.kOpCode, offset);
}

core::Status parseInto(std::string_view content, std::uint64_t offset, Chunk& out) {
  Fields f(content);
  out.message_start_time = f.u64("message_start_time");
  out.message_end_time = f.u64("message_end_time");
  out.uncompressed_size = f.u64("uncompressed_size");
  out.uncompressed_crc = f.u32("uncompressed_crc");
  out.compression = f.str("compression");
  out.records = f.bytes64("records");
  return f.result(out.kOpCode, offset);
}

core::Status parseInto(std::string_view content, std::uint64_t offset, MessageIndex& out) {
  Fields f(content);
  out.channel_id = f.u16("channel_id");
  d::Cursor e{f.str("records")};
  out.records.clear();
  while (e.ok && e.left() >= 16) {
    const auto t = e.u64();
    const auto off = e.u64();
    out.records.emplace_back(t, off);
  }
  return f.result(out.kOpCode, offset);
}

core::Status parseInto(std::string_view content, std::uint64_t offset, ChunkIndex& out) {
  Fields f(content);
  out.message_start_time = f.u64("message_start_time");
  out.message_end_time = f.u64("message_end_time");
  out.chunk_start_offset = f.u64("chunk_start_offset");
  out.chunk_length = f.u64("chunk_length");
  out.message_index_offsets = decodeIdMap(f.str("message_index_offsets"));
  out.message_index_length = f.u64("message_index_length");
  out.compression = f.str("compression");
  out.compressed_size = f.u64("compressed_size");
  out.uncompressed_size = f.u64("uncompressed_size");
  return f.result(out.kOpCode, offset);
}

core::Status parseInto(std::string_view content, std::uint64_t offset, Attachment& out) {
  Fields f(content);
  out.log_time = f.u64("log_time");
  out.create_time = f.u64("create_time");
  out.name = f.str("name");
  out.media_type = f.str("media_type");
  out.data = f.bytes64("data");
  out.crc = f.u32("crc");
  return f.result(out.kOpCode, offset);
}

core::Status parseInto(std::string_view content, std::uint64_t offset, AttachmentIndex& out) {
  Fields f(content);
  out.offset = f.u64("offset");
  out.length = f.u64("length");
  out.log_time = f.u64("log_time");
  out.create_time = f.u64("create_time");
  out.data_size = f.u64("data_size");
  out.name = f.str("name");
  out.media_type = f.str("media_type");
  return f.result(out.kOpCode, offset);
}

core::Status parseInto(std::string_view content, std::uint64_t offset, Statistics& out) {
  Fields f(content);
  out.message_count = f.u64("message_count");
  out.schema_count = f.u16("schema_count");
  out.channel_count = f.u32("channel_count");
  out.attachment_count = f.u32("attachment_count");
  out.metadata_count = f.u32("metadata_count");
  out.chunk_count = f.u32("chunk_count");
  out.message_start_time = f.u64("message_start_time");
  out.message_end_time = f.u64("message_end_time");
  out.channel_message_counts = decodeIdMap(f.str("channel_message_counts"));
  return f.result(out.kOpCode, offset);
}

core::Status parseInto(std::string_view content, std::uint64_t offset, Metadata& out) {
  Fields f(content);
  out.name = f.str("name");
  out.metadata = decodeMap(f.str("metadata"));
  return f.result(out.kOpCode, offset);
}

core::Status parseInto(std::string_view content, std::uint64_t offset, MetadataIndex& out) {
  Fields f(content);
  out.offset = f.u64("offset");
  out.length = f.u64("length");
  out.name = f.str("name");
  return f.result(out.kOpCode, offset);
}

core::Status parseInto(std::string_view content, std::uint64_t offset, SummaryOffset& out) {
  Fields f(content);
  out.group_opcode = f.u8("group_opcode");
  out.group_start = f.u64("group_start");
  out.group_length = f.u64("group_length");
  return f.result(out.kOpCode, offset);
}

core::Status parseInto(std::string_view content, std::uint64_t offset, DataEnd& out) {
  Fields f(content);
  out.data_section_crc = f.u32("data_section_crc");
  return f.result(out.kOpCode, offset);
}

}  // namespace heed::net::mcap
