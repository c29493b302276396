// heed-bench net: the network and recording layer (issue 5).
//  1. Telemetry of a 640x480 pipeline at 30 Hz on loopback (CURVE): 200x200 plan-view maps
//     (3 layers, 8-bit + zstd), the camera image (JPEG q80) and the perception message
//     (tracks with colour models and fuzzy traces). Publish cost on the robot per frame
//     (encode + publish), publish → receive latency p50/p95 per stream (goal p95 ≤ 10 ms),
//     bandwidth per stream.
//  2. MCAP: write throughput of the writer (chunking, zstd level 1, CRC, index, file) on a
//     synthetic recording of N minutes at 30 Hz of those streams plus their Foxglove mirrors
//     (goal ≥ 200 MB/s of message bytes before compression), then open, full read and seek
//     times on that file. The payloads are encoded once beforehand: codec cost is in part 1.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <thread>

#include <unistd.h>

#include <opencv2/imgproc.hpp>

#include "app/bench/synthetic_telemetry.h"
#include "app/common/cli.h"
#include "app/common/command_registry.h"
#include "app/common/goals.h"
#include "app/common/host_info.h"
#include "app/common/json_output.h"
#include "app/common/report_table.h"
#include "app/common/statistics.h"
#include "app/common/stopwatch.h"
#include "net/codec/perception_codec.h"
#include "net/codec/sensor_codec.h"
#include "net/mcap/mcap_reader.h"
#include "net/mcap/mcap_writer.h"
#include "net/protocol.h"
#include "net/transport/telemetry_publisher.h"
#include "net/transport/telemetry_subscriber.h"

