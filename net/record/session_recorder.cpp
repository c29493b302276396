#include "net/record/session_recorder.h"

#include <cmath>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <thread>
#include <variant>

#include <opencv2/imgcodecs.hpp>

#include "foxglove/schemas.pb.h"
#include "heed/v1/perception.pb.h"
#include "heed/v1/sensor.pb.h"
#include "heed/v1/telemetry.pb.h"
#include "net/codec/telemetry_codec.h"
#include "net/detail/descriptor_set.h"
#include "net/detail/foxglove_mirror.h"
#include "net/protocol.h"

namespace heed::net {

namespace {
std::uint64_t toNs(double s) {
  return s > 0 && std::isfinite(s) ? static_cast<std::uint64_t>(std::llround(s * 1e9)) : 0;
}

std::size_t pixelBytes(const cv::Mat& m) { return m.empty() ? 0 : m.total() * m.elemSize(); }

// The schema of each heed telemetry topic, embedded in the file when a raw payload is written.
const google::protobuf::Descriptor* topicSchema(const std::string& topic) {
  static const std::map<std::string, const google::protobuf::Descriptor*> kSchemas = {
      {topics::kSensorFrame, heed::v1::SensorFrame::descriptor()},
      {topics::kPerception, heed::v1::Perception::descriptor()},
      {topics::kMaps, heed::v1::PlanViewMaps::descriptor()},
      {topics::kFaces, heed::v1::FaceCrops::descriptor()},
      {topics::kImage, heed::v1::CameraImage::descriptor()},
      {topics::kRobotState, heed::v1::RobotState::descriptor()},
      {topics::kEvent, heed::v1::Event::descriptor()},
      {topics::kLog, heed::v1::Log::descriptor()},
      {topics::kHeartbeat, heed::v1::Heartbeat::descriptor()},
      {topics::kStats, heed::v1::Stats::descriptor()},
      {topics::kCommandNotice, heed::v1::CommandNotice::descriptor()},
  };
  const auto it = kSchemas.find(topic);
  return it == kSchemas.end() ? nullptr : it->second;
}
}  // namespace

core::Status SessionRecorderOptions::validate() const {
  if (queue_capacity == 0) return core::makeError("queue_capacity must be at least 1");
  if (auto st = mcap.validate(); !st) return st;
  if (auto st = sensor.validate(); !st) return st;
  if (auto st = maps.validate(); !st) return st;
  if (camera_jpeg_quality < 1 || camera_jpeg_quality > 100)
    return core::makeError("camera_jpeg_quality must be in 1..100");
  return {};
}

struct SessionRecorder::Impl {
  struct Metadata {
    std::string name;
    std::map<std::string, std::string> values;
  };
  struct Raw {
    std::string topic;
    double stamp = 0;
    std::string payload;
  };
  using Item = std::variant<core::SensorFrame, core::PerceptionResult, RobotState, EventMessage,
                            LogMessage, Metadata, Raw>;
  SessionRecorderOptions o;
  mutable std::mutex mu;
  std::condition_variable cv;
  std::deque<std::pair<Item, std::size_t>> queue;
  std::size_t queued_bytes = 0;
  bool stop = false;
  bool open = false;
  std::thread thread;
  std::unique_ptr<McapWriter> writer;
  std::map<std::string, std::uint16_t> channels;  // topic → id (recorder thread only)
  SessionRecorderStats stats;

  std::uint16_t channel(const std::string& topic, const google::protobuf::Descriptor* d) {
    auto it = channels.find(topic);
    if (it != channels.end()) return it->second;
    const auto schema = writer->addSchema(d->full_name(), "protobuf", detail::fileDescriptorSet(d));
    const auto id = writer->addChannel(schema, topic, "protobuf");
    channels[topic] = id;
    return id;
  }
  core::Status put(const std::string& topic, const google::protobuf::Descriptor* d, double stamp,
                   const std::string& bytes) {
    if (bytes.empty() && topic.rfind("foxglove", 0) == 0) return {};
    return writer->write(channel(topic, d), toNs(stamp), bytes);
  }

