#include "net/mcap/mcap_writer.h"

#include <stdio_ext.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "net/detail/crc32.h"
#include "net/detail/mcap_format.h"
#include "net/detail/zstd_util.h"

namespace heed::net {

namespace m = detail::mcap;

core::Status McapWriterOptions::validate() const {
  if (chunk_size < 1024 || chunk_size > (1u << 30))
    return core::makeError("chunk_size must be between 1 KiB and 1 GiB, got " +
                           std::to_string(chunk_size));
  if (!(chunk_max_duration > 0))
    return core::makeError("chunk_max_duration must be positive (s)");
  if (zstd_level < 0 || zstd_level > 19)
    return core::makeError("zstd_level must be 0 (none) or 1..19, got " +
                           std::to_string(zstd_level));
  return {};
}

struct McapWriter::Impl {
  struct Schema { std::string name, encoding, data; };
  struct Channel {
    std::uint16_t schema_id;
    std::string topic, encoding;
    std::map<std::string, std::string> metadata;
    std::uint32_t sequence = 0;
    std::uint64_t count = 0;
  };
  struct ChunkIndex {
    std::uint64_t start, end, offset, length, index_length, compressed, uncompressed;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };

  McapWriterOptions o;
  std::FILE* f = nullptr;
  bool closed = false;
  std::uint64_t pos = 0;        // bytes written
  std::uint64_t committed = 0;  // end of the last record handed to the OS whole
  std::string failure;          // set by the first failed write: the file ends at `committed`
  std::uint32_t data_crc = 0;   // running CRC of the data section
  std::vector<Schema> schemas;  // id = index + 1
  std::vector<Channel> channels;
  // open chunk
  std::string chunk;
  std::uint64_t chunk_start = 0, chunk_end = 0;
  bool chunk_has_messages = false;
  std::chrono::steady_clock::time_point chunk_opened;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index;
  std::vector<ChunkIndex> chunk_indexes;
  struct MetadataIndex { std::uint64_t offset, length; std::string name; };
  std::vector<MetadataIndex> metadata_indexes;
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

  void schemaRecord(std::string& s, std::uint16_t id) {
    const auto& sc = schemas[id - 1];
    const auto at = m::beginRecord(s, m::kSchema);
    m::put16(s, id);
    m::putStr(s, sc.name);
    m::putStr(s, sc.encoding);
    m::putStr(s, sc.data);
    m::endRecord(s, at);
  }
  void channelRecord(std::string& s, std::uint16_t id) {
    const auto& c = channels[id - 1];
    const auto at = m::beginRecord(s, m::kChannel);
    m::put16(s, id);
    m::put16(s, c.schema_id);
    m::putStr(s, c.topic);
    m::putStr(s, c.encoding);
    m::putMap(s, c.metadata);
    m::endRecord(s, at);
  }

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
    ChunkIndex ci{};
    ci.start = chunk_start;
    ci.end = chunk_end;
    ci.offset = pos;
    ci.uncompressed = chunk.size();
    const std::uint32_t crc = o.chunk_crc ? detail::crc32(0, chunk.data(), chunk.size()) : 0;
    const bool z = o.zstd_level > 0;
    if (z) detail::zstdCompressInto(chunk, o.zstd_level, compressed);
    const std::string& records = z ? compressed : chunk;
    ci.compressed = records.size();
    scratch.clear();
    const auto at = m::beginRecord(scratch, m::kChunk);
    m::put64(scratch, ci.start);
    m::put64(scratch, ci.end);
    m::put64(scratch, ci.uncompressed);
    m::put32(scratch, crc);
    m::putStr(scratch, z ? "zstd" : "");
    m::put64(scratch, records.size());
    const std::uint64_t len = scratch.size() - at - 8 + records.size();
    std::memcpy(scratch.data() + at, &len, 8);
    if (auto st = put(scratch, true); !st) return st;
    if (auto st = put(records, true); !st) return st;
    ci.length = pos - ci.offset;
    const std::uint64_t index_start = pos;
    for (const auto& [ch, entries] : index) {
      ci.index_offsets[ch] = pos;
      scratch.clear();
      const auto a = m::beginRecord(scratch, m::kMessageIndex);
      m::put16(scratch, ch);
      m::put32(scratch, static_cast<std::uint32_t>(entries.size() * 16));
      for (const auto& [t, off] : entries) { m::put64(scratch, t); m::put64(scratch, off); }
      m::endRecord(scratch, a);
      if (auto st = put(scratch, true); !st) return st;
    }
    ci.index_length = pos - index_start;
    chunk_indexes.push_back(std::move(ci));
    chunk.clear();
    index.clear();
    chunk_has_messages = false;
    ++stats.chunks;
    // Hand the bytes to the OS: they survive a kill -9 of this process.
    return commit();
  }