namespace heed::app::bench {
namespace {

using app::formatNumber;
using app::Json;
using app::Stopwatch;

struct StreamSamples {
  std::vector<double> latency_ms;
  std::uint64_t bytes = 0, messages = 0;
};

struct NetOptions {
  int frames = 300;     // telemetry frames at 30 Hz
  double minutes = 10;  // length of the synthetic recording
  std::string dir;      // where the recording is written; empty: a temporary folder
  bool json = false;
};

struct TelemetryReport {
  int frames = 0;
  std::map<std::string, StreamSamples> streams;
  std::vector<double> encode_ms, publish_ms, total_ms;
};

struct McapReport {
  double minutes = 0;
  std::uint64_t messages = 0, message_bytes = 0, read_bytes = 0;
  double file_mb = 0, write_s = 0, write_cpu_s = 0, open_ms = 0, read_s = 0, select_ms = 0;
  std::vector<double> seek_ms;
  double writeMbPerS() const { return message_bytes / 1e6 / write_s; }
  double writeMbPerCpuS() const { return message_bytes / 1e6 / write_cpu_s; }
  double readMbPerS() const { return read_bytes / 1e6 / read_s; }
};

app::Json statsJson(const std::vector<double>& v) {
  const app::SampleStats s = app::summarize(v);
  return {{"count", s.count}, {"median", s.median}, {"p95", s.p95},      {"mean", s.mean},
          {"min", s.min},     {"max", s.max},       {"stddev", s.stddev}};
}

// ---- 1. telemetry ---------------------------------------------------------------------------

// Publishes `frames` frames at 30 Hz from the "robot" side and times them.
void publishFrames(net::TelemetryPublisher& pub, int frames, TelemetryReport& t) {
  std::vector<cv::Mat> images;
  for (int i = 0; i < 4; ++i) images.push_back(syntheticCameraImage(i));
  const auto period = std::chrono::microseconds(33333);
  auto next = std::chrono::steady_clock::now();
  for (int f = 0; f < frames; ++f) {
    const auto r =
        syntheticPerception(f, f / 30.0, f % 16);  // made before timing: it is the pipeline's
    Stopwatch sw;
    const std::string maps = net::encodePlanViewMaps(r.maps, r.stamp, r.frame);
    auto image = net::encodeCameraImage(images[f % 4], r.stamp, r.frame, 80);
    const std::string tracks = net::encodePerception(r);
    const double enc = sw.elapsedMs();
    Stopwatch sp;
    pub.publish(net::topics::kMaps, maps);
    pub.publish(net::topics::kImage, *image);
    pub.publish(net::topics::kPerception, tracks);
    t.publish_ms.push_back(sp.elapsedMs());
    t.encode_ms.push_back(enc);
    t.total_ms.push_back(sw.elapsedMs());
    next += period;
    std::this_thread::sleep_until(next);
  }
}

core::Result<TelemetryReport> measureTelemetry(int frames) {
  auto server = net::generateCurveKeyPair(), client = net::generateCurveKeyPair();
  if (!server || !client) return core::makeError("CURVE unavailable");
  net::TelemetryPublisherOptions po;
  po.security.server = *server;
  po.security.authorized_keys = {client->public_key};
  auto pub = net::TelemetryPublisher::create(po);
  if (!pub) return pub.error();
  TelemetryReport t;
  t.frames = frames;
  std::mutex mu;
  std::atomic<long> last_frame{-1};
  net::TelemetrySubscriberOptions so;
  so.endpoint = (*pub)->endpoint();
  so.security.server_public_key = server->public_key;
  so.security.client = *client;
  so.on_message = [&](const net::TelemetryMessage& m) {
    std::lock_guard lk(mu);
    auto& s = t.streams[m.topic];
    s.latency_ms.push_back((m.receive_time - m.info.publish_time) * 1e3);
    s.bytes += m.payload.size() + m.topic.size();
    ++s.messages;
    last_frame = m.info.frame;
  };
  auto sub = net::TelemetrySubscriber::create(so);
  if (!sub) return sub.error();
  // Join: publish until the subscriber hears (PUB/SUB connects asynchronously).
  for (int i = 0; i < 500 && last_frame < 0; ++i) {
    (*pub)->publish("heed/warmup", net::encodePerception(syntheticPerception(0, 0, 0)));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  {
    std::lock_guard lk(mu);
    t.streams.clear();
  }
  publishFrames(**pub, frames, t);
  for (int i = 0; i < 200 && last_frame < frames - 1; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  sub->reset();
  pub->reset();
  return t;
}

std::vector<double> allLatencies(const TelemetryReport& t) {
  std::vector<double> all;
  for (const auto& [topic, s] : t.streams)
    all.insert(all.end(), s.latency_ms.begin(), s.latency_ms.end());
  return all;
}

std::uint64_t lost(const TelemetryReport& t, const StreamSamples& s) {
  return t.frames > 0 ? static_cast<std::uint64_t>(t.frames) - s.messages : 0;
}
double kibPerMessage(const StreamSamples& s) {
  return s.messages ? s.bytes / 1024.0 / s.messages : 0;
}
double mbitPerS(const StreamSamples& s) {
  return s.messages ? s.bytes * 8.0 / s.messages * 30 / 1e6 : 0;
}

// ---- 2. MCAP --------------------------------------------------------------------------------

struct Payload {
  std::string topic;
  std::string data;
};

// 8 distinct frames of messages, encoded once: codec cost is part 1's.
std::vector<std::vector<Payload>> payloadPool() {
  std::vector<std::vector<Payload>> pool;
  for (int i = 0; i < 8; ++i) {
    const auto r = syntheticPerception(i, i / 30.0, 100 + i);
    std::vector<Payload> v;
    v.push_back({net::topics::kPerception, net::encodePerception(r)});
    v.push_back({net::topics::kMaps, net::encodePlanViewMaps(r.maps, r.stamp, r.frame, {16, 1})});
    v.push_back({net::topics::kImage,
                 *net::encodeCameraImage(syntheticCameraImage(i % 4), r.stamp, r.frame, 80)});
    // The Foxglove grid mirror: 3 float32 per cell, as the recorder writes it.
    std::string grid(200 * 200 * 12, '\0');
    float* g = reinterpret_cast<float*>(grid.data());
    for (int row = 0; row < 200; ++row)
      for (int col = 0; col < 200; ++col, g += 3) {
        g[0] = r.maps.likelihood.at<float>(row, col);
        g[1] = r.maps.occupancy.at<float>(row, col);
        g[2] = r.maps.height.at<float>(row, col);
      }
    v.push_back({"/foxglove/maps", std::move(grid)});
    pool.push_back(std::move(v));
  }
  return pool;
}

core::Status writeRecording(const std::string& file, double minutes, McapReport& m) {
  const auto pool = payloadPool();
  const long n_frames = static_cast<long>(minutes * 60 * 30);
  Stopwatch ws;
  app::CpuStopwatch
      wcpu;  // the writer is single-threaded: its CPU time is the cost on an idle core
  auto w = net::McapWriter::open(file);
  if (!w) return w.error();
  std::map<std::string, std::uint16_t> ch;
  for (const auto& pl : pool[0])
    ch[pl.topic] =
        (*w)->addChannel((*w)->addSchema(pl.topic, "protobuf", "x"), pl.topic, "protobuf");
  for (long f = 0; f < n_frames; ++f) {
    const std::uint64_t t = 1'000'000'000ull + static_cast<std::uint64_t>(f) * 33'333'333ull;
    for (const auto& pl : pool[f % pool.size()]) {
      if (auto st = (*w)->write(ch[pl.topic], t, pl.data); !st) return st;
      m.message_bytes += pl.data.size();
    }
  }
  if (auto st = (*w)->close(); !st) return st;
  m.write_s = ws.elapsedMs() / 1e3;
  m.write_cpu_s = wcpu.elapsedMs() / 1e3;
  return {};
}

core::Status readRecording(const std::string& file, McapReport& m) {
  Stopwatch os;
  auto rd = net::McapReader::open(file);
  m.open_ms = os.elapsedMs();
  if (!rd) return rd.error();
  Stopwatch rs;
  (*rd)->select({});
  while (auto msg = (*rd)->next()) {
    m.read_bytes += msg->data.size();
    ++m.messages;
  }
  m.read_s = rs.elapsedMs() / 1e3;
  std::mt19937 rng(5);
  Stopwatch sel;
  (*rd)->select({0, ~0ull, {net::topics::kImage}});
  m.select_ms = sel.elapsedMs();
  for (int i = 0; i < 50; ++i) {
    const std::uint64_t t =
        (*rd)->startTime() + rng() % ((*rd)->endTime() - (*rd)->startTime() + 1);
    Stopwatch s1;
    (*rd)->seek(t);
    auto msg = (*rd)->next();
    m.seek_ms.push_back(s1.elapsedMs());
    if (!msg) break;
  }
  return {};
}

core::Result<McapReport> measureMcap(double minutes, const std::string& dir_option) {
  namespace fs = std::filesystem;
  const fs::path dir = !dir_option.empty() ? fs::path(dir_option)
                                           : fs::temp_directory_path() /
                                                 ("heed-bench-net-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string file = (dir / "recording.mcap").string();
  McapReport m;
  m.minutes = minutes;
  auto st = writeRecording(file, minutes, m);
  if (st) {
    m.file_mb = fs::file_size(file) / 1e6;
    st = readRecording(file, m);
  }
  fs::remove_all(dir);
  if (!st) return st.error();
  return m;
}

// ---- goals and printing ----------------------------------------------------------------------

std::vector<app::Goal> netGoals(const TelemetryReport& t, const McapReport& m) {
  app::Goal write{"MCAP write throughput (messages before compression)", m.writeMbPerS(), 200,
                  "MB/s", true};
  write.measured_cpu = m.writeMbPerCpuS();
  return {
      {"telemetry publish -> receive latency, p95", app::percentile(allLatencies(t), 95), 10, "ms"},
      write};
}

Json telemetryJson(const TelemetryReport& t) {
  Json streams = Json::object();
  for (const auto& [topic, s] : t.streams)
    streams[topic] = {{"messages", s.messages},
                      {"lost", lost(t, s)},
                      {"kib_per_message", kibPerMessage(s)},
                      {"mbit_per_s", mbitPerS(s)},
                      {"latency_ms", statsJson(s.latency_ms)}};
  return {{"frames", t.frames},
          {"streams", std::move(streams)},
          {"encode_ms_per_frame", statsJson(t.encode_ms)},
          {"publish_ms_per_frame", statsJson(t.publish_ms)},
          {"robot_cost_ms_per_frame", statsJson(t.total_ms)},
          {"latency_ms_all_streams", statsJson(allLatencies(t))}};
}

Json mcapJson(const McapReport& m) {
  return {{"minutes", m.minutes},
          {"messages", m.messages},
          {"message_mb", m.message_bytes / 1e6},
          {"file_mb", m.file_mb},
          {"write_s", m.write_s},
          {"write_mb_per_s", m.writeMbPerS()},
          {"write_mb_per_cpu_s", m.writeMbPerCpuS()},
          {"open_ms", m.open_ms},
          {"read_all_s", m.read_s},
          {"read_mb_per_s", m.readMbPerS()},
          {"select_topic_ms", m.select_ms},
          {"seek_and_read_ms", statsJson(m.seek_ms)}};
}

void printTelemetry(std::ostream& os, const TelemetryReport& t) {
  app::ReportTable streams(
      {"stream", "messages", "lost", "size KiB", "Mbit/s @30Hz", "latency p50 ms", "p95 ms"},
      "telemetry on loopback (CURVE), " + std::to_string(t.frames) + " frames at 30 Hz");
  for (const auto& [topic, s] : t.streams)
    streams.addRow({topic, std::to_string(s.messages), std::to_string(lost(t, s)),
                    formatNumber(kibPerMessage(s), 1), formatNumber(mbitPerS(s), 2),
                    formatNumber(app::median(s.latency_ms), 2),
                    formatNumber(app::percentile(s.latency_ms, 95), 2)});
  streams.print(os);
  os << "\n";
  app::ReportTable cost({"robot cost per frame", "median ms", "p95 ms"});
  auto row = [&](const char* name, const std::vector<double>& v) {
    cost.addRow({name, formatNumber(app::median(v), 3), formatNumber(app::percentile(v, 95), 3)});
  };
  row("encode (maps + JPEG + tracks)", t.encode_ms);
  row("publish (3 messages)", t.publish_ms);
  row("total", t.total_ms);
  cost.print(os);
}

void printMcap(std::ostream& os, const McapReport& m) {
  app::ReportTable t({"MCAP, " + formatNumber(m.minutes, 1) + " min at 30 Hz", "value"});
  t.addRow({"messages", std::to_string(m.messages)});
  t.addRow({"message bytes (MB)", formatNumber(m.message_bytes / 1e6, 1)});
  t.addRow({"file (MB, zstd 1)", formatNumber(m.file_mb, 1)});
  t.addRow({"write (MB/s of messages)", formatNumber(m.writeMbPerS(), 1)});
  t.addRow({"write (MB per CPU second)", formatNumber(m.writeMbPerCpuS(), 1)});
  t.addRow({"open (ms, summary)", formatNumber(m.open_ms, 2)});
  t.addRow({"read all (s)", formatNumber(m.read_s, 2)});
  t.addRow({"read (MB/s)", formatNumber(m.readMbPerS(), 1)});
  t.addRow({"select one topic (ms, indexes)", formatNumber(m.select_ms, 2)});
  t.addRow({"seek + first message p50 (ms)", formatNumber(app::median(m.seek_ms), 2)});
  t.addRow({"seek + first message p95 (ms)", formatNumber(app::percentile(m.seek_ms, 95), 2)});
  t.print(os);
}

int runNet(const NetOptions& o) {
  auto telemetry = measureTelemetry(o.frames);
  if (!telemetry) {
    std::cerr << "heed-bench net: " << telemetry.message() << "\n";
    return 1;
  }
  auto mcap = measureMcap(o.minutes, o.dir);
  if (!mcap) {
    std::cerr << "heed-bench net: " << mcap.message() << "\n";
    return 1;
  }
  const auto goals = netGoals(*telemetry, *mcap);
  if (o.json) {
    app::printJson(std::cout, Json{{"telemetry", telemetryJson(*telemetry)},
                                   {"mcap", mcapJson(*mcap)},
                                   {"goals", app::toJson(goals)},
                                   {"load_average", app::loadAverage()}});
    return 0;
  }
  printTelemetry(std::cout, *telemetry);
  std::cout << "\n";
  printMcap(std::cout, *mcap);
  std::cout << "\nload average " << formatNumber(app::loadAverage(), 2) << " on "
            << app::onlineCpus() << " CPUs\n";
  app::printGoals(std::cout, goals, "goals (issue 5)");
  return 0;
}

app::CommandAction defineNet(CLI::App& cmd) {
  auto o = std::make_shared<NetOptions>();
  cmd.add_option("--frames", o->frames, "telemetry frames at 30 Hz")->check(CLI::Range(1, 1000000));
  cmd.add_option("--minutes", o->minutes, "minutes of the synthetic MCAP recording")
      ->check(app::aboveAndAtMost(0, 600));
  cmd.add_option("--dir", o->dir,
                 "folder for the recording (default: a temporary folder; removed after)");
  cmd.add_flag("--json", o->json, "print one JSON object instead of the tables");
  return [o] { return runNet(*o); };
}

}  // namespace

HEED_COMMAND("net",
             "telemetry on loopback (publish cost, latency, bandwidth) and MCAP write/read/seek",
             defineNet);

}  // namespace heed::app::bench