  core::Status write(const core::SensorFrame& f) {
    if (o.record_sensor_frames) {
      auto bytes = encodeSensorFrame(f, o.sensor);
      if (!bytes) return bytes.error();
      if (auto st = put(topics::kSensorFrame, heed::v1::SensorFrame::descriptor(), f.stamp, *bytes);
          !st)
        return st;
    }
    if (o.foxglove_mirrors)
      if (auto st = put("/tf", foxglove::FrameTransform::descriptor(), f.stamp,
                        detail::foxgloveTransform(f.stamp, "odom", "base_link", f.odom_pose.x,
                                                  f.odom_pose.y, 0, f.odom_pose.theta));
          !st)
        return st;
    if (o.camera_image && !f.image().empty() &&
        (f.image().type() == CV_8UC3 || f.image().type() == CV_8UC1)) {
      auto img = encodeCameraImage(f.image(), f.stamp, -1, o.camera_jpeg_quality);
      if (!img) return img.error();
      if (auto st = put(topics::kImage, heed::v1::CameraImage::descriptor(), f.stamp, *img); !st)
        return st;
      if (o.foxglove_mirrors) {
        heed::v1::CameraImage m;
        m.ParseFromString(*img);
        if (auto st = put("/foxglove/image", foxglove::CompressedImage::descriptor(), f.stamp,
                          detail::foxgloveImage(m.jpeg(), f.stamp, "camera"));
            !st)
          return st;
      }
    }
    return {};
  }
  core::Status write(const core::PerceptionResult& r) {
    if (auto st = put(topics::kPerception, heed::v1::Perception::descriptor(), r.stamp,
                      encodePerception(r));
        !st)
      return st;
    const bool maps = !r.maps.occupancy.empty() || !r.maps.likelihood.empty();
    if (maps)
      if (auto st = put(topics::kMaps, heed::v1::PlanViewMaps::descriptor(), r.stamp,
                        encodePlanViewMaps(r.maps, r.stamp, r.frame, o.maps));
          !st)
        return st;
    if (!r.faces.empty())
      if (auto st = put(topics::kFaces, heed::v1::FaceCrops::descriptor(), r.stamp,
                        encodeFaceCrops(r.faces, r.stamp, r.frame));
          !st)
        return st;
    if (!o.foxglove_mirrors) return {};
    if (maps) {
      if (auto st = put("/tf", foxglove::FrameTransform::descriptor(), r.stamp,
                        detail::foxgloveTransform(r.stamp, "base_link", detail::kMapFrame, 0, 0, 0,
                                                  r.maps.grid.yaw));
          !st)
        return st;
      if (auto st = put("/foxglove/maps", foxglove::Grid::descriptor(), r.stamp,
                        detail::foxgloveGrid(r.maps, r.stamp));
          !st)
        return st;
    }
    return put("/foxglove/tracks", foxglove::SceneUpdate::descriptor(), r.stamp,
               detail::foxgloveScene(r));
  }
  core::Status write(const RobotState& s) {
    return put(topics::kRobotState, heed::v1::RobotState::descriptor(), s.stamp,
               encodeRobotState(s));
  }
  core::Status write(const EventMessage& e) {
    return put(topics::kEvent, heed::v1::Event::descriptor(), e.stamp, encodeEvent(e));
  }
  core::Status write(const LogMessage& l) {
    if (auto st = put(topics::kLog, heed::v1::Log::descriptor(), l.stamp, encodeLog(l)); !st)
      return st;
    if (!o.foxglove_mirrors) return {};
    return put("/foxglove/log", foxglove::Log::descriptor(), l.stamp, detail::foxgloveLog(l));
  }

  core::Status write(const Metadata& m) { return writer->writeMetadata(m.name, m.values); }
  core::Status write(const Raw& r) {
    return writer->write(channel(r.topic, topicSchema(r.topic)), toNs(r.stamp), r.payload);
  }

  void run() {
    std::deque<std::pair<Item, std::size_t>> batch;
    while (true) {
      {
        std::unique_lock lk(mu);
        cv.wait_for(lk, std::chrono::milliseconds(100), [&] { return stop || !queue.empty(); });
        batch.swap(queue);
        queued_bytes = 0;
        if (batch.empty() && stop) break;
      }
      for (auto& [item, bytes] : batch) {
        core::Status st;
        try {
          st = std::visit([&](const auto& v) { return write(v); }, item);
        } catch (const std::exception& e) {
          st = core::makeError(std::string("recorder: ") + e.what());
        }
        {
          std::lock_guard lk(mu);
          if (st)
            ++stats.written;
          else {
            ++stats.failed;
            stats.last_error = st.message();
          }
        }
        // Checked after every value, not once a batch: a long backlog must not keep a chunk
        // open (and at risk on kill -9) for more than chunk_max_duration.
        flushIfDue();
      }
      batch.clear();
      flushIfDue();  // also when no value came: an idle chunk still comes due
    }
  }

