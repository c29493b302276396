#include "robot/behaviours/pdetector_tracker.h"

namespace heed::robot {

PDetectorTracker::PDetectorTracker(FrameSource source, core::PerceptionPipeline pipeline,
                                   double rate_hz)
    : Agent("PDetectorTracker", {"perception.source"}, rate_hz),
      source_(std::move(source)),
      pipeline_(std::move(pipeline)),
      schedule_(pipeline_.faceSchedule().options()) {}

core::Status PDetectorTracker::setFaceSchedule(const core::FaceCheckScheduleOptions& o) {
  if (auto s = o.validate(); !s) return s;
  std::lock_guard lk(mu_);
  schedule_ = o;
  schedule_changed_ = true;
  return {};
}

core::FaceCheckScheduleOptions PDetectorTracker::faceSchedule() const {
  std::lock_guard lk(mu_);
  return schedule_;
}

core::Status PDetectorTracker::reregisterBackground() {
  if (pipeline_.options().detector != core::CandidateSource::Background)
    return core::makeError(
        "the background cannot be registered: perception finds candidates by "
        "likelihood (start heed-robot with --detector background)");
  std::lock_guard lk(mu_);
  reregister_ = true;
  return {};
}

bool PDetectorTracker::backgroundRegistering() const {
  std::lock_guard lk(mu_);
  return registering_ || reregister_;
}

std::string PDetectorTracker::lastError() const {
  std::lock_guard lk(mu_);
  return last_error_;
}

std::uint64_t PDetectorTracker::frames() const {
  std::lock_guard lk(mu_);
  return frames_;
}

std::uint64_t PDetectorTracker::failures() const {
  std::lock_guard lk(mu_);
  return failures_;
}

void PDetectorTracker::resetTracks() { pipeline_.reset(); }

void PDetectorTracker::handle(const AgentMessage& m) {
  if (m.type == "Reset") resetTracks();
  if (m.type == "RegisterBackground") (void)reregisterBackground();
}

void PDetectorTracker::tick(double now) {
  auto frame = source_();
  auto fail = [&](const std::string& why) {
    std::lock_guard lk(mu_);
    ++failures_;
    last_error_ = why;
  };
  if (!frame) return fail(frame.message());
  {
    std::lock_guard lk(mu_);
    if (schedule_changed_)
      (void)pipeline_.faceSchedule().setOptions(schedule_);  // validated on set
    schedule_changed_ = false;
    if (reregister_) (void)pipeline_.reregisterBackground();  // the source was checked on set
    reregister_ = false;
  }
  auto result = std::make_shared<core::PerceptionResult>();
  if (auto st = pipeline_.process(*frame, *result); !st) return fail(st.message());
  {
    std::lock_guard lk(mu_);
    ++frames_;
    last_error_.clear();
    registering_ = result->background_registering;
  }
  if (observer_) observer_(*frame, *result);
  AgentMessage m = message(msg::kPerception, now);
  m.perception = std::move(result);
  sendTo("perception", std::move(m));
}

}  // namespace heed::robot
