#pragma once
// Records a session to an MCAP file: raw SensorFrames (to re-run perception later), the full
// perception telemetry, robot state, events and logs, plus Foxglove mirror channels
// (foxglove.Grid, CompressedImage, SceneUpdate, FrameTransform, Log) — or, for a console,
// the telemetry payloads exactly as they arrived (writeRaw).
// Threading: write*() may be called from any thread and never blocks on disk: values are
// queued (bounded; a full queue drops and counts) and encoded + written by the recorder's
// own thread. A chunk reaches the OS at least every mcap.chunk_max_duration (1 s), so a
// kill -9 loses at most about the last second.
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "core/common/result.h"
#include "core/common/sensor_frame.h"
#include "core/pipeline/perception_result.h"
#include "net/codec/perception_codec.h"
#include "net/codec/sensor_codec.h"
#include "net/mcap/mcap_writer.h"
#include "net/telemetry_messages.h"

namespace heed::net {

struct SessionRecorderOptions {
  std::size_t queue_capacity = 256;          // values waiting for the recorder thread
  std::size_t queue_max_bytes = 512u << 20;  // pixel bytes waiting (frames share pixels)
  McapWriterOptions mcap;
  SensorFrameCodecOptions sensor;  // lossless PNG by default
  MapCodecOptions maps{16, 1};     // 16-bit maps in recordings
  bool record_sensor_frames = true;
  bool camera_image = true;  // heed/image + foxglove image (JPEG)
  int camera_jpeg_quality = 80;
  bool foxglove_mirrors = true;
  core::Status validate() const;
};

struct SessionRecorderStats {
  std::uint64_t queued = 0;   // accepted by write*()
  std::uint64_t written = 0;  // values written to the file
  std::uint64_t dropped = 0;  // refused because the queue was full
  std::uint64_t failed = 0;   // could not be encoded or written (see last_error)
  std::uint64_t file_bytes = 0;
  std::string last_error;
};

class SessionRecorder {
 public:
  explicit SessionRecorder(SessionRecorderOptions options = {});
  ~SessionRecorder();  // close()
  SessionRecorder(const SessionRecorder&) = delete;
  SessionRecorder& operator=(const SessionRecorder&) = delete;

  core::Status open(const std::string& path);
  bool isOpen() const;
  // false: not open or the queue is full (the value is dropped and counted).
  bool writeSensorFrame(const core::SensorFrame& frame);
  bool writePerception(const core::PerceptionResult& result);
  bool writeRobotState(const RobotState& state);
  bool writeEvent(const EventMessage& event);
  bool writeLog(const LogMessage& log);
  bool writeLog(double stamp, LogLevel level, const std::string& message,
                const std::string& name = "heed");
  // A payload as it arrived on a telemetry topic (what a console receives), under that topic
  // with its heed schema embedded; stamp: when it arrived (s). false for a topic that is not
  // one of net/protocol.h's (no schema to embed), when not open or when the queue is full.
  bool writeRaw(const std::string& topic, double stamp, std::string payload);
  // Settings of the recorded run (e.g. "heed.run": scenario, options) as an MCAP Metadata
  // record, so that a replay can rebuild them.
  bool writeMetadata(const std::string& name, const std::map<std::string, std::string>& values);
  // Drains the queue, writes the summary and closes the file. Idempotent.
  core::Status close();
  SessionRecorderStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heed::net
