// The MCAP reader (recordings someone mails): the summary and its chunk and message indexes
// when the footer points at one, else the scan of the data section; chunk decompression and
// CRC; selection by topic and time, seeking, and every message's bytes.
#include "fuzz_input.h"
#include "net/mcap/mcap_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace net = heed::net;
  auto reader = net::McapReader::openBytes(heed::fuzz::text(data, size), "fuzz.mcap");
  if (!reader) return 0;
  net::McapReader& r = **reader;
  std::size_t bytes = 0;
  while (auto m = r.next()) bytes += m->data.size();
  for (const auto& ch : r.channels()) {
    (void)r.channel(ch.id);
    (void)r.channelByTopic(ch.topic);
    net::McapReadOptions o;
    o.topics = {ch.topic};
    o.start_time = r.startTime() + (r.endTime() - r.startTime()) / 2;
    r.select(o);
    r.seek(o.start_time + 1);
    while (auto m = r.next()) bytes += m->data.size();
  }
  (void)r.metadata();
  (void)r.warnings();
  (void)bytes;  // the reads above are the work; what they found does not matter
  return 0;
}
