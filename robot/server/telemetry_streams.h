#pragma once
// TelemetryStreams: what the robot tells consoles and writes to a recording — perception
// (tracks, candidates, interest with traces), plan-view maps, the camera image, face crops,
// robot state, events and statistics — each topic at its own configurable rate (a console
// on a slow link asks for fewer maps). Publishing never blocks (PUB drops and counts);
// recording goes through the SessionRecorder's queue.
// Threading: every member is thread-safe.
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "core/common/sensor_frame.h"
#include "core/pipeline/perception_result.h"
#include "net/record/session_recorder.h"
#include "net/telemetry_messages.h"
#include "net/transport/telemetry_publisher.h"

namespace heed::robot {

struct StreamRates {  // Hz; 0 = off. Perception goes with every frame up to its rate.
  double perception = 30, maps = 5, image = 10, faces = 5, state = 10, stats = 1;
};

class TelemetryStreams {
 public:
  // publisher may be null (no network); the recorder is opened with startRecording().
  explicit TelemetryStreams(std::unique_ptr<net::TelemetryPublisher> publisher);
  ~TelemetryStreams();

  void setRates(const StreamRates& r);
  StreamRates rates() const;

  void frame(const core::SensorFrame& frame, const core::PerceptionResult& result);
  void state(const net::RobotState& state);
  void event(const net::EventMessage& event);
  void log(double stamp, net::LogLevel level, const std::string& text);
  void stats(double stamp, double perception_rate, double p50, double p95);

  // Closes the current recording, then opens the new one; `metadata` goes in as "heed.run".
  core::Status startRecording(const std::string& path,
                              const std::map<std::string, std::string>& metadata = {});
  core::Status stopRecording();
  bool recording() const;
  std::string recordingPath() const;
  // What went wrong with the current recording (a full disk, say): "" while it writes fine.
  std::string recordingError() const;
  // The same, but only the first time for each recording: for the one event and log line
  // that tell the operator.
  std::optional<std::string> newRecordingFailure();

  net::TelemetryPublisher* publisher() { return publisher_.get(); }
  std::string endpoint() const;

 private:
  bool due(double& last, double rate, double stamp);
  void publish(const char* topic, const std::string& payload);
  std::unique_ptr<net::TelemetryPublisher> publisher_;
  mutable std::mutex mu_;
  StreamRates rates_;
  double last_perception_ = -1e9, last_maps_ = -1e9, last_image_ = -1e9, last_faces_ = -1e9,
         last_state_ = -1e9, last_stats_ = -1e9;
  std::shared_ptr<net::SessionRecorder> recorder_;
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> last_counts_;  // sent, bytes
  double last_counts_stamp_ = -1;
  std::string recording_path_;
  bool recording_failure_told_ = false;
};

}  // namespace heed::robot
