#pragma once
// PDetector & Tracker (multi-agent paper §3–4): at the camera rate, grabs a frame, runs the
// perception pipeline (candidates, faces, tracks, attention, interest) and sends the result
// to every agent offering the "perception" service. It always runs: skills read its results,
// and consoles see the people whether or not a skill is active.
// Threading: as Agent. lastError() and frames() from any thread.
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "core/pipeline/perception_pipeline.h"
#include "robot/agents/agent.h"

namespace heed::robot {

using FrameSource = std::function<core::Result<core::SensorFrame>()>;

class PDetectorTracker final : public Agent {
 public:
  PDetectorTracker(FrameSource source, core::PerceptionPipeline pipeline, double rate_hz);
  // The interest rule base in use (nullptr when interest estimation is off); edits apply
  // from the next frame on (every frame reads one snapshot).
  core::InterestEstimator* interest() { return pipeline_.interestEstimator(); }
  const core::PerceptionOptions& options() const { return pipeline_.options(); }
  // The face-check schedule the detector owns (when the cascade runs, core/README.md §5): a change
  // is validated here (refused: nothing changes) and applied before the next frame.
  core::Status setFaceSchedule(const core::FaceCheckScheduleOptions& o);
  core::FaceCheckScheduleOptions faceSchedule() const;
  // Background source (PerceptionOptions::detector): registers the background anew from the
  // next frame on (also on a "RegisterBackground" message). Refused with the likelihood source.
  core::Status reregisterBackground();
  // Whether the last frame was a background registration frame.
  bool backgroundRegistering() const;
  std::string lastError() const;
  std::uint64_t frames() const;
  std::uint64_t failures() const;
  // Called on the agent's thread with each frame and its result, before the result is sent
  // (the server records and publishes from here).
  using Observer = std::function<void(const core::SensorFrame&, const core::PerceptionResult&)>;
  void setObserver(Observer o) { observer_ = std::move(o); }
  void resetTracks();  // from the agent's thread (a Reset message) — forgets every track

 private:
  void handle(const AgentMessage& m) override;
  void tick(double now) override;
  FrameSource source_;
  core::PerceptionPipeline pipeline_;
  Observer observer_;
  mutable std::mutex mu_;
  std::string last_error_;
  std::uint64_t frames_ = 0, failures_ = 0;
  core::FaceCheckScheduleOptions schedule_;  // what the pipeline uses from the next frame
  bool schedule_changed_ = false;
  bool reregister_ = false;   // applied before the next frame
  bool registering_ = false;  // the last frame's background_registering
};

}  // namespace heed::robot
