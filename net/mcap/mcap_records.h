#pragma once
// One struct per MCAP record (https://mcap.dev/spec), each with a write (appends the whole
// record: opcode, length, content) and a parse (of the record's content, as framed by
// readRecord). The reader and the writer both go through these, so the layout is spelled
// once. Private to net/. Pure functions: thread-safe.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/common/result.h"
#include "net/detail/mcap_format.h"

namespace heed::net::mcap {

using detail::mcap::OpCode;

// A record's kind for messages: "chunk record", "record (opcode 42)".
std::string recordName(std::uint8_t opcode);

using KeyValueMap = std::map<std::string, std::string>;

struct Header {
  static constexpr OpCode kOpCode = OpCode::Header;
  std::string profile;
  std::string library;
  bool operator==(const Header&) const = default;
};

struct Footer {
  static constexpr OpCode kOpCode = OpCode::Footer;
  static constexpr std::uint64_t kContentLength = 8 + 8 + 4;
  std::uint64_t summary_start = 0;  // 0: no summary section
  std::uint64_t summary_offset_start = 0;
  std::uint32_t summary_crc = 0;  // over the summary up to and including this record's start
  bool operator==(const Footer&) const = default;
};

struct Schema {
  static constexpr OpCode kOpCode = OpCode::Schema;
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::string data;
  bool operator==(const Schema&) const = default;
};

struct Channel {
  static constexpr OpCode kOpCode = OpCode::Channel;
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  KeyValueMap metadata;
  bool operator==(const Channel&) const = default;
};

struct Message {
  static constexpr OpCode kOpCode = OpCode::Message;
  static constexpr std::uint64_t kFixedLength = 2 + 4 + 8 + 8;  // before the data
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
  std::string_view data;  // a view into the parsed bytes
  bool operator==(const Message&) const = default;
};

struct Chunk {
  static constexpr OpCode kOpCode = OpCode::Chunk;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;  // 0: not computed
  std::string compression;             // "", "zstd" or "lz4"
  std::string_view records;            // compressed; a view into the parsed bytes
  bool operator==(const Chunk&) const = default;
};

struct MessageIndex {
  static constexpr OpCode kOpCode = OpCode::MessageIndex;
  std::uint16_t channel_id = 0;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> records;  // (log_time, offset in chunk)
  bool operator==(const MessageIndex&) const = default;
};

struct ChunkIndex {
  static constexpr OpCode kOpCode = OpCode::ChunkIndex;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;
  std::uint64_t chunk_length = 0;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  // channel id → file offset
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
  bool operator==(const ChunkIndex&) const = default;
};

struct Attachment {
  static constexpr OpCode kOpCode = OpCode::Attachment;
  std::uint64_t log_time = 0;
  std::uint64_t create_time = 0;
  std::string name;
  std::string media_type;
  std::string_view data;  // a view into the parsed bytes
  std::uint32_t crc = 0;  // over the fields before it; 0: not computed
  bool operator==(const Attachment&) const = default;
};

struct AttachmentIndex {
  static constexpr OpCode kOpCode = OpCode::AttachmentIndex;
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::uint64_t log_time = 0;
  std::uint64_t create_time = 0;
  std::uint64_t data_size = 0;
  std::string name;
  std::string media_type;
  bool operator==(const AttachmentIndex&) const = default;
};

struct Statistics {
  static constexpr OpCode kOpCode = OpCode::Statistics;
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
  bool operator==(const Statistics&) const = default;
};

struct Metadata {
  static constexpr OpCode kOpCode = OpCode::Metadata;
  std::string name;
  KeyValueMap metadata;
  bool operator==(const Metadata&) const = default;
};

struct MetadataIndex {
  static constexpr OpCode kOpCode = OpCode::MetadataIndex;
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::string name;
  bool operator==(const MetadataIndex&) const = default;
};

struct SummaryOffset {
  static constexpr OpCode kOpCode = OpCode::SummaryOffset;
  std::uint8_t group_opcode = 0;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
  bool operator==(const SummaryOffset&) const = default;
};

struct DataEnd {
  static constexpr OpCode kOpCode = OpCode::DataEnd;
  std::uint32_t data_section_crc = 0;  // 0: not computed
  bool operator==(const DataEnd&) const = default;
};

// Appends the whole record (opcode, length, content) to `out`.
void write(std::string& out, const Header& r);
void write(std::string& out, const Footer& r);
void write(std::string& out, const Schema& r);
void write(std::string& out, const Channel& r);
void write(std::string& out, const Message& r);
void write(std::string& out, const Chunk& r);
void write(std::string& out, const MessageIndex& r);
void write(std::string& out, const ChunkIndex& r);
void write(std::string& out, const Attachment& r);
void write(std::string& out, const AttachmentIndex& r);
void write(std::string& out, const Statistics& r);
void write(std::string& out, const Metadata& r);
void write(std::string& out, const MetadataIndex& r);
void write(std::string& out, const SummaryOffset& r);
void write(std::string& out, const DataEnd& r);
// A chunk record up to its records (which the caller appends): saves copying them.
void writeChunkHead(std::string& out, const Chunk& r);

// Parses a record's content; `offset` is where the record starts (its opcode), used in the
// error ("schema record at offset 1234: truncated (ends inside 'name')"). Fields past the
// last one the spec names are ignored (later versions may append some). In maps and index
// lists, entries after a damaged one are dropped and the record kept.
core::Status parseInto(std::string_view content, std::uint64_t offset, Header& out);
core::Status parseInto(std::string_view content, std::uint64_t offset, Footer& out);
core::Status parseInto(std::string_view content, std::uint64_t offset, Schema& out);
core::Status parseInto(std::string_view content, std::uint64_t offset, Channel& out);
core::Status parseInto(std::string_view content, std::uint64_t offset, Message& out);
core::Status parseInto(std::string_view content, std::uint64_t offset, Chunk& out);
core::Status parseInto(std::string_view content, std::uint64_t offset, MessageIndex& out);
core::Status parseInto(std::string_view content, std::uint64_t offset, ChunkIndex& out);
core::Status parseInto(std::string_view content, std::uint64_t offset, Attachment& out);
core::Status parseInto(std::string_view content, std::uint64_t offset, AttachmentIndex& out);
core::Status parseInto(std::string_view content, std::uint64_t offset, Statistics& out);
core::Status parseInto(std::string_view content, std::uint64_t offset, Metadata& out);
core::Status parseInto(std::string_view content, std::uint64_t offset, MetadataIndex& out);
core::Status parseInto(std::string_view content, std::uint64_t offset, SummaryOffset& out);
core::Status parseInto(std::string_view content, std::uint64_t offset, DataEnd& out);

template <typename R>
core::Result<R> parse(std::string_view content, std::uint64_t offset = 0) {
  R r;
  if (auto st = parseInto(content, offset, r); !st) return st.error();
  return r;
}

// One record as framed in the file: its opcode, where it starts, and its content.
struct RecordView {
  std::uint8_t opcode = 0;
  std::uint64_t offset = 0;
  std::string_view content;
};
// The record at c.pos (base = the file offset of c's first byte); advances c past it.
// nullopt, with c.ok false, when the bytes end inside the record.
std::optional<RecordView> readRecord(detail::mcap::Cursor& c, std::uint64_t base = 0);

// Parses `bytes` as exactly one whole record of type R (opcode and length checked).
template <typename R>
core::Result<R> parseRecord(std::string_view bytes, std::uint64_t offset = 0) {
  detail::mcap::Cursor c{bytes};
  const auto rec = readRecord(c, offset);
  if (!rec || rec->opcode != static_cast<std::uint8_t>(R::kOpCode) || c.left() != 0)
    return core::makeError(recordName(static_cast<std::uint8_t>(R::kOpCode)) + " at offset " +
                           std::to_string(offset) + ": not a whole record of that kind");
  return parse<R>(rec->content, offset);
}

}  // namespace heed::net::mcap
