#pragma once
// A fixed recording exercising every record the writer emits (header, schemas, channels with
// and without metadata and schema, messages out of time order, explicit sequence and publish
// time, a channel added inside an open chunk, metadata between chunks, size-closed and
// flushed chunks, summary, summary offsets, footer). Its bytes are checked in as
// tests/net/data/writer_golden.mcap: the writer must keep producing them exactly.
#include <string>

#include "net/mcap/mcap_writer.h"

namespace heed::net::testing {

inline McapWriterOptions goldenOptions() {
  McapWriterOptions o;
  o.library = "heed-golden";
  o.chunk_size = 1024;
  o.chunk_max_duration = 1e9;  // chunks close on size or flush only: no wall-clock effect
  o.zstd_level = 0;            // uncompressed, so the bytes do not depend on libzstd
  return o;
}

inline core::Status writeGolden(const std::string& path, McapWriterOptions o = goldenOptions()) {
  auto w = McapWriter::open(path, o);
  if (!w) return w.error();
  McapWriter& m = **w;
  const auto s1 = m.addSchema("heed.v1.Tracks", "protobuf", std::string("\x0a\x03\x66\x6f\x6f", 5));
  const auto s2 = m.addSchema("heed.v1.Log", "jsonschema", "{}");
  const auto a = m.addChannel(s1, "/tracks", "protobuf", {{"rate", "15"}, {"frame", "odom"}});
  const auto b = m.addChannel(0, "/raw", "");
  for (int i = 0; i < 40; ++i) {
    const std::string data(static_cast<std::size_t>(10 + i * 3), static_cast<char>('a' + i % 26));
    const std::uint64_t t = 1'000'000'000ull + static_cast<std::uint64_t>((i * 37) % 40) * 1000;
    if (auto st = m.write(i % 3 ? a : b, t, data, i % 5 ? 0 : t + 7, i % 7 ? 0 : 100 + i); !st)
      return st;
  }
  const auto c = m.addChannel(s2, "/log", "json");
  if (auto st = m.write(c, 2'000'000'000ull, "{\"x\":1}"); !st) return st;
  if (auto st = m.writeMetadata("run", {{"seed", "7"}, {"scenario", "interest"}}); !st) return st;
  if (auto st = m.write(a, 3'000'000'000ull, "after metadata"); !st) return st;
  if (auto st = m.flush(); !st) return st;
  if (auto st = m.writeMetadata("empty", {}); !st) return st;
  if (auto st = m.write(c, 500, "early"); !st) return st;
  return m.close();
}

}  // namespace heed::net::testing
