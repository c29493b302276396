#include "core/attention/face_attention.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/common/depth_image.h"

namespace heed::core {

Status FaceAttentionOptions::validate() const {
  auto bad = [](const std::string& w) { return Status(makeError("FaceAttentionOptions: " + w)); };
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(build_max_distance))
    return bad("build_max_distance (m) must be > 0, got " + std::to_string(build_max_distance));
  if (!positive(tau) || tau > 2)
    return bad("tau (H-S distance) must be in (0, 2], got " + std::to_string(tau));
  if (!positive(face_area) || face_area > 1)
    return bad("face_area (A_f, m^2) must be in (0, 1], got " + std::to_string(face_area));
  if (!std::isfinite(smoothing) || smoothing < 0)
    return bad("smoothing (s, EMA time constant) must be >= 0, got " + std::to_string(smoothing));
  if (!std::isfinite(depth_band) || depth_band < 0)
    return bad("depth_band (m) must be >= 0 (0 = off), got " + std::to_string(depth_band));
  if (auto st = skinOptions().validate(); !st) return bad(st.message());
  return {};
}

SkinModelOptions FaceAttentionOptions::skinOptions() const {
  SkinModelOptions s;
  s.dark_limit = dark_limit;
  s.bright_limit = bright_limit;
  return s;
}

FaceAttention::FaceAttention(const FaceAttentionOptions& options) : options_(options) {}

Result<FaceAttention> FaceAttention::create(const FaceAttentionOptions& options) {
  if (auto st = options.validate(); !st) return st.error();
  return FaceAttention(options);
}

FaceAttention::Person* FaceAttention::find(int id) {
  for (Person& p : people_)
    if (p.id == id) return &p;
  return nullptr;
}
const FaceAttention::Person* FaceAttention::find(int id) const {
  for (const Person& p : people_)
    if (p.id == id) return &p;
  return nullptr;
}

void FaceAttention::forget(int track_id) {
  people_.erase(std::remove_if(people_.begin(), people_.end(),
                               [&](const Person& p) { return p.id == track_id; }),
                people_.end());
}

const std::string& FaceAttention::lastRefusal(int track_id) const {
  static const std::string kNone;
  const Person* p = find(track_id);
  return p ? p->refusal : kNone;
}

bool FaceAttention::hasSkinModel(int track_id) const {
  const Person* p = find(track_id);
  return p && p->has_model;
}

double FaceAttention::medianDepth(const cv::Mat& depth, double depth_scale, const cv::Rect& r) {
  const DepthImage d{depth, depth_scale, 0.0, std::numeric_limits<double>::infinity()};
  depths_.clear();
  for (int v = r.y; v < r.y + r.height; ++v)
    for (int u = r.x; u < r.x + r.width; ++u)
      if (const float z = d.metresAt(v, u); d.valid(z)) depths_.push_back(z);
  if (depths_.empty()) return 0;
  auto mid = depths_.begin() + std::ptrdiff_t(depths_.size() / 2);
  std::nth_element(depths_.begin(), mid, depths_.end());
  return *mid;
}

// Skin pixels of the head: the ROI, narrowed to the extent of the head's own points
// (head_rect, grown sideways and upwards by a quarter of its size and down to the chin: not the
// neck or the shoulders) when the candidate has them. With a depth image, pixels at a known depth
// away from the head's (the median over head_rect) are background and not counted.
int FaceAttention::countSkin(const Person& p, const cv::Mat& bgr, const cv::Rect& roi,
                             const PersonCandidate& c, const cv::Mat& depth, double depth_scale) {
  const cv::Rect& h = c.head_rect;
  cv::Rect region = roi;
  if (h.area() > 0) {
    // head_rect spans the top head_band (0.2 m) of the points; the chin is 0.22–0.24 m below
    // the crown, so the region reaches 15 % below it; the neck below is not face.
    const int mx = h.width / 4, top = h.height / 4, bottom = (h.height * 3 + 19) / 20;
    const cv::Rect grown(h.x - mx, h.y - top, h.width + 2 * mx, h.height + top + bottom);
    if ((grown & roi).area() > 0) region = grown & roi;
  }
  const bool use_depth = options_.depth_band > 0 && h.area() > 0 && depth.size() == bgr.size() &&
                         (depth.type() == CV_32FC1 || depth.type() == CV_16UC1);
  const double z = use_depth ? medianDepth(depth, depth_scale, h & region) : 0.0;
  if (z <= 0) return p.model.countSkin(bgr(region), options_.tau);
  return p.model.countSkin(bgr(region), options_.tau, depth(region), depth_scale,
                           z - options_.depth_band, z + options_.depth_band);
}

void FaceAttention::update(const cv::Mat& bgr, std::vector<Track>& tracks,
                           const std::vector<PersonCandidate>& candidates,
                           const PinholeIntrinsics& K, double stamp, const cv::Mat& depth,
                           double depth_scale) {
  // Tracks that are gone take their models with them.
  people_.erase(std::remove_if(people_.begin(), people_.end(),
                               [&](const Person& p) {
                                 return std::none_of(tracks.begin(), tracks.end(),
                                                     [&](const Track& t) { return t.id == p.id; });
                               }),
                people_.end());
  const bool image_ok = !bgr.empty() && bgr.type() == CV_8UC3;
  // medianDepth's scratch holds at most a frame: reserved once, no allocation per frame after.
  if (image_ok && depths_.capacity() < bgr.total()) depths_.reserve(bgr.total());
  const cv::Rect frame(0, 0, bgr.cols, bgr.rows);
  for (Track& t : tracks) {
    Person* p = find(t.id);
    const bool matched =
        t.matched && t.candidate_index >= 0 && size_t(t.candidate_index) < candidates.size();
    if (!image_ok || !matched) {
      t.attention = p ? p->attention : -1;
      continue;
    }
    const PersonCandidate& c = candidates[size_t(t.candidate_index)];
    const double z = c.distance > 0 ? c.distance : t.base.norm();

    // Build or refresh the skin model from a verified face near enough.
    if (c.face && z <= options_.build_max_distance) {
      const cv::Rect fr = c.face_rect & frame;
      if (!p) {
        people_.push_back({});
        p = &people_.back();
        p->id = t.id;
      }
      auto m = fr.area() > 0 ? SkinModel::fromFace(bgr(fr), options_.skinOptions())
                             : Result<SkinModel>(makeError(
                                   "no skin model: the face rectangle lies outside the image"));
      if (m.ok()) {
        p->model = *m;
        p->has_model = true;
        p->refusal.clear();
      } else {
        p->refusal = m.message();
      }
    }
    if (!p || !p->has_model) {
      t.attention = -1;
      continue;
    }
    const cv::Rect roi = (c.head_roi.area() > 0 ? c.head_roi : t.head_roi) & frame;
    const int n = roi.area() > 0 ? countSkin(*p, bgr, roi, c, depth, depth_scale) : 0;
    const double raw = faceAttention(n, z, K.fx, K.fy, options_.face_area);
    if (p->attention < 0 || options_.smoothing <= 0) {
      p->attention = raw;
    } else {
      const double dt = std::max(0.0, stamp - p->stamp);
      const double a = 1.0 - std::exp(-dt / options_.smoothing);
      p->attention += a * (raw - p->attention);
    }
    p->stamp = stamp;
    t.attention = p->attention;
  }
}

}  // namespace heed::core