  core::Status writeSummary() {
    std::string s;
    const std::uint64_t summary_start = pos;
    struct Group { std::uint8_t op; std::uint64_t start, length; };
    std::vector<Group> groups;
    auto group = [&](std::uint8_t op, auto&& body) {
      const std::uint64_t start = summary_start + s.size();
      body();
      const std::uint64_t len = summary_start + s.size() - start;
      if (len) groups.push_back({op, start, len});
    };
    group(m::kSchema, [&] {
      for (std::size_t i = 0; i < schemas.size(); ++i)
        schemaRecord(s, static_cast<std::uint16_t>(i + 1));
    });
    group(m::kChannel, [&] {
      for (std::size_t i = 0; i < channels.size(); ++i)
        channelRecord(s, static_cast<std::uint16_t>(i + 1));
    });
    group(m::kStatistics, [&] {
      const auto at = m::beginRecord(s, m::kStatistics);
      m::put64(s, stats.messages);
      m::put16(s, static_cast<std::uint16_t>(schemas.size()));
      m::put32(s, static_cast<std::uint32_t>(channels.size()));
      m::put32(s, 0);
      m::put32(s, static_cast<std::uint32_t>(metadata_indexes.size()));
      m::put32(s, static_cast<std::uint32_t>(chunk_indexes.size()));
      m::put64(s, stats.messages ? t_min : 0);
      m::put64(s, stats.messages ? t_max : 0);
      std::string counts;
      for (std::size_t i = 0; i < channels.size(); ++i) {
        m::put16(counts, static_cast<std::uint16_t>(i + 1));
        m::put64(counts, channels[i].count);
      }
      m::putStr(s, counts);
      m::endRecord(s, at);
    });
    group(m::kChunkIndex, [&] {
      for (const auto& ci : chunk_indexes) {
        const auto at = m::beginRecord(s, m::kChunkIndex);
        m::put64(s, ci.start);
        m::put64(s, ci.end);
        m::put64(s, ci.offset);
        m::put64(s, ci.length);
        std::string offs;
        for (const auto& [ch, off] : ci.index_offsets) { m::put16(offs, ch); m::put64(offs, off); }
        m::putStr(s, offs);
        m::put64(s, ci.index_length);
        m::putStr(s, o.zstd_level > 0 ? "zstd" : "");
        m::put64(s, ci.compressed);
        m::put64(s, ci.uncompressed);
        m::endRecord(s, at);
      }
    });
    group(m::kMetadataIndex, [&] {
      for (const auto& mi : metadata_indexes) {
        const auto at = m::beginRecord(s, m::kMetadataIndex);
        m::put64(s, mi.offset);
        m::put64(s, mi.length);
        m::putStr(s, mi.name);
        m::endRecord(s, at);
      }
    });
    const std::uint64_t offsets_start = summary_start + s.size();
    for (const auto& g : groups) {
      const auto at = m::beginRecord(s, m::kSummaryOffset);
      m::put8(s, g.op);
      m::put64(s, g.start);
      m::put64(s, g.length);
      m::endRecord(s, at);
    }
    m::put8(s, m::kFooter);
    m::put64(s, 8 + 8 + 4);  // the footer's length is fixed; the CRC below covers it
    m::put64(s, summary_start);
    m::put64(s, offsets_start);
    const std::uint32_t crc = detail::crc32(0, s.data(), s.size());
    m::put32(s, crc);
    s.append(m::kMagic, 8);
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
  std::string h(m::kMagic, 8);
  const auto at = m::beginRecord(h, m::kHeader);
  m::putStr(h, options.profile);
  m::putStr(h, options.library);
  m::endRecord(h, at);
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
  s.push_back({name, encoding, std::string(data)});
  const auto id = static_cast<std::uint16_t>(s.size());
  if (!impl_->chunk.empty()) impl_->schemaRecord(impl_->chunk, id);
  return id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
  impl_->channels.push_back({schema_id, topic, message_encoding, metadata});
  const auto id = static_cast<std::uint16_t>(impl_->channels.size());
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
  std::string& c = I.chunk;
  m::put8(c, m::kMessage);
  m::put64(c, 2 + 4 + 8 + 8 + data.size());
  m::put16(c, channel_id);
  m::put32(c, sequence);
  m::put64(c, log_time);
  m::put64(c, publish_time ? publish_time : log_time);
  c.append(data);
  I.index[channel_id].push_back({log_time, offset});
  if (!I.chunk_has_messages) { I.chunk_start = I.chunk_end = log_time; }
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
  const auto at = m::beginRecord(rec, m::kMetadata);
  m::putStr(rec, name);
  m::putMap(rec, values);
  m::endRecord(rec, at);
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
    const auto at = m::beginRecord(de, m::kDataEnd);
    // The CRC covers everything before the DataEnd record.
    m::put32(de, I.data_crc);
    m::endRecord(de, at);
    st = I.put(de, false);
  }
  if (st) st = I.writeSummary();
  if (st && std::fflush(I.f) != 0) st = I.fail("close");
  if (std::fclose(I.f) != 0 && st) st = core::makeError("MCAP close failed: " + std::string(std::strerror(errno)));
  I.f = nullptr;
  return st;
}

McapWriterStats McapWriter::stats() const { return impl_->stats; }

}  // namespace heed::net
