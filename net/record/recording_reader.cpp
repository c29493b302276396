#include "net/record/recording_reader.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <map>
#include <mutex>

#include "net/codec/perception_codec.h"
#include "net/codec/sensor_codec.h"
#include "net/codec/telemetry_codec.h"
#include "net/protocol.h"

namespace heed::net {

namespace {
double sec(std::uint64_t ns) { return static_cast<double>(ns) * 1e-9; }
std::uint64_t ns(double s) { return s > 0 ? static_cast<std::uint64_t>(std::llround(s * 1e9)) : 0; }
}  // namespace

core::Result<std::unique_ptr<RecordingReader>> RecordingReader::open(const std::string& path) {
  auto m = McapReader::open(path);
  if (!m) return m.error();
  std::unique_ptr<RecordingReader> r(new RecordingReader());
  r->mcap_ = std::move(*m);
  return r;
}

std::vector<RecordingChannel> RecordingReader::channels() const {
  std::vector<RecordingChannel> out;
  for (const auto& c : mcap_->channels()) out.push_back({c.topic, c.schema_name, c.message_count});
  return out;
}
double RecordingReader::startTime() const { return sec(mcap_->startTime()); }
double RecordingReader::endTime() const { return sec(mcap_->endTime()); }
std::uint64_t RecordingReader::count(const std::string& topic) const {
  const auto* c = mcap_->channelByTopic(topic);
  return c ? c->message_count : 0;
}
std::map<std::string, std::string> RecordingReader::metadata(const std::string& name) const {
  auto it = mcap_->metadata().find(name);
  return it == mcap_->metadata().end() ? std::map<std::string, std::string>{} : it->second;
}
std::vector<std::string> RecordingReader::warnings() const {
  auto w = mcap_->warnings();
  w.insert(w.end(), decode_warnings_.begin(), decode_warnings_.end());
  return w;
}

core::Result<std::vector<core::PerceptionResult>> RecordingReader::readPerception(bool with_maps) {
  std::vector<core::PerceptionResult> out;
  std::map<long, core::PlanViewMaps> maps;
  if (with_maps) {
    mcap_->select({0, ~0ull, {topics::kMaps}});
    while (auto m = mcap_->next()) {
      auto info = peekHeader(m->data);
      auto d = decodePlanViewMaps(m->data);
      if (info && d)
        maps[info->frame] = std::move(*d);
      else
        decode_warnings_.push_back("maps at t=" + std::to_string(sec(m->log_time)) +
                                   " s: " + (d ? info.message() : d.message()));
    }
  }
  mcap_->select({0, ~0ull, {topics::kPerception}});
  while (auto m = mcap_->next()) {
    auto r = decodePerception(m->data);
    if (!r) {
      decode_warnings_.push_back("perception at t=" + std::to_string(sec(m->log_time)) +
                                 " s: " + r.message());
      continue;
    }
    if (with_maps)
      if (auto it = maps.find(r->frame); it != maps.end()) r->maps = std::move(it->second);
    out.push_back(std::move(*r));
  }
  if (out.empty() && count(topics::kPerception) > 0)
    return core::makeError("none of the " + std::to_string(count(topics::kPerception)) +
                           " perception messages could be decoded");
  return out;
}

std::vector<LogMessage> RecordingReader::readLogs() {
  std::vector<LogMessage> out;
  mcap_->select({0, ~0ull, {topics::kLog}});
  while (auto m = mcap_->next())
    if (auto l = decodeLog(m->data)) out.push_back(std::move(*l));
  return out;
}

void RecordingReader::rewindSensorFrames(double from) {
  mcap_->select({ns(from), ~0ull, {topics::kSensorFrame}});
}

std::optional<core::SensorFrame> RecordingReader::nextSensorFrame() {
  while (auto m = mcap_->next()) {
    auto f = decodeSensorFrame(m->data);
    if (f) return std::move(*f);
    decode_warnings_.push_back("sensor frame at t=" + std::to_string(sec(m->log_time)) +
                               " s: " + f.message());
  }
  return std::nullopt;
}

std::size_t RecordingReader::sensorFrameCount() const { return count(topics::kSensorFrame); }

// ---------------------------------------------------------------------------------------------

core::Status SensorFrameReplayOptions::validate() const {
  if (!(speed >= 0) || !std::isfinite(speed))
    return core::makeError("replay speed must be ≥ 0 (0 = as fast as possible), got " +
                           std::to_string(speed));
  if (!(start >= 0)) return core::makeError("replay start must be ≥ 0 s");
  return {};
}

struct SensorFrameReplay::Impl {
  SensorFrameReplayOptions o;
  std::unique_ptr<RecordingReader> reader;
  std::mutex mu;
  std::condition_variable cv;
  std::atomic<bool> stopped{false};
  bool have_clock = false;
  std::chrono::steady_clock::time_point wall0;
  double stamp0 = 0;
  double first = 0, last = 0;  // stamps of the first and last frame seen in a pass
  double offset = 0;           // added to stamps (looping)
  std::size_t delivered = 0;
  std::size_t in_pass = 0;
};

SensorFrameReplay::SensorFrameReplay() : impl_(std::make_unique<Impl>()) {}
SensorFrameReplay::~SensorFrameReplay() { stop(); }

core::Result<std::unique_ptr<SensorFrameReplay>> SensorFrameReplay::open(
    const std::string& path, const SensorFrameReplayOptions& options) {
  if (auto st = options.validate(); !st) return st.error();
  auto r = RecordingReader::open(path);
  if (!r) return r.error();
  if ((*r)->sensorFrameCount() == 0)
    return core::makeError(path + " has no " + std::string(topics::kSensorFrame) +
                           " messages to replay");
  std::unique_ptr<SensorFrameReplay> p(new SensorFrameReplay());
  p->impl_->o = options;
  p->impl_->reader = std::move(*r);
  p->impl_->reader->rewindSensorFrames(
      options.start > 0 ? (*p->impl_->reader).startTime() + options.start : 0);
  return p;
}

std::optional<core::SensorFrame> SensorFrameReplay::next() {
  auto& I = *impl_;
  if (I.stopped) return std::nullopt;
  auto f = I.reader->nextSensorFrame();
  if (!f && I.o.loop && I.in_pass > 0) {
    const double period =
        I.in_pass > 1 ? (I.last - I.first) / static_cast<double>(I.in_pass - 1) : 0.0;
    I.offset += (I.last - I.first) + period;
    I.in_pass = 0;
    I.reader->rewindSensorFrames(0);
    f = I.reader->nextSensorFrame();
  }
  if (!f) return std::nullopt;
  if (I.in_pass == 0) I.first = f->stamp;
  I.last = f->stamp;
  ++I.in_pass;
  f->stamp += I.offset;
  if (!I.o.stepped && I.o.speed > 0) {
    if (!I.have_clock) {
      I.have_clock = true;
      I.wall0 = std::chrono::steady_clock::now();
      I.stamp0 = f->stamp;
    }
    const auto due =
        I.wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>((f->stamp - I.stamp0) / I.o.speed));
    std::unique_lock lk(I.mu);
    I.cv.wait_until(lk, due, [&] { return I.stopped.load(); });
    if (I.stopped) return std::nullopt;
  }
  ++I.delivered;
  return f;
}

void SensorFrameReplay::seek(double t) {
  impl_->reader->rewindSensorFrames(impl_->reader->startTime() + t);
  impl_->have_clock = false;
  impl_->in_pass = 0;
}

void SensorFrameReplay::stop() {
  impl_->stopped = true;
  std::lock_guard lk(impl_->mu);
  impl_->cv.notify_all();
}

std::size_t SensorFrameReplay::frameCount() const { return impl_->reader->sensorFrameCount(); }
std::size_t SensorFrameReplay::delivered() const { return impl_->delivered; }
std::vector<std::string> SensorFrameReplay::warnings() const { return impl_->reader->warnings(); }

}  // namespace heed::net