  void flushIfDue() {
    const core::Status flushed = writer->flushIfDue();
    std::lock_guard lk(mu);
    stats.file_bytes = writer->stats().file_bytes;
    if (!flushed) {
      ++stats.failed;
      stats.last_error = flushed.message();
    }
  }

  bool push(Item item, std::size_t bytes) {
    std::lock_guard lk(mu);
    if (!open || stop) return false;
    if (queue.size() >= o.queue_capacity || queued_bytes + bytes > o.queue_max_bytes) {
      ++stats.dropped;
      return false;
    }
    queue.emplace_back(std::move(item), bytes);
    queued_bytes += bytes;
    ++stats.queued;
    cv.notify_one();
    return true;
  }
};

SessionRecorder::SessionRecorder(SessionRecorderOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->o = std::move(options);
}

SessionRecorder::~SessionRecorder() { (void)close(); }

core::Status SessionRecorder::open(const std::string& path) {
  if (auto st = impl_->o.validate(); !st) return core::makeError("recorder: " + st.message());
  if (isOpen()) return core::makeError("recorder is already recording; close() it first");
  McapWriterOptions mo = impl_->o.mcap;
  if (mo.library == "heed") mo.library = "heed " + std::to_string(kProtocolVersion);
  auto w = McapWriter::open(path, mo);
  if (!w) return w.error();
  impl_->writer = std::move(*w);
  impl_->channels.clear();
  impl_->stats = {};
  impl_->stop = false;
  impl_->open = true;
  impl_->thread = std::thread([this] { impl_->run(); });
  return {};
}

bool SessionRecorder::isOpen() const {
  std::lock_guard lk(impl_->mu);
  return impl_->open;
}

bool SessionRecorder::writeSensorFrame(const core::SensorFrame& f) {
  const std::size_t b =
      pixelBytes(f.left) + pixelBytes(f.right) + pixelBytes(f.color) + pixelBytes(f.depth);
  return impl_->push(f, b);
}
bool SessionRecorder::writePerception(const core::PerceptionResult& r) {
  const std::size_t b = pixelBytes(r.maps.occupancy) * 3 + 4096;
  return impl_->push(r, b);
}
bool SessionRecorder::writeRobotState(const RobotState& s) { return impl_->push(s, 256); }
bool SessionRecorder::writeEvent(const EventMessage& e) { return impl_->push(e, 256); }
bool SessionRecorder::writeMetadata(const std::string& name,
                                    const std::map<std::string, std::string>& values) {
  return impl_->push(Impl::Metadata{name, values}, 256);
}
bool SessionRecorder::writeRaw(const std::string& topic, double stamp, std::string payload) {
  if (!topicSchema(topic)) return false;
  const std::size_t b = payload.size();
  return impl_->push(Impl::Raw{topic, stamp, std::move(payload)}, b);
}
bool SessionRecorder::writeLog(const LogMessage& l) { return impl_->push(l, l.message.size()); }
bool SessionRecorder::writeLog(double stamp, LogLevel level, const std::string& message,
                               const std::string& name) {
  LogMessage l;
  l.stamp = stamp;
  l.level = level;
  l.message = message;
  l.name = name;
  return writeLog(l);
}

core::Status SessionRecorder::close() {
  {
    std::lock_guard lk(impl_->mu);
    if (!impl_->open) return {};
    impl_->stop = true;
    impl_->cv.notify_all();
  }
  if (impl_->thread.joinable()) impl_->thread.join();
  core::Status st = impl_->writer->close();
  std::lock_guard lk(impl_->mu);
  impl_->stats.file_bytes = impl_->writer->stats().file_bytes;
  impl_->writer.reset();
  impl_->open = false;
  if (!st) return st;
  if (impl_->stats.failed)
    return core::makeError("recorder: " + std::to_string(impl_->stats.failed) +
                           " values could not be written; last: " + impl_->stats.last_error);
  return {};
}

SessionRecorderStats SessionRecorder::stats() const {
  std::lock_guard lk(impl_->mu);
  return impl_->stats;
}

}  // namespace heed::net
