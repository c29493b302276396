#include "net/mcap/mcap_writer.h"

#include <stdio_ext.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "net/detail/crc32.h"
#include "net/detail/zstd_util.h"
#include "net/mcap/mcap_records.h"

namespace heed::net {

namespace {
using mcap::OpCode;
}  // namespace

core::Status McapWriterOptions::validate() const {
  if (chunk_size < 1024 || chunk_size > (1u << 30))
    return core::makeError("chunk_size must be between 1 KiB and 1 GiB, got " +
                           std::to_string(chunk_size));
  if (!(chunk_max_duration > 0)) return core::makeError("chunk_max_duration must be positive (s)");
  if (zstd_level < 0 || zstd_level > 19)
    return core::makeError("zstd_level must be 0 (none) or 1..19, got " +
                           std::to_string(zstd_level));
  return {};
}

struct McapWriter::Impl {
  struct Channel {
    mcap::Channel record;
    std::uint32_t sequence = 0;
    std::uint64_t count = 0;
  };

  McapWriterOptions o;
  std::FILE* f = nullptr;
  bool closed = false;
  std::uint64_t pos = 0;              // bytes written
  std::uint64_t committed = 0;        // end of the last record handed to the OS whole
  std::string failure;                // set by the first failed write: the file ends at `committed`
  std::uint32_t data_crc = 0;         // running CRC of the data section
  std::vector<mcap::Schema> schemas;  // id = index + 1
  std::vector<Channel> channels;
  // open chunk
  std::string chunk;
  std::uint64_t chunk_start = 0, chunk_end = 0;
  bool chunk_has_messages = false;
  std::chrono::steady_clock::time_point chunk_opened;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index;
  std::vector<mcap::ChunkIndex> chunk_indexes;
  std::vector<mcap::MetadataIndex> metadata_indexes;
  std::string scratch, compressed;
  McapWriterStats stats;
  std::uint64_t t_min = ~0ull, t_max = 0;

  core::Status put(std::string_view bytes, bool data_section) {
    if (!failure.empty()) return core::makeError(failure);
    if (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) return fail("write");
    if (data_section) data_crc = detail::crc32(data_crc, bytes.data(), bytes.size());
    pos += bytes.size();
    stats.file_bytes = pos;
    return {};
  }

  // The disk is full (or the file size limit reached): the bytes not yet on disk are dropped
  // and the file is cut back to its last whole record, so that what was written before reads
  // back (by scanning, as a recording cut off). Every later write returns this error at once.
  core::Status fail(const char* what) {
    const int err = errno;
    failure = "recording stopped: MCAP " + std::string(what) + " failed at offset " +
              std::to_string(pos) + " (" + std::strerror(err) + "); the file keeps the " +
              std::to_string(committed) + " bytes written before";
    __fpurge(f);
    if (::ftruncate(::fileno(f), static_cast<off_t>(committed)) != 0)
      failure += " (and could not be cut back to them: " + std::string(std::strerror(errno)) + ")";
    pos = committed;
    chunk.clear();
    index.clear();
    chunk_has_messages = false;
    return core::makeError(failure);
  }
  core::Status commit() {
    if (std::fflush(f) != 0) return fail("flush");
    committed = pos;
    return {};
  }

  void schemaRecord(std::string& s, std::uint16_t id) { mcap::write(s, schemas[id - 1]); }
  void channelRecord(std::string& s, std::uint16_t id) { mcap::write(s, channels[id - 1].record); }

  void openChunkIfNeeded() {
    if (!chunk.empty()) return;
    chunk_opened = std::chrono::steady_clock::now();
    // Every chunk repeats the schemas and channels so that any chunk can be decoded alone
    // (a file cut before its summary is still readable chunk by chunk).
    for (std::size_t i = 0; i < schemas.size(); ++i)
      schemaRecord(chunk, static_cast<std::uint16_t>(i + 1));
    for (std::size_t i = 0; i < channels.size(); ++i)
      channelRecord(chunk, static_cast<std::uint16_t>(i + 1));
  }

