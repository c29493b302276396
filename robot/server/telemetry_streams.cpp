#include "robot/server/telemetry_streams.h"

#include "net/codec/perception_codec.h"
#include "net/codec/sensor_codec.h"
#include "net/codec/telemetry_codec.h"
#include "net/protocol.h"

namespace heed::robot {

TelemetryStreams::TelemetryStreams(std::unique_ptr<net::TelemetryPublisher> publisher)
    : publisher_(std::move(publisher)) {}

TelemetryStreams::~TelemetryStreams() { (void)stopRecording(); }

void TelemetryStreams::setRates(const StreamRates& r) {
  std::lock_guard lk(mu_);
  rates_ = r;
}

StreamRates TelemetryStreams::rates() const {
  std::lock_guard lk(mu_);
  return rates_;
}

bool TelemetryStreams::due(double& last, double rate, double stamp) {
  // Caller holds mu_. A small slack keeps a 15 Hz camera at 5 Hz maps every third frame.
  if (rate <= 0) return false;
  if (stamp < last) last = -1e9;  // time went back (a looped replay)
  if (stamp - last < 0.95 / rate) return false;
  last = stamp;
  return true;
}

void TelemetryStreams::publish(const char* topic, const std::string& payload) {
  if (publisher_) (void)publisher_->publish(topic, payload);
}

void TelemetryStreams::frame(const core::SensorFrame& frame, const core::PerceptionResult& r) {
  bool perception, maps, image, faces;
  std::shared_ptr<net::SessionRecorder> rec;
  {
    std::lock_guard lk(mu_);
    perception = due(last_perception_, rates_.perception, r.stamp);
    maps = due(last_maps_, rates_.maps, r.stamp);
    image = due(last_image_, rates_.image, r.stamp);
    faces = !r.faces.empty() && due(last_faces_, rates_.faces, r.stamp);
    rec = recorder_;
  }
  if (rec) {
    (void)rec->writeSensorFrame(frame);
    (void)rec->writePerception(r);
  }
  if (!publisher_) return;
  if (perception) publish(net::topics::kPerception, net::encodePerception(r));
  if (maps) publish(net::topics::kMaps, net::encodePlanViewMaps(r.maps, r.stamp, r.frame));
  if (image)
    if (auto jpeg = net::encodeCameraImage(frame.image(), r.stamp, r.frame); jpeg.ok())
      publish(net::topics::kImage, *jpeg);
  if (faces) publish(net::topics::kFaces, net::encodeFaceCrops(r.faces, r.stamp, r.frame));
}

void TelemetryStreams::state(const net::RobotState& s) {
  std::shared_ptr<net::SessionRecorder> rec;
  bool send;
  {
    std::lock_guard lk(mu_);
    send = due(last_state_, rates_.state, s.stamp);
    rec = recorder_;
  }
  if (!send) return;
  if (rec) (void)rec->writeRobotState(s);
  publish(net::topics::kRobotState, net::encodeRobotState(s));
}

void TelemetryStreams::event(const net::EventMessage& e) {
  std::shared_ptr<net::SessionRecorder> rec;
  {
    std::lock_guard lk(mu_);
    rec = recorder_;
  }
  if (rec) (void)rec->writeEvent(e);
  publish(net::topics::kEvent, net::encodeEvent(e));
}

void TelemetryStreams::log(double stamp, net::LogLevel level, const std::string& text) {
  std::shared_ptr<net::SessionRecorder> rec;
  {
    std::lock_guard lk(mu_);
    rec = recorder_;
  }
  if (rec) (void)rec->writeLog(stamp, level, text, "heed-robot");
  net::LogMessage m;
  m.stamp = stamp;
  m.level = level;
  m.message = text;
  m.name = "heed-robot";
  publish(net::topics::kLog, net::encodeLog(m));
}

void TelemetryStreams::stats(double stamp, double rate, double p50, double p95) {
  {
    std::lock_guard lk(mu_);
    if (!due(last_stats_, rates_.stats, stamp)) return;
  }
  if (!publisher_) return;
  net::Stats s;
  s.stamp = stamp;
  s.perception_rate = rate;
  s.perception_p50 = p50;
  s.perception_p95 = p95;
  std::lock_guard lk(mu_);
  const double dt = last_counts_stamp_ >= 0 ? stamp - last_counts_stamp_ : 0;
  for (const auto& [topic, c] : publisher_->stats().topics) {
    net::StreamStats ss;
    ss.topic = topic;
    ss.sent = c.sent;
    ss.dropped = c.dropped;
    auto& last = last_counts_[topic];
    if (dt > 0 && c.sent >= last.first) {  // rates since the previous statistics
      ss.rate = (c.sent - last.first) / dt;
      ss.bandwidth = (c.bytes - last.second) / dt;
    }
    last = {c.sent, c.bytes};
    s.streams.push_back(ss);
  }
  last_counts_stamp_ = stamp;
  if (recorder_) s.recorder_dropped = recorder_->stats().dropped;
  publish(net::topics::kStats, net::encodeStats(s));
}

core::Status TelemetryStreams::startRecording(const std::string& path,
                                              const std::map<std::string, std::string>& metadata) {
  if (path.empty()) return core::makeError("StartRecording needs a file path (.mcap)");
  // The current recording is closed before the new one starts: its recorder thread has ended
  // when the next one begins, so the allocator hands the next one the same arena (a robot
  // rotating its recordings for hours keeps a flat RSS; open-then-close grew it by ~6 MiB at
  // some rotations, `heed-bench soak`). The frames between the two files are not recorded.
  const std::string previous = recordingPath();
  const core::Status closed = stopRecording();
  auto rec = std::make_shared<net::SessionRecorder>();
  if (auto st = rec->open(path); !st)
    return core::makeError(
        "cannot record to " + path + ": " + st.message() +
        (previous.empty() ? "" : " (the recording " + previous + " was closed)"));
  if (!metadata.empty()) (void)rec->writeMetadata("heed.run", metadata);
  {
    std::lock_guard lk(mu_);
    recorder_ = rec;
    recording_path_ = path;
    recording_failure_told_ = false;
  }
  if (!closed)  // the new recording runs: say so on the log, not as a failed StartRecording
    log(0, net::LogLevel::Warning,
        "the previous recording " + previous + " ended badly: " + closed.message() +
            "; now recording to " + path);
  return {};
}

core::Status TelemetryStreams::stopRecording() {
  std::shared_ptr<net::SessionRecorder> old;
  {
    std::lock_guard lk(mu_);
    old = std::move(recorder_);
    recording_path_.clear();
  }
  if (!old) return {};
  return old->close();
}

bool TelemetryStreams::recording() const {
  std::lock_guard lk(mu_);
  return recorder_ != nullptr;
}

std::string TelemetryStreams::recordingPath() const {
  std::lock_guard lk(mu_);
  return recording_path_;
}

namespace {
// "" while the recorder writes fine; else what failed, naming the file.
std::string failureOf(const net::SessionRecorder* recorder, const std::string& path) {
  if (!recorder) return {};
  const net::SessionRecorderStats st = recorder->stats();
  if (st.failed == 0) return {};
  return "recording to " + path + " is failing (" + std::to_string(st.failed) +
         " values not written; last: " + st.last_error + ")";
}
}  // namespace

std::string TelemetryStreams::recordingError() const {
  std::lock_guard lk(mu_);
  return failureOf(recorder_.get(), recording_path_);
}

std::optional<std::string> TelemetryStreams::newRecordingFailure() {
  std::lock_guard lk(mu_);
  if (recording_failure_told_) return std::nullopt;
  const std::string e = failureOf(recorder_.get(), recording_path_);
  if (e.empty()) return std::nullopt;
  recording_failure_told_ = true;
  return e + "; free space or StartRecording on another disk (what was written before reads back)";
}

std::string TelemetryStreams::endpoint() const {
  return publisher_ ? publisher_->endpoint() : std::string();
}

}  // namespace heed::robot
