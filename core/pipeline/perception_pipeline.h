#pragma once
// PerceptionPipeline: one sensor frame (stereo or RGB-D, with its stamp, PTU angles and robot
// pose) → depth → plan-view maps → likelihood → person candidates (bbox, colour, head ROI) →
// face verification → multi-person tracking → face attention → fuzzy interest, with
// per-stage timings
// (core/README.md §2–7, §9).
// No globals: several pipelines can run side by side, each used from one thread at a time.
// A bad frame returns an error and leaves the pipeline's state (tracks) untouched.
#include <optional>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/attention/face_attention.h"
#include "core/candidates/background_candidate_detector.h"
#include "core/candidates/candidate_detector.h"
#include "core/common/result.h"
#include "core/common/sensor_frame.h"
#include "core/faces/face_verifier.h"
#include "core/interest/interest_estimator.h"
#include "core/maps/plan_view_builder.h"
#include "core/pipeline/perception_options.h"
#include "core/pipeline/perception_result.h"
#include "core/stereo/stereo_matcher.h"
#include "core/tracking/multi_person_tracker.h"

namespace heed::core {

class PerceptionPipeline {
 public:
  // Validates the options and loads the face cascade (a missing file is an error here).
  static Result<PerceptionPipeline> create(const PerceptionOptions& options = {});
  // Move-only (its stages hold per-pipeline state); create() another one to run side by side.
  PerceptionPipeline(PerceptionPipeline&&) noexcept = default;
  PerceptionPipeline& operator=(PerceptionPipeline&&) noexcept = default;
  PerceptionPipeline(const PerceptionPipeline&) = delete;
  PerceptionPipeline& operator=(const PerceptionPipeline&) = delete;

  // One frame. Returns a fresh result (its maps are not shared with the pipeline).
  Result<PerceptionResult> process(const SensorFrame& frame);
  // One frame into `out`, reusing its buffers: after warm-up heed's code allocates nothing
  // per frame (core/README.md §12; the remaining allocations are inside OpenCV's
  // StereoSGBM::compute and CascadeClassifier::detectMultiScale, marked with ExternalCallScope),
  // except when more candidates, faces or confirmed people appear than were seen before. out.maps
  // are rewritten in place at the next call: clone them to keep them. Timings: wall and thread CPU
  // time per stage.
  Status process(const SensorFrame& frame, PerceptionResult& out);

  // Checks a frame without processing it (what process() would refuse, and why).
  Status checkFrame(const SensorFrame& frame) const;
  // camera optical frame → base_link used for a frame.
  Eigen::Isometry3d cameraPose(const SensorFrame& frame) const;

  void reset();  // forget all tracks (the background, once registered, is kept)
  // Background source: registers the background anew from the next frame on (the next
  // options().background.registration_frames frames yield no candidates). Error with the
  // likelihood source.
  Status reregisterBackground();
  // The background source, nullptr with the likelihood source.
  const BackgroundCandidateDetector* backgroundDetector() const {
    return background_ ? &*background_ : nullptr;
  }
  const PerceptionOptions& options() const { return options_; }
  const std::vector<Track>& tracks() const { return tracker_.tracks(); }
  // Last frame's intermediate images (for display and tests): depth (CV_32FC1 m for stereo,
  // the input depth for RGB-D), disparity (stereo, CV_16SC1 ×16).
  const cv::Mat& depth() const { return last_depth_; }
  const cv::Mat& disparity() const { return matcher_.disparity(); }
  const CandidateDetector& candidateDetector() const { return detector_; }
  const PlanViewBuilder& planViewBuilder() const { return builder_; }
  // When the face cascade runs (starts with options().face_schedule); its owner may change
  // the options between frames.
  FaceCheckSchedule& faceSchedule() { return face_schedule_; }
  const FaceCheckSchedule& faceSchedule() const { return face_schedule_; }
  // The interest rule base in use (nullptr when estimate_interest is off), e.g. to edit it.
  InterestEstimator* interestEstimator() { return interest_ ? &*interest_ : nullptr; }

 private:
  PerceptionPipeline(const PerceptionOptions& o, StereoMatcher m, PlanViewBuilder b,
                     CandidateDetector d, std::optional<BackgroundCandidateDetector> bg,
                     std::optional<FaceVerifier> f, std::optional<InterestEstimator> i);
  void findCandidates(const SensorFrame& f, const cv::Mat& depth, double depth_scale,
                      const Eigen::Isometry3d& cam, PerceptionResult& out);
  PerceptionOptions options_;
  StereoMatcher matcher_;
  PlanViewBuilder builder_;
  CandidateDetector detector_;
  std::optional<BackgroundCandidateDetector> background_;
  std::optional<FaceVerifier> faces_;
  MultiPersonTracker tracker_;
  FaceAttention attention_;
  std::optional<InterestEstimator> interest_;
  FaceCheckSchedule face_schedule_;
  size_t verifyFaces(const SensorFrame& f, const cv::Mat& image, const PinholeIntrinsics& k,
                     PerceptionResult& out);
  long frame_count_ = 0;
  cv::Mat stereo_depth_, last_depth_, grey_;
  std::vector<cv::Mat> crop_store_;            // memory of the face crops, per slot
  std::vector<InterestReport> spare_reports_;  // reports kept while fewer people are confirmed
  std::vector<Track> spare_tracks_;            // result tracks kept while fewer are tracked
};

}  // namespace heed::core