  core::Status flushChunk() {
    if (!chunk_has_messages) return {};
    mcap::ChunkIndex ci;
    ci.message_start_time = chunk_start;
    ci.message_end_time = chunk_end;
    ci.chunk_start_offset = pos;
    ci.uncompressed_size = chunk.size();
    ci.compression = o.zstd_level > 0 ? "zstd" : "";
    if (o.zstd_level > 0) detail::zstdCompressInto(chunk, o.zstd_level, compressed);
    mcap::Chunk ck;
    ck.message_start_time = chunk_start;
    ck.message_end_time = chunk_end;
    ck.uncompressed_size = chunk.size();
    ck.uncompressed_crc = o.chunk_crc ? detail::crc32(0, chunk.data(), chunk.size()) : 0;
    ck.compression = ci.compression;
    ck.records = o.zstd_level > 0 ? std::string_view(compressed) : std::string_view(chunk);
    ci.compressed_size = ck.records.size();
    scratch.clear();
    mcap::writeChunkHead(scratch, ck);
    if (auto st = put(scratch, true); !st) return st;
    if (auto st = put(ck.records, true); !st) return st;
    ci.chunk_length = pos - ci.chunk_start_offset;
    if (auto st = writeMessageIndexes(ci); !st) return st;
    chunk_indexes.push_back(std::move(ci));
    chunk.clear();
    index.clear();
    chunk_has_messages = false;
    ++stats.chunks;
    // Hand the bytes to the OS: they survive a kill -9 of this process.
    return commit();
  }

  // One MessageIndex record per channel after the chunk; their offsets go in its index.
  core::Status writeMessageIndexes(mcap::ChunkIndex& ci) {
    const std::uint64_t index_start = pos;
    for (auto& [ch, entries] : index) {
      ci.message_index_offsets[ch] = pos;
      scratch.clear();
      mcap::write(scratch, mcap::MessageIndex{ch, std::move(entries)});
      if (auto st = put(scratch, true); !st) return st;
    }
    ci.message_index_length = pos - index_start;
    return {};
  }

  mcap::Statistics statistics() const {
    mcap::Statistics st;
    st.message_count = stats.messages;
    st.schema_count = static_cast<std::uint16_t>(schemas.size());
    st.channel_count = static_cast<std::uint32_t>(channels.size());
    st.metadata_count = static_cast<std::uint32_t>(metadata_indexes.size());
    st.chunk_count = static_cast<std::uint32_t>(chunk_indexes.size());
    st.message_start_time = stats.messages ? t_min : 0;
    st.message_end_time = stats.messages ? t_max : 0;
    for (std::size_t i = 0; i < channels.size(); ++i)
      st.channel_message_counts[static_cast<std::uint16_t>(i + 1)] = channels[i].count;
    return st;
  }

  // Summary (one group per record kind, each indexed by a SummaryOffset), footer, magic.
  core::Status writeSummary() {
    std::string s;
    const std::uint64_t summary_start = pos;
    std::vector<mcap::SummaryOffset> groups;
    auto group = [&](OpCode op, auto&& body) {
      const std::uint64_t start = summary_start + s.size();
      body();
      const std::uint64_t len = summary_start + s.size() - start;
      if (len) groups.push_back({static_cast<std::uint8_t>(op), start, len});
    };
    group(OpCode::Schema, [&] {
      for (const auto& sc : schemas) mcap::write(s, sc);
    });
    group(OpCode::Channel, [&] {
      for (const auto& ch : channels) mcap::write(s, ch.record);
    });
    group(OpCode::Statistics, [&] { mcap::write(s, statistics()); });
    group(OpCode::ChunkIndex, [&] {
      for (const auto& ci : chunk_indexes) mcap::write(s, ci);
    });
    group(OpCode::MetadataIndex, [&] {
      for (const auto& mi : metadata_indexes) mcap::write(s, mi);
    });
    const std::uint64_t offsets_start = summary_start + s.size();
    for (const auto& g : groups) mcap::write(s, g);
    // The footer's CRC covers the summary and the footer up to the CRC itself.
    mcap::write(s, mcap::Footer{summary_start, offsets_start, 0});
    const std::uint32_t crc = detail::crc32(0, s.data(), s.size() - 4);
    std::memcpy(s.data() + s.size() - 4, &crc, 4);
    s.append(detail::mcap::kMagic, 8);
    return put(s, false);
  }
};

McapWriter::McapWriter() : impl_(std::make_unique<Impl>()) {}

McapWriter::~McapWriter() { (void)close(); }

core::Result<std::unique_ptr<McapWriter>> McapWriter::open(const std::string& path,
                                                           const McapWriterOptions& options) {
  if (auto st = options.validate(); !st) return core::makeError("MCAP writer: " + st.message());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return core::makeError("cannot create " + path + ": " + std::strerror(errno));
  std::unique_ptr<McapWriter> w(new McapWriter());
  w->impl_->o = options;
  w->impl_->f = f;
  std::string h(detail::mcap::kMagic, 8);
  mcap::write(h, mcap::Header{options.profile, options.library});
  if (auto st = w->impl_->put(h, true); !st) return st.error();
  if (auto st = w->impl_->commit(); !st) return st.error();
  return w;
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& encoding,
                                    std::string_view data) {
  auto& s = impl_->schemas;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i].name == name && s[i].encoding == encoding && s[i].data == data)
      return static_cast<std::uint16_t>(i + 1);
  const auto id = static_cast<std::uint16_t>(s.size() + 1);
  s.push_back({id, name, encoding, std::string(data)});
  if (!impl_->chunk.empty()) impl_->schemaRecord(impl_->chunk, id);
  return id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
  const auto id = static_cast<std::uint16_t>(impl_->channels.size() + 1);
  impl_->channels.push_back({mcap::Channel{id, schema_id, topic, message_encoding, metadata}});
  if (!impl_->chunk.empty()) impl_->channelRecord(impl_->chunk, id);
  return id;
}

