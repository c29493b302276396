#pragma once
// Reads what a SessionRecorder wrote: the channel list and time range, the recorded
// PerceptionResults (optionally with their maps) and logs, and decoded SensorFrames in time
// order. Undecodable messages are skipped and reported in warnings() with their time.
// Threading: one thread at a time.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/common/sensor_frame.h"
#include "core/pipeline/perception_result.h"
#include "net/mcap/mcap_reader.h"
#include "net/telemetry_messages.h"

namespace heed::net {

struct RecordingChannel {
  std::string topic;
  std::string schema;  // e.g. "heed.v1.SensorFrame"
  std::uint64_t messages = 0;
};

class RecordingReader {
 public:
  static core::Result<std::unique_ptr<RecordingReader>> open(const std::string& path);

  std::vector<RecordingChannel> channels() const;
  double startTime() const;  // s
  double endTime() const;    // s
  std::uint64_t count(const std::string& topic) const;
  // A metadata record written with SessionRecorder::writeMetadata (empty if absent).
  std::map<std::string, std::string> metadata(const std::string& name) const;
  // The reader's warnings (damaged chunks, missing summary) and undecodable messages.
  std::vector<std::string> warnings() const;

  // All recorded perception results in time order. with_maps: attach each frame's
  // PlanViewMaps (decoded from heed/maps, matched by frame counter).
  core::Result<std::vector<core::PerceptionResult>> readPerception(bool with_maps = false);
  std::vector<LogMessage> readLogs();

  // Sensor frames one by one, from `from` seconds on.
  void rewindSensorFrames(double from = 0);
  std::optional<core::SensorFrame> nextSensorFrame();  // nullopt at the end
  std::size_t sensorFrameCount() const;

  McapReader& mcap() { return *mcap_; }

 private:
  RecordingReader() = default;
  std::unique_ptr<McapReader> mcap_;
  std::vector<std::string> decode_warnings_;
};

// A SensorFrame source replaying a recording: at the recorded speed (speed = 1), faster or
// slower (speed = k), as fast as possible (speed = 0) or stepped (one frame per next(), no
// waiting); looped replays add the recording's duration to the stamps of each new pass so
// time never goes back. Threading: next() from one thread; stop() from any thread.
struct SensorFrameReplayOptions {
  double speed = 1.0;    // 1 = recorded speed, 2 = twice as fast, 0 = no waiting
  bool stepped = false;  // no waiting at all; the caller paces
  bool loop = false;
  double start = 0;  // s, recording time to start from (0 = beginning)
  core::Status validate() const;
};

class SensorFrameReplay {
 public:
  static core::Result<std::unique_ptr<SensorFrameReplay>> open(
      const std::string& path, const SensorFrameReplayOptions& options = {});
  ~SensorFrameReplay();
  // Blocks until the next frame is due (unless stepped / speed 0); nullopt at the end of a
  // non-looped replay or after stop().
  std::optional<core::SensorFrame> next();
  void seek(double t);  // s, recording time
  void stop();          // unblocks next()
  std::size_t frameCount() const;
  std::size_t delivered() const;  // frames returned so far
  std::vector<std::string> warnings() const;

 private:
  SensorFrameReplay();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heed::net
