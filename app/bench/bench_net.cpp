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
#include <filesystem>
#include <iostream>
#include <mutex>
#include <random>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "app/bench/bench_support.h"
#include "app/common/command_registry.h"
#include "net/codec/perception_codec.h"
#include "net/codec/sensor_codec.h"
#include "net/mcap/mcap_reader.h"
#include "net/mcap/mcap_writer.h"
#include "net/protocol.h"
#include "net/transport/telemetry_publisher.h"
#include "net/transport/telemetry_subscriber.h"

namespace heed::bench {
namespace {

cv::Mat cameraImage(int seed) {
  cv::Mat m(480, 640, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(m, m, cv::Size(0, 0), 3);  // camera-like: smooth, not white noise
  for (int i = 0; i < 8; ++i)
    cv::rectangle(m, cv::Rect(rng.uniform(0, 560), rng.uniform(0, 300), 80, 180),
                  cv::Scalar(rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255)), -1);
  return m;
}

core::PerceptionResult perception(long frame, double stamp, int seed) {
  core::PerceptionResult r;
  r.frame = frame;
  r.stamp = stamp;
  r.maps.grid.cell = 0.03;  // 6 m × 6 m → 200 × 200 cells
  cv::RNG rng(seed);
  for (cv::Mat* m : {&r.maps.occupancy, &r.maps.height, &r.maps.likelihood}) {
    *m = cv::Mat::zeros(200, 200, CV_32FC1);
    for (int i = 0; i < 6; ++i)
      cv::circle(*m, {rng.uniform(20, 180), rng.uniform(20, 180)}, rng.uniform(4, 12),
                 rng.uniform(0.2, 2.0), -1);
    cv::GaussianBlur(*m, *m, cv::Size(0, 0), 2);
  }
  for (int t = 0; t < 4; ++t) {
    core::Track k;
    k.id = t + 1;
    k.state = core::TrackState::Confirmed;
    k.x = {1.0 + t, 0.5 * t, 0.2, 0.1};
    k.color.bins.assign(72, 1.0f / 72);
    k.attention = 0.5;
    k.interest = 0.7;
    r.tracks.push_back(k);
    core::PersonCandidate c;
    c.color.bins.assign(72, 1.0f / 72);
    r.candidates.push_back(c);
    core::InterestReport ir;
    ir.track_id = k.id;
    core::fuzzy::OutputTrace o;
    o.variable = "interest";
    o.aggregated.assign(101, 0.5f);
    ir.trace.outputs.push_back(o);
    for (int q = 0; q < 9; ++q) ir.trace.rules.push_back({"if distance is near and attention is high then interest is high", 0.3});
    r.interest.push_back(ir);
  }
  return r;
}

struct StreamSamples {
  std::vector<double> latency_ms;
  std::uint64_t bytes = 0, messages = 0;
};

int run(const std::vector<std::string>& args) {
  ArgParser p({"--json"}, {"--frames", "--minutes", "--dir"});
  if (!p.parse(args)) {
    std::cerr << "heed-bench net: " << p.error()
              << "\nusage: heed-bench net [--json] [--frames N (telemetry, default 300)]"
                 " [--minutes M (recording, default 10)] [--dir DIR]\n";
    return 2;
  }
  int frames = 300;
  double minutes = 10;
  if (!p.intValue("--frames", 300, frames) || !p.doubleValue("--minutes", 10, minutes)) {
    std::cerr << "heed-bench net: " << p.error() << "\n";
    return 2;
  }
  const bool json_out = p.has("--json");
  JsonValue json = JsonValue::object();
  std::vector<Goal> goals;

  // ---- 1. telemetry ------------------------------------------------------------------------
  auto server = net::generateCurveKeyPair(), client = net::generateCurveKeyPair();
  if (!server || !client) {
    std::cerr << "heed-bench net: CURVE unavailable\n";
    return 1;
  }
  net::TelemetryPublisherOptions po;
  po.security.server = *server;
  po.security.authorized_keys = {client->public_key};
  auto pub = net::TelemetryPublisher::create(po);
  if (!pub) {
    std::cerr << "heed-bench net: " << pub.message() << "\n";
    return 1;
  }
  std::mutex mu;
  std::map<std::string, StreamSamples> streams;
  std::atomic<long> last_frame{-1};
  net::TelemetrySubscriberOptions so;
  so.endpoint = (*pub)->endpoint();
  so.security.server_public_key = server->public_key;
  so.security.client = *client;
  so.on_message = [&](const net::TelemetryMessage& m) {
    std::lock_guard lk(mu);
    auto& s = streams[m.topic];
    s.latency_ms.push_back((m.receive_time - m.info.publish_time) * 1e3);
    s.bytes += m.payload.size() + m.topic.size();
    ++s.messages;
    last_frame = m.info.frame;
  };
  auto sub = net::TelemetrySubscriber::create(so);
  if (!sub) {
    std::cerr << "heed-bench net: " << sub.message() << "\n";
    return 1;
  }
  // Join: publish until the subscriber hears (PUB/SUB connects asynchronously).
  for (int i = 0; i < 500 && last_frame < 0; ++i) {
    (*pub)->publish("heed/warmup", net::encodePerception(perception(0, 0, 0)));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  {
    std::lock_guard lk(mu);
    streams.clear();
  }
  std::vector<cv::Mat> images;
  for (int i = 0; i < 4; ++i) images.push_back(cameraImage(i));
  std::vector<double> encode_ms, publish_ms, total_ms;
  const auto period = std::chrono::microseconds(33333);
  auto next = std::chrono::steady_clock::now();
  for (int f = 0; f < frames; ++f) {
    const auto r = perception(f, f / 30.0, f % 16);  // made before timing: it is the pipeline's
    Stopwatch sw;
    const std::string maps = net::encodePlanViewMaps(r.maps, r.stamp, r.frame);
    auto image = net::encodeCameraImage(images[f % 4], r.stamp, r.frame, 80);
    const std::string tracks = net::encodePerception(r);
    const double enc = sw.elapsedMs();
    Stopwatch sp;
    (*pub)->publish(net::topics::kMaps, maps);
    (*pub)->publish(net::topics::kImage, *image);
    (*pub)->publish(net::topics::kPerception, tracks);
    publish_ms.push_back(sp.elapsedMs());
    encode_ms.push_back(enc);
    total_ms.push_back(sw.elapsedMs());
    next += period;
    std::this_thread::sleep_until(next);
  }
  for (int i = 0; i < 200 && last_frame < frames - 1; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  sub->reset();
  const auto pstats = (*pub)->stats();
  pub->reset();

  const auto enc = computeStats(encode_ms), pubc = computeStats(publish_ms), tot = computeStats(total_ms);
  Table t({"stream", "messages", "lost", "size KiB", "Mbit/s @30Hz", "latency p50 ms", "p95 ms"},
          "telemetry on loopback (CURVE), " + std::to_string(frames) + " frames at 30 Hz");
  JsonValue js = JsonValue::object();
  std::vector<double> all_latency;
  for (auto& [topic, s] : streams) {
    const auto ls = computeStats(s.latency_ms);
    all_latency.insert(all_latency.end(), s.latency_ms.begin(), s.latency_ms.end());
    const double kib = s.messages ? s.bytes / 1024.0 / s.messages : 0;
    const double mbit = s.messages ? s.bytes * 8.0 / s.messages * 30 / 1e6 : 0;
    const std::uint64_t lost = frames > 0 ? static_cast<std::uint64_t>(frames) - s.messages : 0;
    t.addRow({topic, std::to_string(s.messages), std::to_string(lost), formatNumber(kib, 1),
              formatNumber(mbit, 2), formatNumber(ls.median, 2), formatNumber(ls.p95, 2)});
    JsonValue o = JsonValue::object();
    o.set("messages", static_cast<unsigned long long>(s.messages));
    o.set("lost", static_cast<unsigned long long>(lost));
    o.set("kib_per_message", kib);
    o.set("mbit_per_s", mbit);
    o.set("latency_ms", toJson(ls));
    js.set(topic, o);
  }
  const auto all = computeStats(all_latency);
  goals.push_back({"telemetry publish -> receive latency, p95", all.p95, 10, "ms"});
  JsonValue tj = JsonValue::object();
  tj.set("frames", frames);
  tj.set("streams", js);
  tj.set("encode_ms_per_frame", toJson(enc));
  tj.set("publish_ms_per_frame", toJson(pubc));
  tj.set("robot_cost_ms_per_frame", toJson(tot));
  tj.set("latency_ms_all_streams", toJson(all));
  json.set("telemetry", tj);
  Table c({"robot cost per frame", "median ms", "p95 ms"});
  c.addRow({"encode (maps + JPEG + tracks)", formatNumber(enc.median, 3), formatNumber(enc.p95, 3)});
  c.addRow({"publish (3 messages)", formatNumber(pubc.median, 3), formatNumber(pubc.p95, 3)});
  c.addRow({"total", formatNumber(tot.median, 3), formatNumber(tot.p95, 3)});
  (void)pstats;

  // ---- 2. MCAP ------------------------------------------------------------------------------
  namespace fs = std::filesystem;
  const fs::path dir = p.has("--dir") ? fs::path(p.value("--dir"))
                                      : fs::temp_directory_path() / ("heed-bench-net-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string file = (dir / "recording.mcap").string();
  struct Payload { std::string topic; std::string data; };
  std::vector<std::vector<Payload>> pool;  // 8 distinct frames of messages
  for (int i = 0; i < 8; ++i) {
    const auto r = perception(i, i / 30.0, 100 + i);
    std::vector<Payload> v;
    v.push_back({net::topics::kPerception, net::encodePerception(r)});
    v.push_back({net::topics::kMaps, net::encodePlanViewMaps(r.maps, r.stamp, r.frame, {16, 1})});
    v.push_back({net::topics::kImage, *net::encodeCameraImage(images[i % 4], r.stamp, r.frame, 80)});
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
  const long n_frames = static_cast<long>(minutes * 60 * 30);
  Stopwatch ws;
  CpuStopwatch wcpu;  // the writer is single-threaded: its CPU time is the cost on an idle core
  std::uint64_t message_bytes = 0;
  {
    auto w = net::McapWriter::open(file);
    if (!w) {
      std::cerr << "heed-bench net: " << w.message() << "\n";
      return 1;
    }
    std::map<std::string, std::uint16_t> ch;
    for (const auto& pl : pool[0]) ch[pl.topic] = (*w)->addChannel((*w)->addSchema(pl.topic, "protobuf", "x"), pl.topic, "protobuf");
    for (long f = 0; f < n_frames; ++f) {
      const std::uint64_t t = 1'000'000'000ull + static_cast<std::uint64_t>(f) * 33'333'333ull;
      for (const auto& pl : pool[f % pool.size()]) {
        if (auto st = (*w)->write(ch[pl.topic], t, pl.data); !st) {
          std::cerr << "heed-bench net: " << st.message() << "\n";
          return 1;
        }
        message_bytes += pl.data.size();
      }
    }
    if (auto st = (*w)->close(); !st) {
      std::cerr << "heed-bench net: " << st.message() << "\n";
      return 1;
    }
  }
  const double write_s = ws.elapsedMs() / 1e3;
  const double write_cpu_s = wcpu.elapsedMs() / 1e3;
  const double file_mb = fs::file_size(file) / 1e6;
  const double write_mbs = message_bytes / 1e6 / write_s;
  Goal wg{"MCAP write throughput (messages before compression)", write_mbs, 200, "MB/s", true};
  wg.measured_cpu = message_bytes / 1e6 / write_cpu_s;
  goals.push_back(wg);

  Stopwatch os;
  auto rd = net::McapReader::open(file);
  const double open_ms = os.elapsedMs();
  if (!rd) {
    std::cerr << "heed-bench net: " << rd.message() << "\n";
    return 1;
  }
  Stopwatch rs;
  std::uint64_t read_bytes = 0, read_msgs = 0;
  (*rd)->select({});
  while (auto m = (*rd)->next()) { read_bytes += m->data.size(); ++read_msgs; }
  const double read_s = rs.elapsedMs() / 1e3;
  std::vector<double> seek_ms;
  std::mt19937 rng(5);
  Stopwatch sel;
  (*rd)->select({0, ~0ull, {net::topics::kImage}});
  const double select_ms = sel.elapsedMs();
  for (int i = 0; i < 50; ++i) {
    const std::uint64_t t = (*rd)->startTime() + rng() % ((*rd)->endTime() - (*rd)->startTime() + 1);
    Stopwatch s1;
    (*rd)->seek(t);
    auto m = (*rd)->next();
    seek_ms.push_back(s1.elapsedMs());
    if (!m) break;
  }
  const auto seek = computeStats(seek_ms);
  fs::remove_all(dir);
  JsonValue mj = JsonValue::object();
  mj.set("minutes", minutes);
  mj.set("messages", static_cast<unsigned long long>(read_msgs));
  mj.set("message_mb", message_bytes / 1e6);
  mj.set("file_mb", file_mb);
  mj.set("write_s", write_s);
  mj.set("write_mb_per_s", write_mbs);
  mj.set("write_mb_per_cpu_s", message_bytes / 1e6 / write_cpu_s);
  mj.set("open_ms", open_ms);
  mj.set("read_all_s", read_s);
  mj.set("read_mb_per_s", read_bytes / 1e6 / read_s);
  mj.set("select_topic_ms", select_ms);
  mj.set("seek_and_read_ms", toJson(seek));
  json.set("mcap", mj);
  JsonValue gj = JsonValue::array();
  for (const auto& g : goals) gj.push(toJson(g));
  json.set("goals", gj);
  json.set("load_average", loadAverage());

  if (json_out) {
    std::cout << json.dump() << "\n";
  } else {
    t.print(std::cout);
    std::cout << "\n";
    c.print(std::cout);
    std::cout << "\n";
    Table m({"MCAP, " + formatNumber(minutes, 1) + " min at 30 Hz", "value"});
    m.addRow({"messages", std::to_string(read_msgs)});
    m.addRow({"message bytes (MB)", formatNumber(message_bytes / 1e6, 1)});
    m.addRow({"file (MB, zstd 1)", formatNumber(file_mb, 1)});
    m.addRow({"write (MB/s of messages)", formatNumber(write_mbs, 1)});
    m.addRow({"write (MB per CPU second)", formatNumber(message_bytes / 1e6 / write_cpu_s, 1)});
    m.addRow({"open (ms, summary)", formatNumber(open_ms, 2)});
    m.addRow({"read all (s)", formatNumber(read_s, 2)});
    m.addRow({"read (MB/s)", formatNumber(read_bytes / 1e6 / read_s, 1)});
    m.addRow({"select one topic (ms, indexes)", formatNumber(select_ms, 2)});
    m.addRow({"seek + first message p50 (ms)", formatNumber(seek.median, 2)});
    m.addRow({"seek + first message p95 (ms)", formatNumber(seek.p95, 2)});
    m.print(std::cout);
    std::cout << "\nload average " << formatNumber(loadAverage(), 2) << " on " << onlineCpus()
              << " CPUs\n";
    printGoals(std::cout, goals, "goals (issue 5)");
  }
  return 0;
}

}  // namespace

HEED_COMMAND("net", "telemetry on loopback (publish cost, latency, bandwidth) and MCAP write/read/seek", run);

}  // namespace heed::bench