core::Status McapWriter::write(std::uint16_t channel_id, std::uint64_t log_time,
                               std::string_view data, std::uint64_t publish_time,
                               std::uint32_t sequence) {
  auto& I = *impl_;
  if (I.closed) return core::makeError("MCAP writer is closed");
  if (!I.failure.empty()) return core::makeError(I.failure);
  if (channel_id == 0 || channel_id > I.channels.size())
    return core::makeError("MCAP write to unknown channel " + std::to_string(channel_id));
  I.openChunkIfNeeded();
  auto& ch = I.channels[channel_id - 1];
  if (!sequence) sequence = ++ch.sequence;
  const std::uint64_t offset = I.chunk.size();
  mcap::write(I.chunk, mcap::Message{channel_id, sequence, log_time,
                                     publish_time ? publish_time : log_time, data});
  I.index[channel_id].push_back({log_time, offset});
  if (!I.chunk_has_messages) {
    I.chunk_start = I.chunk_end = log_time;
  }
  I.chunk_start = std::min(I.chunk_start, log_time);
  I.chunk_end = std::max(I.chunk_end, log_time);
  I.chunk_has_messages = true;
  I.t_min = std::min(I.t_min, log_time);
  I.t_max = std::max(I.t_max, log_time);
  ++ch.count;
  ++I.stats.messages;
  I.stats.message_bytes += data.size();
  if (I.chunk.size() >= I.o.chunk_size) return I.flushChunk();
  return flushIfDue();
}

core::Status McapWriter::writeMetadata(const std::string& name,
                                       const std::map<std::string, std::string>& values) {
  auto& I = *impl_;
  if (I.closed) return core::makeError("MCAP writer is closed");
  if (auto st = I.flushChunk(); !st) return st;  // metadata may not sit inside a chunk
  std::string rec;
  mcap::write(rec, mcap::Metadata{name, values});
  const std::uint64_t offset = I.pos;
  if (auto st = I.put(rec, true); !st) return st;
  I.metadata_indexes.push_back({offset, rec.size(), name});
  return I.commit();
}

core::Status McapWriter::flushIfDue() {
  auto& I = *impl_;
  if (I.closed || !I.chunk_has_messages) return {};
  const double age =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - I.chunk_opened).count();
  if (age >= I.o.chunk_max_duration) return I.flushChunk();
  return {};
}

core::Status McapWriter::flush() {
  if (impl_->closed) return {};
  return impl_->flushChunk();
}

core::Status McapWriter::close() {
  auto& I = *impl_;
  if (I.closed || !I.f) return {};
  I.closed = true;
  if (!I.failure.empty()) {  // no summary after a failed write: the reader scans the file
    std::fclose(I.f);
    I.f = nullptr;
    return core::makeError(I.failure);
  }
  core::Status st = I.flushChunk();
  if (st) {
    std::string de;
    // The CRC covers everything before the DataEnd record.
    mcap::write(de, mcap::DataEnd{I.data_crc});
    st = I.put(de, false);
  }
  if (st) st = I.writeSummary();
  if (st && std::fflush(I.f) != 0) st = I.fail("close");
  if (std::fclose(I.f) != 0 && st)
    st = core::makeError("MCAP close failed: " + std::string(std::strerror(errno)));
  I.f = nullptr;
  return st;
}

McapWriterStats McapWriter::stats() const { return impl_->stats; }

}  // namespace heed::net
