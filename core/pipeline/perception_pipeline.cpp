#include "core/pipeline/perception_pipeline.h"

#include "core/common/cpu_clock.h"
#include "core/common/reuse.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include <opencv2/imgproc.hpp>

namespace heed::core {

namespace {
using Clock = std::chrono::steady_clock;

// Wall and thread CPU time of one stage (two clock reads at each end).
class StageClock {
 public:
  StageClock() : wall_(Clock::now()), cpu_(threadCpuMs()) {}
  // Stores the time since construction (or the last lap) and restarts.
  void lap(double& wall_ms, double& cpu_ms) {
    const auto w = Clock::now();
    const double c = threadCpuMs();
    wall_ms = std::chrono::duration<double, std::milli>(w - wall_).count();
    cpu_ms = c - cpu_;
    wall_ = w;
    cpu_ = c;
  }

 private:
  Clock::time_point wall_;
  double cpu_;
};

// A size x type view of `store`, which grows (never shrinks; at least kMinCropSide square,
// with a quarter of headroom so that faces growing a pixel at a time do not reallocate each
// frame) to hold it: writing an image of that size into the view reuses the store's memory.
// The store is replaced first when a copy of an earlier view is still held elsewhere, so
// that copy is never overwritten.
constexpr int kMinCropSide = 96;  // px: a face 1.5 m away at 640x480
cv::Mat reusedView(cv::Mat& store, cv::Size size, int type) {
  if (store.u && CV_XADD(&store.u->refcount, 0) > 1) store = cv::Mat();
  if (store.empty() || store.type() != type || store.cols < size.width || store.rows < size.height)
    store.create(std::max({store.rows, size.height + size.height / 4, kMinCropSide}),
                 std::max({store.cols, size.width + size.width / 4, kMinCropSide}), type);
  return store(cv::Rect(cv::Point(0, 0), size));
}

// dst = src element by element, reusing dst's elements (and their vectors' buffers).
template <typename T>
void assignReusing(const std::vector<T>& src, std::vector<T>& dst, std::vector<T>& spare) {
  resizeReusing(dst, src.size(), spare);
  for (std::size_t i = 0; i < src.size(); ++i) dst[i] = src[i];
}
std::string sizeText(const cv::Mat& m) {
  return std::to_string(m.cols) + "x" + std::to_string(m.rows);
}
Status prefixed(const char* field, const Status& s) {
  if (s) return s;
  return makeError(std::string("options.") + field + ": " + s.message());
}
}  // namespace

Status PerceptionOptions::validate() const {
  if (auto s = prefixed("stereo", stereo.validate()); !s) return s;
  if (auto s = prefixed("plan_view", plan_view.validate()); !s) return s;
  if (auto s = prefixed("candidates", candidates.validate()); !s) return s;
  if (detector == CandidateSource::Background)
    if (auto s = prefixed("background", background.validate()); !s) return s;
  if (verify_faces)
    if (auto s = prefixed("faces", faces.validate()); !s) return s;
  if (auto s = prefixed("face_schedule", face_schedule.validate()); !s) return s;
  if (auto s = prefixed("tracker", tracker.validate()); !s) return s;
  if (estimate_attention)
    if (auto s = prefixed("attention", attention.validate()); !s) return s;
  if (auto s = prefixed("mount", mount.validate()); !s) return s;
  if (estimate_interest && interest_file.empty())
    return makeError("options.interest_file: empty (give the FLL rule base of the interest)");
  const auto& l = ptu_limits;
  if (!(std::isfinite(l.pan_min) && std::isfinite(l.pan_max) && l.pan_min < l.pan_max &&
        std::isfinite(l.tilt_min) && std::isfinite(l.tilt_max) && l.tilt_min < l.tilt_max))
    return makeError("options.ptu_limits: need finite pan_min < pan_max and tilt_min < tilt_max");
  if (reserve_people < 0 || reserve_people > 1000)
    return makeError("options.reserve_people: must be in [0, 1000], got " +
                     std::to_string(reserve_people));
  if (candidates.max_head_height > plan_view.h_max)
    return makeError("options.candidates.max_head_height must not exceed plan_view.h_max");
  return {};
}

PerceptionPipeline::PerceptionPipeline(const PerceptionOptions& o, StereoMatcher m,
                                       PlanViewBuilder b, CandidateDetector d,
                                       std::optional<BackgroundCandidateDetector> bg,
                                       std::optional<FaceVerifier> f,
                                       std::optional<InterestEstimator> i)
    : options_(o),
      matcher_(std::move(m)),
      builder_(std::move(b)),
      detector_(std::move(d)),
      background_(std::move(bg)),
      faces_(std::move(f)),
      tracker_(o.tracker),
      attention_(o.attention),
      interest_(std::move(i)),
      face_schedule_(o.face_schedule) {
  // Storage for reserve_people people, filled once here so that the first frames with them
  // allocate nothing: interest reports that hold a full trace, tracks whose colour model has
  // its bins, per-candidate flags.
  const auto n = static_cast<std::size_t>(o.reserve_people);
  const auto bins = static_cast<std::size_t>(o.candidates.color.binCount());
  face_schedule_.reserve(2 * n + 8);
  crop_store_.resize(o.copy_face_crops && faces_ ? n : 0);
  for (cv::Mat& m : crop_store_) m.create(kMinCropSide, kMinCropSide, CV_8UC3);
  spare_tracks_.resize(n);
  for (Track& t : spare_tracks_) t.color.bins.reserve(bins);
  spare_tracks_.reserve(2 * n + 8);
  if (interest_) {
    spare_reports_.resize(n);
    for (InterestReport& r : spare_reports_) interest_->evaluateOne(1.0, 0.0, -1.0, r);
    spare_reports_.reserve(2 * n + 8);
  }
}

Result<PerceptionPipeline> PerceptionPipeline::create(const PerceptionOptions& o) {
  if (auto s = o.validate(); !s) return s.error();
  // The padded left strip (StereoOptions::pad_left) gives the likelihood's person model the
  // people at the image's left edge. The background detector finds them half in the strip
  // without it, and the strip's extra mismatches on the far wall register as background and
  // hide a person there (Table I with it: 1 m 91.9 → 89.3 %, 5 m 64.2 → 49.9 %): no pad unless
  // asked for.
  StereoOptions stereo = o.stereo;
  if (o.detector == CandidateSource::Background && stereo.pad_left < 0) stereo.pad_left = 0;
  auto m = StereoMatcher::create(stereo);
  if (!m) return m.error();
  auto b = PlanViewBuilder::create(o.plan_view);
  if (!b) return b.error();
  auto d = CandidateDetector::create(o.candidates);
  if (!d) return d.error();
  std::optional<BackgroundCandidateDetector> bg;
  if (o.detector == CandidateSource::Background) {
    auto b2 = BackgroundCandidateDetector::create(o.background, o.candidates);
    if (!b2) return b2.error();
    bg.emplace(std::move(*b2));
  }
  std::optional<FaceVerifier> f;
  if (o.verify_faces) {
    auto fv = FaceVerifier::create(o.faces);
    if (!fv) return makeError("face verification: " + fv.message());
    f.emplace(std::move(*fv));
  }
  std::optional<InterestEstimator> interest;
  if (o.estimate_interest) {
    auto ie = InterestEstimator::fromFile(o.interest_file);
    if (!ie) return makeError("interest: " + ie.message());
    interest.emplace(std::move(*ie));
  }
  return PerceptionPipeline(o, std::move(*m), std::move(*b), std::move(*d), std::move(bg),
                            std::move(f), std::move(interest));
}

Eigen::Isometry3d PerceptionPipeline::cameraPose(const SensorFrame& frame) const {
  return frame.has_camera_pose ? frame.camera_to_base : cameraToBase(options_.mount, frame.ptu);
}

Status PerceptionPipeline::checkFrame(const SensorFrame& f) const {
  if (!std::isfinite(f.stamp)) return makeError("frame: the timestamp is not finite");
  if (!std::isfinite(f.odom_pose.x) || !std::isfinite(f.odom_pose.y) ||
      !std::isfinite(f.odom_pose.theta))
    return makeError("frame: the robot pose is not finite");
  if (auto s = options_.ptu_limits.check(f.ptu); !s) return makeError("frame: " + s.message());
  if (f.has_camera_pose && !f.camera_to_base.matrix().allFinite())
    return makeError("frame: the camera pose is not finite");
  if (f.kind == FrameKind::Stereo) {
    if (auto s = f.stereo.validate(); !s) return makeError("frame: " + s.message());
    if (f.left.empty() || f.right.empty())
      return makeError(std::string("frame: the ") + (f.left.empty() ? "left" : "right") +
                       " stereo image is empty");
    for (const cv::Mat* m : {&f.left, &f.right})
      if (m->type() != CV_8UC1 && m->type() != CV_8UC3)
        return makeError(
            "frame: stereo images must be 8-bit grey or BGR (CV_8UC1/CV_8UC3), got "
            "type " +
            std::to_string(m->type()));
    if (f.left.size() != f.right.size())
      return makeError("frame: the left (" + sizeText(f.left) + ") and right (" +
                       sizeText(f.right) + ") stereo images differ in size");
    if (f.left.type() != f.right.type())
      return makeError("frame: the left and right stereo images differ in type");
    const auto& k = f.stereo.left;
    if (f.left.cols != k.width || f.left.rows != k.height)
      return makeError("frame: the stereo images are " + sizeText(f.left) +
                       " but the calibration is for " + std::to_string(k.width) + "x" +
                       std::to_string(k.height));
    return {};
  }
  if (auto s = f.rgbd.validate(); !s) return makeError("frame: " + s.message());
  if (f.color.empty()) return makeError("frame: the colour image is empty");
  if (f.depth.empty()) return makeError("frame: the depth image is empty");
  if (f.color.type() != CV_8UC3 && f.color.type() != CV_8UC1)
    return makeError("frame: the colour image must be 8-bit BGR (CV_8UC3) or grey, got type " +
                     std::to_string(f.color.type()));
  if (f.depth.type() != CV_16UC1 && f.depth.type() != CV_32FC1)
    return makeError(
        "frame: the depth image must be CV_16UC1 (× depth_scale m) or CV_32FC1 (m), "
        "got type " +
        std::to_string(f.depth.type()));
  if (f.color.size() != f.depth.size())
    return makeError("frame: the colour (" + sizeText(f.color) + ") and depth (" +
                     sizeText(f.depth) + ") images differ in size");
  const auto& k = f.rgbd.intrinsics;
  if (f.depth.cols != k.width || f.depth.rows != k.height)
    return makeError("frame: the images are " + sizeText(f.depth) + " but the intrinsics are for " +
                     std::to_string(k.width) + "x" + std::to_string(k.height));
  return {};
}

Result<PerceptionResult> PerceptionPipeline::process(const SensorFrame& frame) {
  PerceptionResult r;
  if (auto s = process(frame, r); !s) return s.error();
  return r;
}

namespace {
// A result seen for the first time gets room for `people` people (once).
void reservePeople(PerceptionResult& out, std::size_t people) {
  if (out.tracks.capacity() < people) out.tracks.reserve(2 * people + 8);
  if (out.interest.capacity() < people) out.interest.reserve(2 * people + 8);
  if (out.faces.capacity() < people) out.faces.reserve(people);
}

// The camera's heading on the floor (rad, base_link); 0 when it looks straight down or up.
double cameraHeading(const Eigen::Isometry3d& cam) {
  const Eigen::Vector3d fwd = cam.linear() * Eigen::Vector3d::UnitZ();
  return std::hypot(fwd.x(), fwd.y()) > 1e-6 ? std::atan2(fwd.y(), fwd.x()) : 0.0;
}
}  // namespace

Status PerceptionPipeline::process(const SensorFrame& f, PerceptionResult& out) {
  StageClock whole;
  if (auto s = checkFrame(f); !s) return s;
  reservePeople(out, static_cast<std::size_t>(options_.reserve_people));
  StageTimings tm;
  StageCpuTimings& cpu = tm.cpu;

  // Depth.
  const cv::Mat* depth = &f.depth;
  double depth_scale = f.rgbd.depth_scale;
  const PinholeIntrinsics& k = f.intrinsics();
  if (f.kind == FrameKind::Stereo) {
    StageClock stereo;
    if (auto s = matcher_.computeDepth(f.left, f.right, f.stereo, stereo_depth_); !s)
      return makeError("frame: " + s.message());
    depth = &stereo_depth_;
    depth_scale = 1.0;
    stereo.lap(tm.stereo, cpu.stereo);
  }

  // Plan-view maps in a frame turned with the camera's heading.
  StageClock stage;
  const Eigen::Isometry3d cam = cameraPose(f);
  const double yaw = options_.map_follows_camera ? cameraHeading(cam) : 0.0;
  if (auto s = builder_.build(*depth, depth_scale, k, cam, yaw, out.maps); !s)
    return makeError("frame: " + s.message());
  stage.lap(tm.projection, cpu.projection);

  // Candidates, from the likelihood map or from the objects above the background.
  findCandidates(f, *depth, depth_scale, cam, out);
  const cv::Mat& image = f.image();
  stage.lap(tm.candidates, cpu.candidates);

  size_t face_count = 0;
  out.face_checks = 0;
  if (faces_) face_count = verifyFaces(f, image, k, out);
  out.faces.resize(face_count);
  stage.lap(tm.faces, cpu.faces);

  // Tracking in odom.
  tracker_.update(f.stamp, out.candidates, out.events,
                  Eigen::Vector3d(f.odom_pose.x, f.odom_pose.y, f.odom_pose.theta));
  if (faces_) face_schedule_.record(f.stamp, tracker_.tracks());
  stage.lap(tm.tracking, cpu.tracking);

  // Face attention of the tracks (skin in the head ROI against the expected face area).
  if (options_.estimate_attention && image.type() == CV_8UC3) {
    attention_.update(image, tracker_.mutableTracks(), out.candidates, k, f.stamp, *depth,
                      depth_scale);
    for (const auto& e : out.events)
      if (e.type == TrackEventType::PersonLost) attention_.forget(e.track_id);
  }
  stage.lap(tm.attention, cpu.attention);

  // Interest of the confirmed tracks (written onto the tracks), the reports refilled in place.
  if (interest_)
    interest_->evaluateFrame(tracker_.mutableTracks(), out.interest, &spare_reports_);
  else
    out.interest.clear();
  stage.lap(tm.interest, cpu.interest);

  assignReusing(tracker_.tracks(), out.tracks, spare_tracks_);
  for (auto& crop : out.faces)
    for (const auto& t : out.tracks)
      if (t.matched && t.candidate_index == crop.candidate_index) crop.track_id = t.id;
  out.frame = frame_count_++;
  out.stamp = f.stamp;
  last_depth_ = *depth;
  whole.lap(tm.total, cpu.total);
  out.timings = tm;
  return {};
}

void PerceptionPipeline::findCandidates(const SensorFrame& f, const cv::Mat& depth,
                                        double depth_scale, const Eigen::Isometry3d& cam,
                                        PerceptionResult& out) {
  const Eigen::Vector2d camera_xy = cam.translation().head<2>();
  const cv::Mat& image = f.image();
  const cv::Mat bgr = image.type() == CV_8UC3 ? image : cv::Mat();
  const PinholeIntrinsics& k = f.intrinsics();
  if (background_) {
    const auto& pv = options_.plan_view;
    const BackgroundFrame bf{DepthImage{depth, depth_scale, pv.z_min, pv.z_max},
                             k,
                             cam,
                             f.odom_pose,
                             builder_.pixelCells(),
                             builder_.pixelHeights()};
    out.background_registering = background_->registering();
    background_->detect(bf, out.maps, camera_xy, out.candidates);
    out.background_frames = background_->registeredFrames();
    detector_.describe(background_->regions(), bgr, depth, depth_scale,
                       background_->foregroundCells(), builder_.pixelHeights(), k, cam,
                       out.candidates);
  } else {
    out.background_frames = -1;
    out.background_registering = false;
    detector_.detect(out.maps, camera_xy, out.candidates);
    detector_.describe(bgr, depth, depth_scale, builder_.pixelCells(), builder_.pixelHeights(), k,
                       cam, out.candidates);
  }
  for (auto& c : out.candidates) c.odom = baseToOdom2D(f.odom_pose, c.base);
}

Status PerceptionPipeline::reregisterBackground() {
  if (!background_)
    return makeError(
        "the background cannot be registered: this pipeline finds candidates by "
        "likelihood (set the detector to background)");
  background_->reregister();
  return {};
}

const char* candidateSourceName(CandidateSource s) {
  return s == CandidateSource::Background ? "background" : "likelihood";
}

bool parseCandidateSource(const std::string& text, CandidateSource& out) {
  if (text == "likelihood")
    out = CandidateSource::Likelihood;
  else if (text == "background")
    out = CandidateSource::Background;
  else
    return false;
  return true;
}

// Face verification on head-sized candidates, as the face-check schedule allows. The crops
// are refilled in place (see FaceCrop::bgr): no allocation once as many faces of that size
// have been seen. Returns how many faces were found.
size_t PerceptionPipeline::verifyFaces(const SensorFrame& f, const cv::Mat& image,
                                       const PinholeIntrinsics& k, PerceptionResult& out) {
  size_t face_count = 0;
  const cv::Mat* grey = &image;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey_, cv::COLOR_BGR2GRAY);
    grey = &grey_;
  }
  face_schedule_.plan(f.stamp, out.candidates, tracker_.tracks());
  for (size_t i : face_schedule_.order()) {
    PersonCandidate& c = out.candidates[i];
    if (!c.head_sized || c.head_roi.empty()) continue;
    const auto decision = face_schedule_.next(i);
    if (decision == FaceCheckSchedule::Decision::Stop) break;
    if (decision == FaceCheckSchedule::Decision::Skip) continue;
    ++out.face_checks;
    const auto face = faces_->verify(*grey, c.head_roi, c.distance, k.fx);
    if (!face) continue;
    c.face = true;
    c.face_rect = *face;
    if (face_count == out.faces.size()) out.faces.emplace_back();
    if (face_count == crop_store_.size()) crop_store_.emplace_back();
    FaceCrop& crop = out.faces[face_count];
    crop.track_id = -1;
    crop.candidate_index = static_cast<int>(i);
    crop.rect = *face;
    crop.bgr.release();  // drop this frame's hold on the store before reusing it
    if (options_.copy_face_crops) {
      const cv::Mat pixels = image(*face & cv::Rect(0, 0, image.cols, image.rows));
      crop.bgr = reusedView(crop_store_[face_count], pixels.size(), pixels.type());
      pixels.copyTo(crop.bgr);
    }
    ++face_count;
  }
  return face_count;
}

void PerceptionPipeline::reset() {
  face_schedule_.reset();
  tracker_.reset();
  attention_.reset();
  frame_count_ = 0;
}

}  // namespace heed::core
