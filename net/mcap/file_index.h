#pragma once
// What the MCAP reader knows of a file before it reads messages: header, channels with their
// schemas, metadata, the chunks (where they are, their time range and message indexes) and
// totals, taken from the summary or, without one, by scanning the data section (then also
// every message's location). Chunks are decompressed on demand. Problems are collected as
// warnings naming their byte offset. Private to net/. Threading: one thread at a time.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "net/mcap/byte_source.h"
#include "net/mcap/mcap_reader.h"
#include "net/mcap/mcap_records.h"

namespace heed::net::mcap {

struct FileIndex {
  static constexpr std::uint64_t kMaxChunk = 1ull << 31;  // refuse chunks claiming > 2 GiB

  struct ChunkEntry {  // a chunk of the file, as its index or the scan found it
    std::uint64_t offset = 0, length = 0, start = 0, end = 0;
    std::uint64_t index_length = 0;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
    bool bad = false;  // failed to load once: skipped from then on
  };
  struct Loc {  // where a message is
    std::uint64_t time;
    std::uint32_t chunk;
    std::uint32_t offset;  // within the uncompressed records (chunks ≤ 2 GiB)
    std::uint16_t channel;
  };
  // What a summary's Statistics record says.
  struct SummaryTotals {
    std::map<std::uint16_t, std::uint64_t> counts;
    bool stats = false;
  };

  std::unique_ptr<ByteSource> src;
  std::uint64_t size = 0;
  std::string library;
  bool summary = false;
  std::vector<McapChannelInfo> channel_list;
  std::map<std::uint16_t, std::size_t> channel_at;  // id → index in channel_list
  std::map<std::uint16_t, Schema> schemas;
  std::vector<ChunkEntry> chunks;
  std::vector<Loc> scanned;  // every message location, when the file was scanned
  std::uint64_t t0 = 0, t1 = 0, count = 0;
  std::vector<std::string> warnings;
  std::map<std::string, std::map<std::string, std::string>> metadata;
  std::string raw;  // a chunk record as read, before decompression

  void warn(std::string w);
  bool readAt(std::uint64_t off, std::uint64_t n, std::string& out);

  // Schemas, channels, metadata: the first of each id wins (metadata: the last of a name).
  void addSchema(Schema s);
  void addChannel(Channel c);
  void addMetadata(Metadata m);
  void addDefinition(std::uint8_t opcode, std::string_view content);
  void resolveSchemas();  // copies each channel's schema into its McapChannelInfo

  // Decompresses chunk i into `out` and checks its CRC. Marks it bad on failure.
  bool loadChunk(std::size_t i, std::string& out);
  void parseChunkRecords(std::size_t i, const std::string& records, std::vector<Loc>* out);

  void readHeader();
  std::optional<Footer> readFooter();
  std::optional<std::string> readSummaryBytes(const Footer& f, std::uint64_t footer_at);
  void addMetadataAt(const MetadataIndex& mi);
  void addChunkIndex(const ChunkIndex& ci);
  void addSummaryRecord(const RecordView& rec, SummaryTotals& totals);
  bool readSummary();  // false: no usable summary, scan instead

  bool scanRecord(std::uint8_t opcode, std::uint64_t pos, std::uint64_t len, std::size_t& good);
  void scan();
};

}  // namespace heed::net::mcap
