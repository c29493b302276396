#pragma once
// Reads MCAP files: channels, time range and message counts from the summary; messages in
// log-time order, optionally from a start time (found via the chunk and message indexes) and
// for some topics only. A file without a summary (cut off while recording) is scanned and
// read up to its last complete chunk, with a warning. Damaged chunks (CRC mismatch,
// truncated or malformed records) are reported with their file offset and skipped.
// Threading: one thread at a time.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"

namespace heed::net {

struct McapChannelInfo {
  std::uint16_t id = 0;
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
  std::uint16_t schema_id = 0;
  std::string schema_name;      // e.g. "heed.v1.Perception"
  std::string schema_encoding;  // e.g. "protobuf"
  std::string schema_data;      // e.g. a serialised FileDescriptorSet
  std::uint64_t message_count = 0;
};

struct McapMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;      // ns
  std::uint64_t publish_time = 0;  // ns
  std::string_view data;           // valid until the next call on the reader
};

struct McapReadOptions {
  std::uint64_t start_time = 0;     // ns, inclusive
  std::uint64_t end_time = ~0ull;   // ns, inclusive
  std::vector<std::string> topics;  // empty = all
};

class McapReader {
 public:
  static core::Result<std::unique_ptr<McapReader>> open(const std::string& path);
  // The same from a file's bytes held in memory; `name` is used in messages.
  static core::Result<std::unique_ptr<McapReader>> openBytes(std::string bytes,
                                                             const std::string& name = "<memory>");
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  const std::vector<McapChannelInfo>& channels() const;
  const McapChannelInfo* channel(std::uint16_t id) const;
  const McapChannelInfo* channelByTopic(const std::string& topic) const;
  std::uint64_t startTime() const;  // ns, earliest log_time, 0 if no messages
  std::uint64_t endTime() const;    // ns, latest log_time
  std::uint64_t messageCount() const;
  bool hasSummary() const;      // false: the file was scanned (e.g. cut off)
  std::string library() const;  // Header.library of the writer
  // Metadata records by name (e.g. the settings of the run that was recorded).
  const std::map<std::string, std::map<std::string, std::string>>& metadata() const;
  // Problems met so far, each with its byte offset ("chunk at offset 1234: CRC mismatch ...").
  const std::vector<std::string>& warnings() const;

  // Selects the messages to iterate (log-time order; ties in file order) and rewinds.
  void select(const McapReadOptions& options);
  // Next selected message, or nullopt at the end. Damaged chunks are skipped with a warning.
  std::optional<McapMessage> next();
  // Moves the iteration to the first selected message with log_time >= t (ns).
  void seek(std::uint64_t t);
  std::size_t selectedCount() const;  // messages selected (known from the indexes)

 private:
  McapReader();
  core::Status readStructure(const std::string& name);  // header, summary or scan
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heed::net
