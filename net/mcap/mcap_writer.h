#pragma once
// Writes MCAP files (https://mcap.dev/spec): zstd-compressed chunks with message indexes, a
// summary (schemas, channels, statistics, chunk indexes) and summary offsets. A chunk is
// closed when it reaches chunk_size bytes or is chunk_max_duration old, and is handed to the
// OS at once, so a killed process loses at most the open chunk.
// Threading: one thread at a time (the recorder thread owns it).
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "core/common/result.h"

namespace heed::net {

struct McapWriterOptions {
  std::string profile;  // "" (no well-known profile fits protobuf)
  std::string library = "heed";
  std::size_t chunk_size = 4u << 20;  // bytes of uncompressed records per chunk
  double chunk_max_duration = 1.0;    // s of wall time before a chunk is closed
  int zstd_level = 1;                 // 0 = uncompressed chunks, 1..19
  bool chunk_crc = true;              // CRC32 of each chunk's records
  core::Status validate() const;
};

struct McapWriterStats {
  std::uint64_t messages = 0;
  std::uint64_t message_bytes = 0;  // bytes of message data written
  std::uint64_t chunks = 0;
  std::uint64_t file_bytes = 0;  // bytes written to the file so far
};

class McapWriter {
 public:
  static core::Result<std::unique_ptr<McapWriter>> open(const std::string& path,
                                                        const McapWriterOptions& options = {});
  ~McapWriter();  // closes (summary + footer) if not closed yet
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Returns the schema id (1, 2, ...); the same (name, encoding, data) gives the same id.
  std::uint16_t addSchema(const std::string& name, const std::string& encoding,
                          std::string_view data);
  // schema_id 0 = no schema. Returns the channel id.
  std::uint16_t addChannel(std::uint16_t schema_id, const std::string& topic,
                           const std::string& message_encoding,
                           const std::map<std::string, std::string>& metadata = {});
  // Times in ns. publish_time 0 = log_time. sequence 0 = per-channel counter.
  core::Status write(std::uint16_t channel_id, std::uint64_t log_time, std::string_view data,
                     std::uint64_t publish_time = 0, std::uint32_t sequence = 0);
  // A Metadata record (between chunks; indexed in the summary), e.g. the run's settings.
  core::Status writeMetadata(const std::string& name,
                             const std::map<std::string, std::string>& values);
  // Closes the open chunk if it is older than chunk_max_duration (call from an idle loop).
  core::Status flushIfDue();
  core::Status flush();  // closes the open chunk now
  core::Status close();  // writes the summary and the footer; idempotent
  McapWriterStats stats() const;

 private:
  McapWriter();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heed::net
