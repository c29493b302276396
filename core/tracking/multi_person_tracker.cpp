#include "core/tracking/multi_person_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/geometry/frames.h"

namespace heed::core {

namespace {
constexpr double kTwoPi32 = 15.749609945653303;  // (2π)^{3/2}

bool finiteVec(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
}  // namespace

Status TrackerOptions::validate() const {
  auto bad = [](const std::string& what) { return Status(makeError("TrackerOptions: " + what)); };
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(q2))
    return bad("q2 (process noise variance per second) must be > 0, got " + std::to_string(q2));
  if (!positive(r2))
    return bad("r2 (measurement variance, m^2) must be > 0, got " + std::to_string(r2));
  if (!positive(sigma_c))
    return bad("sigma_c (colour term sigma) must be > 0, got " + std::to_string(sigma_c));
  if (!positive(gate))
    return bad("gate (theta_v, on the likelihood density S) must be > 0, got " +
               std::to_string(gate));
  if (!positive(drop_after))
    return bad("drop_after (s) must be > 0, got " + std::to_string(drop_after));
  if (!positive(max_sigma))
    return bad("max_sigma (m) must be > 0, got " + std::to_string(max_sigma));
  if (!std::isfinite(color_update) || color_update < 0 || color_update > 1)
    return bad("color_update (lambda_c) must be in [0, 1], got " + std::to_string(color_update));
  if (!positive(initial_velocity_sigma))
    return bad("initial_velocity_sigma (m/s) must be > 0, got " +
               std::to_string(initial_velocity_sigma));
  auto nonNegative = [](double v) { return std::isfinite(v) && v >= 0; };
  if (!nonNegative(reassociate_noise))
    return bad("reassociate_noise (m, 0 = no second association pass) must be >= 0, got " +
               std::to_string(reassociate_noise));
  if (!nonNegative(max_speed))
    return bad("max_speed (m/s) must be >= 0, got " + std::to_string(max_speed));
  if (!std::isfinite(reassociate_max_color) || reassociate_max_color < 0 ||
      reassociate_max_color > 1)
    return bad("reassociate_max_color (Bhattacharyya distance) must be in [0, 1], got " +
               std::to_string(reassociate_max_color));
  if (!nonNegative(birth_exclusion))
    return bad("birth_exclusion (m, 0 = off) must be >= 0, got " + std::to_string(birth_exclusion));
  if (!nonNegative(reid_window))
    return bad("reid_window (s, 0 = no re-identification) must be >= 0, got " +
               std::to_string(reid_window));
  if (!std::isfinite(reid_max_color) || reid_max_color < 0 || reid_max_color > 1)
    return bad("reid_max_color (Bhattacharyya distance) must be in [0, 1], got " +
               std::to_string(reid_max_color));
  // The gate must be reachable: no track does better than a perfect match with p = r
  // (P → 0), whose S is the normaliser, so θv has to stay below it.
  const double best = 1.0 / (kTwoPi32 * r2 * sigma_c);
  if (gate >= best)
    return bad("gate " + std::to_string(gate) +
               " can never be passed: the largest likelihood with r2 = " + std::to_string(r2) +
               " and sigma_c = " + std::to_string(sigma_c) + " is " + std::to_string(best));
  return {};
}

MultiPersonTracker::MultiPersonTracker(const TrackerOptions& options) : options_(options) {
  kf_.q2 = options_.q2;
  kf_.r2 = options_.r2;
  // Births, drops and re-identification pass colour buffers around instead of allocating.
  tracks_.reserve(64);
  memory_.reserve(256);
  spare_bins_.reserve(512);
}

std::vector<float> MultiPersonTracker::takeBins(const std::vector<float>& src) {
  if (spare_bins_.empty() && !bins_prepared_ && !src.empty()) {
    // Once, at the first colour model: buffers for as many births as a busy scene has
    // before drops and expired memories hand theirs back.
    bins_prepared_ = true;
    spare_bins_.resize(64);
    for (auto& b : spare_bins_) b.reserve(src.size());
  }
  if (spare_bins_.empty()) return src;
  std::vector<float> b = std::move(spare_bins_.back());
  spare_bins_.pop_back();
  b.assign(src.begin(), src.end());
  return b;
}

void MultiPersonTracker::keepBins(std::vector<float>&& bins) {
  if (bins.capacity() > 0 && spare_bins_.size() < spare_bins_.capacity())
    spare_bins_.push_back(std::move(bins));
}

Result<MultiPersonTracker> MultiPersonTracker::create(const TrackerOptions& options) {
  if (auto st = options.validate(); !st) return st.error();
  return MultiPersonTracker(options);
}

void MultiPersonTracker::reset() {
  tracks_.clear();
  memory_.clear();
  next_id_ = 1;
  has_stamp_ = false;
  last_stamp_ = 0;
}

double MultiPersonTracker::likelihood(const Track& track, const PersonCandidate& c) const {
  if (!finiteVec(c.odom)) return 0;
  const Eigen::Matrix2d S = kf_.innovation(track.P);
  const double px2 = S(0, 0), py2 = S(1, 1);
  const double dx = c.odom.x() - track.x(0), dy = c.odom.y() - track.x(1);
  double b = 0;  // unknown colour: uninformative
  if (!c.color.empty() && !track.color.empty()) b = bhattacharyya(c.color, track.color);
  const double sc = options_.sigma_c;
  const double m2 = dx * dx / px2 + dy * dy / py2 + b * b / (sc * sc);
  return std::exp(-0.5 * m2) / (kTwoPi32 * std::sqrt(px2 * py2) * sc);
}

double MultiPersonTracker::reach(double unseen) const {
  return options_.reassociate_noise + options_.max_speed * std::max(0.0, unseen);
}

double MultiPersonTracker::colorDistance(const ColorModel& a, const ColorModel& b) const {
  return a.empty() || b.empty() ? 0.0 : bhattacharyya(a, b);  // unknown colour: uninformative
}

bool MultiPersonTracker::reassociable(const Track& track, const PersonCandidate& c, double now,
                                      double& cost) const {
  if (!finiteVec(c.odom) || !track.x.allFinite()) return false;
  // Near the prediction, or near where it was last seen: a lost track's constant-velocity
  // prediction runs on while the person may have stopped or turned.
  const double d =
      std::min((c.odom - track.x.head<2>()).norm(), (c.odom - track.last_position).norm());
  if (d > reach(now - track.last_seen)) return false;
  const double b = colorDistance(c.color, track.color);
  if (b > options_.reassociate_max_color) return false;
  const Eigen::Matrix2d S = kf_.innovation(track.P);
  const double sc = options_.sigma_c;
  cost = d * d / std::max(S(0, 0), S(1, 1)) + b * b / (sc * sc);
  return true;
}

void MultiPersonTracker::reassociate(const std::vector<PersonCandidate>& candidates, double now) {
  if (!(options_.reassociate_noise > 0)) return;
  rows_.clear();
  cols_.clear();
  for (size_t t = 0; t < tracks_.size(); ++t)
    if (row_to_col_[t] < 0) rows_.push_back(t);
  for (size_t c = 0; c < candidates.size(); ++c)
    if (!cand_used_[c]) cols_.push_back(c);
  if (rows_.empty() || cols_.empty()) return;
  const double inf = std::numeric_limits<double>::infinity();
  auto cost2 = reusedMatrix(cost2_, Eigen::Index(rows_.size()), Eigen::Index(cols_.size()));
  bool any = false;
  for (size_t i = 0; i < rows_.size(); ++i)
    for (size_t j = 0; j < cols_.size(); ++j) {
      double cost = 0;
      const bool ok = reassociable(tracks_[rows_[i]], candidates[cols_[j]], now, cost);
      cost2(Eigen::Index(i), Eigen::Index(j)) = ok ? cost : inf;
      any |= ok;
    }
  if (!any) return;
  solver_.solve(cost2, row_to_col2_);
  for (size_t i = 0; i < rows_.size(); ++i) {
    const int j = row_to_col2_[i];
    if (j < 0) continue;
    row_to_col_[rows_[i]] = int(cols_[size_t(j)]);
    cand_used_[cols_[size_t(j)]] = 1;
  }
}

bool MultiPersonTracker::isDuplicate(const PersonCandidate& c) const {
  if (!(options_.birth_exclusion > 0)) return false;
  for (const Track& tr : tracks_)
    if (tr.matched && (c.odom - tr.x.head<2>()).norm() <= options_.birth_exclusion &&
        colorDistance(c.color, tr.color) <= options_.reassociate_max_color)
      return true;
  return false;
}

void MultiPersonTracker::reidentify(const std::vector<PersonCandidate>& candidates, double now) {
  // Forget what is too old, then assign the remembered tracks to the candidates that would
  // start a track (birth_id_[c] = −1 marks a candidate that starts none).
  size_t kept = 0;
  for (size_t i = 0; i < memory_.size(); ++i) {
    if (now - memory_[i].last_seen > options_.reid_window) {
      keepBins(std::move(memory_[i].color.bins));
      continue;
    }
    if (kept != i) memory_[kept] = std::move(memory_[i]);
    ++kept;
  }
  memory_.resize(kept);
  if (memory_.empty()) return;
  cols_.clear();
  for (size_t c = 0; c < candidates.size(); ++c)
    if (birth_id_[c] == 0) cols_.push_back(c);
  if (cols_.empty()) return;
  const double inf = std::numeric_limits<double>::infinity();
  const double sc = options_.sigma_c;
  auto cost2 = reusedMatrix(cost2_, Eigen::Index(memory_.size()), Eigen::Index(cols_.size()));
  bool any = false;
  for (size_t i = 0; i < memory_.size(); ++i)
    for (size_t j = 0; j < cols_.size(); ++j) {
      const Remembered& m = memory_[i];
      const PersonCandidate& c = candidates[cols_[j]];
      const double d = (c.odom - m.position).norm(), r = reach(now - m.last_seen);
      // Both colours are needed: without them nothing says it is the same person.
      const double b = m.color.empty() || c.color.empty() ? 1.0 : bhattacharyya(m.color, c.color);
      const bool ok = d <= r && b <= options_.reid_max_color;
      cost2(Eigen::Index(i), Eigen::Index(j)) = ok ? b * b / (sc * sc) + (d / r) * (d / r) : inf;
      any |= ok;
    }
  if (!any) return;
  solver_.solve(cost2, row_to_col2_);
  for (size_t i = 0; i < memory_.size(); ++i)
    if (row_to_col2_[i] >= 0)
      birth_id_[cols_[size_t(row_to_col2_[i])]] = int(i) + 1;  // 1-based slot
}

void MultiPersonTracker::update(double stamp, const std::vector<PersonCandidate>& candidates,
                                std::vector<TrackEvent>& events) {
  run(stamp, candidates, events, nullptr);
}

void MultiPersonTracker::update(double stamp, const std::vector<PersonCandidate>& candidates,
                                std::vector<TrackEvent>& events,
                                const Eigen::Vector3d& robot_pose_odom) {
  run(stamp, candidates, events, &robot_pose_odom);
}

bool MultiPersonTracker::isPerson(const Track& t) const {
  return t.face_seen || !options_.require_face;
}

// A track takes what this frame's candidate says about the person.
void MultiPersonTracker::adopt(Track& tr, const PersonCandidate& cand, int c, double now) {
  tr.matched = true;
  tr.candidate_index = c;
  tr.last_seen = now;
  tr.last_position = cand.odom;
  tr.height = cand.height_region;
  tr.bbox = cand.bbox;
  tr.head_roi = cand.head_roi;
  tr.base = cand.base;
}

// The frame's time: a stamp that is not finite or goes backwards gives dt = 0.
double MultiPersonTracker::advanceClock(double stamp) {
  double dt = 0;
  if (std::isfinite(stamp)) {
    if (has_stamp_ && stamp > last_stamp_) dt = stamp - last_stamp_;
    if (!has_stamp_ || stamp > last_stamp_) last_stamp_ = stamp;
    has_stamp_ = true;
  }
  return dt;
}

// 1. Predict every track with the real dt.
void MultiPersonTracker::predictAll(double dt) {
  predicted_.resize(tracks_.size());
  for (size_t t = 0; t < tracks_.size(); ++t) {
    kf_.predict(tracks_[t].x, tracks_[t].P, dt);
    predicted_[t] = tracks_[t].x.head<2>();
  }
}

// 2. Cost −log S over the valid pairs (S > θv), forbidden otherwise; then the second pass.
void MultiPersonTracker::associate(const std::vector<PersonCandidate>& candidates, double now) {
  const size_t nt = tracks_.size(), nc = candidates.size();
  cand_used_.assign(nc, 0);
  row_to_col_.assign(nt, -1);
  if (nt == 0 || nc == 0) return;
  auto cost = reusedMatrix(cost_, Eigen::Index(nt), Eigen::Index(nc));
  const double inf = std::numeric_limits<double>::infinity();
  for (size_t t = 0; t < nt; ++t)
    for (size_t c = 0; c < nc; ++c) {
      const double s = likelihood(tracks_[t], candidates[c]);
      cost(Eigen::Index(t), Eigen::Index(c)) = s > options_.gate ? -std::log(s) : inf;
    }
  solver_.solve(cost, row_to_col_);
  for (size_t t = 0; t < nt; ++t)
    if (row_to_col_[t] >= 0) cand_used_[size_t(row_to_col_[t])] = 1;
  reassociate(candidates, now);
}

// 3. Correct matched tracks; the others are lost for this frame (their prediction stands).
void MultiPersonTracker::correctMatched(const std::vector<PersonCandidate>& candidates, double now,
                                        std::vector<TrackEvent>& events) {
  for (size_t t = 0; t < tracks_.size(); ++t) {
    Track& tr = tracks_[t];
    const int c = row_to_col_[t];
    tr.face_this_frame = false;
    if (c < 0) {
      tr.matched = false;
      tr.candidate_index = -1;
      tr.state = TrackState::Lost;
      continue;
    }
    const PersonCandidate& cand = candidates[size_t(c)];
    kf_.update(tr.x, tr.P, cand.odom);
    if (!cand.color.empty()) blendColorModel(tr.color, cand.color, options_.color_update);
    adopt(tr, cand, c, now);
    const bool was_person = isPerson(tr);
    if (cand.face) {
      tr.face_this_frame = true;
      tr.face_seen = true;
    }
    tr.state = isPerson(tr) ? TrackState::Confirmed : TrackState::Tentative;
    if (isPerson(tr) && !was_person)
      events.push_back({TrackEventType::PersonDetected, tr.id, now, tr.x.head<2>(), predicted_[t],
                        tr.sigma(), true});
  }
}

// 4. Drop tracks unseen too long or too uncertain (PersonLost for persons); what has a colour
// is remembered for re-identification.
void MultiPersonTracker::dropStale(double now, std::vector<TrackEvent>& events) {
  size_t keep = 0;
  for (size_t t = 0; t < tracks_.size(); ++t) {
    Track& tr = tracks_[t];
    const bool drop = !tr.matched && (now - tr.last_seen > options_.drop_after ||
                                      tr.sigma() > options_.max_sigma || !tr.x.allFinite());
    if (drop) {
      if (isPerson(tr))
        events.push_back({TrackEventType::PersonLost, tr.id, now, tr.x.head<2>(), predicted_[t],
                          tr.sigma(), false});
      if (options_.reid_window > 0 && !tr.color.empty())
        memory_.push_back({tr.id, tr.last_position, std::move(tr.color), tr.face_seen,
                           tr.first_seen, tr.last_seen});
      else
        keepBins(std::move(tr.color.bins));
      continue;
    }
    if (keep != t) {
      tracks_[keep] = std::move(tracks_[t]);
      predicted_[keep] = predicted_[t];
    }
    ++keep;
  }
  tracks_.resize(keep);
  predicted_.resize(keep);
}

// A new track from candidate c: a fresh id, or the remembered person birth_id_[c] names.
Track MultiPersonTracker::birth(const PersonCandidate& cand, size_t c, double now) {
  Track tr;
  tr.id = birth_id_[c] > 0 ? memory_[size_t(birth_id_[c] - 1)].id : next_id_++;
  kf_.init(tr.x, tr.P, cand.odom, options_.initial_velocity_sigma);
  tr.color.bins = takeBins(cand.color.bins);
  tr.face_seen = cand.face;
  tr.first_seen = now;
  if (birth_id_[c] > 0) {  // re-identified: the remembered person again
    const Remembered& m = memory_[size_t(birth_id_[c] - 1)];
    forget_[size_t(birth_id_[c] - 1)] = 1;
    tr.color.bins.assign(m.color.bins.begin(), m.color.bins.end());
    if (!cand.color.empty()) blendColorModel(tr.color, cand.color, options_.color_update);
    tr.face_seen = tr.face_seen || m.face_seen;
    tr.first_seen = m.first_seen;
  }
  adopt(tr, cand, int(c), now);
  tr.face_this_frame = cand.face;
  tr.state = isPerson(tr) ? TrackState::Confirmed : TrackState::Tentative;
  return tr;
}

// 5. Unmatched candidates start tracks (not a second blob of a tracked person): tentative,
// confirmed at once with a face, or the id of a dropped track they are re-identified as.
void MultiPersonTracker::startTracks(const std::vector<PersonCandidate>& candidates, double now,
                                     std::vector<TrackEvent>& events) {
  const size_t nc = candidates.size();
  birth_id_.assign(nc, -1);
  for (size_t c = 0; c < nc; ++c)
    if (!cand_used_[c] && finiteVec(candidates[c].odom) && !isDuplicate(candidates[c]))
      birth_id_[c] = 0;
  if (options_.reid_window > 0) reidentify(candidates, now);
  forget_.assign(memory_.size(), 0);
  for (size_t c = 0; c < nc; ++c) {
    if (birth_id_[c] < 0) continue;
    const PersonCandidate& cand = candidates[c];
    Track tr = birth(cand, c, now);
    if (isPerson(tr))
      events.push_back(
          {TrackEventType::PersonDetected, tr.id, now, cand.odom, cand.odom, tr.sigma(), true});
    tracks_.push_back(std::move(tr));
    predicted_.push_back(cand.odom);
  }
  for (size_t i = memory_.size(); i-- > 0;)
    if (forget_[i]) {
      keepBins(std::move(memory_[i].color.bins));
      memory_.erase(memory_.begin() + std::ptrdiff_t(i));
    }
}

// 6. Base-link positions of predicted tracks, each person's speed toward the robot, and
// PersonTracked for every person.
void MultiPersonTracker::report(double now, const Eigen::Vector3d* pose,
                                std::vector<TrackEvent>& events) {
  const Eigen::Vector2d robot =
      pose ? Eigen::Vector2d((*pose)(0), (*pose)(1)) : Eigen::Vector2d::Zero();
  for (size_t t = 0; t < tracks_.size(); ++t) {
    Track& tr = tracks_[t];
    if (pose && !tr.matched)
      tr.base = odomToBase2D({(*pose)(0), (*pose)(1), (*pose)(2)}, tr.x.head<2>());
    const Eigen::Vector2d to_robot = robot - tr.x.head<2>();
    const double d = to_robot.norm();
    tr.approach = d > 1e-6 ? tr.x.tail<2>().dot(to_robot) / d : 0.0;
    if (isPerson(tr))
      events.push_back({TrackEventType::PersonTracked, tr.id, now, tr.x.head<2>(), predicted_[t],
                        tr.sigma(), tr.matched});
  }
}

void MultiPersonTracker::run(double stamp, const std::vector<PersonCandidate>& candidates,
                             std::vector<TrackEvent>& events, const Eigen::Vector3d* pose) {
  events.clear();
  const double dt = advanceClock(stamp);
  const double now = last_stamp_;
  predictAll(dt);
  associate(candidates, now);
  correctMatched(candidates, now, events);
  dropStale(now, events);
  startTracks(candidates, now, events);
  report(now, pose, events);
}

}  // namespace heed::core
