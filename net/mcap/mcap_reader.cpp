#include "net/mcap/mcap_reader.h"

#include <algorithm>
#include <cstring>
#include <set>

#include "net/mcap/file_index.h"

namespace heed::net {

namespace {
namespace d = detail::mcap;
using mcap::FileIndex;
using mcap::OpCode;

std::string at(std::uint64_t off) { return "offset " + std::to_string(off); }
constexpr std::uint8_t op(OpCode c) { return static_cast<std::uint8_t>(c); }
}  // namespace

// The file's index, and the selected messages' locations in log-time order.
struct McapReader::Impl {
  using Loc = FileIndex::Loc;
  FileIndex file;
  std::vector<Loc> locs;
  std::size_t cursor = 0;
  long cached = -1;  // the chunk held decompressed in `cache`
  std::string cache;

  struct Selection {
    std::set<std::uint16_t> channels;
    std::uint64_t start = 0, end = 0;
    bool keeps(const Loc& l) const {
      return channels.count(l.channel) && l.time >= start && l.time <= end;
    }
  };

  // Adds chunk i's selected messages to locs: from its message indexes, else by reading it.
  void selectInChunk(std::size_t i, const Selection& sel) {
    const FileIndex::ChunkEntry& ck = file.chunks[i];
    if (ck.end < sel.start || ck.start > sel.end || ck.bad) return;
    bool any = false;
    for (const auto& [ch, off] : ck.index_offsets) any = any || sel.channels.count(ch);
    if (!any && !ck.index_offsets.empty()) return;
    std::string buf;
    if (ck.index_offsets.empty() || !file.readAt(ck.offset + ck.length, ck.index_length, buf)) {
      // No usable message index: find the messages by reading the chunk itself.
      std::vector<Loc> found;
      std::string rec;
      if (file.loadChunk(i, rec)) file.parseChunkRecords(i, rec, &found);
      for (const auto& l : found)
        if (sel.keeps(l)) locs.push_back(l);
      return;
    }
    d::Cursor c{buf};
    while (c.left() > 0) {
      const auto rec = mcap::readRecord(c);
      if (!rec) {
        file.warn("message index after chunk at " + at(ck.offset) + " is truncated");
        break;
      }
      if (rec->opcode != op(OpCode::MessageIndex)) continue;
      const auto index = mcap::parse<mcap::MessageIndex>(rec->content);
      if (!index) continue;
      for (const auto& [t, off] : index->records) {
        Loc l{t, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(off), index->channel_id};
        if (off < FileIndex::kMaxChunk && sel.keeps(l)) locs.push_back(l);
      }
    }
  }

  void select(const McapReadOptions& o) {
    Selection sel{{}, o.start_time, o.end_time};
    for (const auto& ch : file.channel_list)
      if (o.topics.empty() ||
          std::find(o.topics.begin(), o.topics.end(), ch.topic) != o.topics.end())
        sel.channels.insert(ch.id);
    locs.clear();
    cursor = 0;
    if (!file.summary) {
      for (const auto& l : file.scanned)
        if (sel.keeps(l)) locs.push_back(l);
      return;
    }
    for (std::size_t i = 0; i < file.chunks.size(); ++i) selectInChunk(i, sel);
    std::stable_sort(locs.begin(), locs.end(), [](const Loc& a, const Loc& b) {
      return a.time != b.time ? a.time < b.time
                              : (a.chunk != b.chunk ? a.chunk < b.chunk : a.offset < b.offset);
    });
  }

  std::optional<McapMessage> next() {
    while (cursor < locs.size()) {
      const Loc l = locs[cursor++];
      if (file.chunks[l.chunk].bad) continue;
      if (cached != static_cast<long>(l.chunk)) {
        cached = -1;
        if (!file.loadChunk(l.chunk, cache)) continue;
        cached = static_cast<long>(l.chunk);
      }
      d::Cursor c{cache};
      c.pos = l.offset;
      const auto rec = mcap::readRecord(c);
      std::optional<mcap::Message> m;
      if (rec && rec->opcode == op(OpCode::Message))
        if (auto parsed = mcap::parse<mcap::Message>(rec->content)) m = *parsed;
      if (!m || m->channel_id != l.channel) {
        file.warn("chunk at " + at(file.chunks[l.chunk].offset) + ": no valid message at " +
                  std::to_string(l.offset) + " of its data (bad message index); skipped");
        continue;
      }
      return McapMessage{m->channel_id, m->sequence, m->log_time, m->publish_time, m->data};
    }
    return std::nullopt;
  }
};

McapReader::McapReader() : impl_(std::make_unique<Impl>()) {}
McapReader::~McapReader() = default;

core::Result<std::unique_ptr<McapReader>> McapReader::open(const std::string& path) {
  auto src = mcap::openFileSource(path);
  if (!src) return src.error();
  std::unique_ptr<McapReader> r(new McapReader());
  r->impl_->file.src = std::move(*src);
  r->impl_->file.size = r->impl_->file.src->size();
  if (auto s = r->readStructure(path); !s) return s.error();
  return r;
}

core::Result<std::unique_ptr<McapReader>> McapReader::openBytes(std::string bytes,
                                                                const std::string& name) {
  std::unique_ptr<McapReader> r(new McapReader());
  r->impl_->file.src = mcap::memorySource(std::move(bytes));
  r->impl_->file.size = r->impl_->file.src->size();
  if (auto s = r->readStructure(name); !s) return s.error();
  return r;
}

core::Status McapReader::readStructure(const std::string& name) {
  auto& I = impl_->file;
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

const std::vector<McapChannelInfo>& McapReader::channels() const {
  return impl_->file.channel_list;
}
const McapChannelInfo* McapReader::channel(std::uint16_t id) const {
  auto it = impl_->file.channel_at.find(id);
  return it == impl_->file.channel_at.end() ? nullptr : &impl_->file.channel_list[it->second];
}
const McapChannelInfo* McapReader::channelByTopic(const std::string& topic) const {
  for (const auto& c : impl_->file.channel_list)
    if (c.topic == topic) return &c;
  return nullptr;
}
std::uint64_t McapReader::startTime() const { return impl_->file.t0; }
std::uint64_t McapReader::endTime() const { return impl_->file.t1; }
std::uint64_t McapReader::messageCount() const { return impl_->file.count; }
bool McapReader::hasSummary() const { return impl_->file.summary; }
std::string McapReader::library() const { return impl_->file.library; }
const std::map<std::string, std::map<std::string, std::string>>& McapReader::metadata() const {
  return impl_->file.metadata;
}
const std::vector<std::string>& McapReader::warnings() const { return impl_->file.warnings; }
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
