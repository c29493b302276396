#include "core/tracking/multi_person_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace heed::core {

namespace {
constexpr double kTwoPi32 = 15.749609945653303;  // (2π)^{3/2}

bool finiteVec(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
}  // namespace

Status TrackerOptions::validate() const {
  auto bad = [](const std::string& what) { return Status(makeError("TrackerOptions: " + what)); };
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(q2)) return bad("q2 (process noise variance per second) must be > 0, got " + std::to_string(q2));
  if (!positive(r2)) return bad("r2 (measurement variance, m^2) must be > 0, got " + std::to_string(r2));
  if (!positive(sigma_c)) return bad("sigma_c (colour term sigma) must be > 0, got " + std::to_string(sigma_c));
  if (!positive(gate)) return bad("gate (theta_v, on the likelihood density S) must be > 0, got " + std::to_string(gate));
  if (!positive(drop_after)) return bad("drop_after (s) must be > 0, got " + std::to_string(drop_after));
  if (!positive(max_sigma)) return bad("max_sigma (m) must be > 0, got " + std::to_string(max_sigma));
  if (!std::isfinite(color_update) || color_update < 0 || color_update > 1)
    return bad("color_update (lambda_c) must be in [0, 1], got " + std::to_string(color_update));
  if (!positive(initial_velocity_sigma))
    return bad("initial_velocity_sigma (m/s) must be > 0, got " + std::to_string(initial_velocity_sigma));
  // The gate must be reachable: no track does better than a perfect match with p = r
  // (P → 0), whose S is the normaliser, so θv has to stay below it.
  const double best = 1.0 / (kTwoPi32 * r2 * sigma_c);
  if (gate >= best)
    return bad("gate " + std::to_string(gate) + " can never be passed: the largest likelihood with r2 = " +
               std::to_string(r2) + " and sigma_c = " + std::to_string(sigma_c) + " is " + std::to_string(best));
  return {};
}

MultiPersonTracker::MultiPersonTracker(const TrackerOptions& options) : options_(options) {
  kf_.q2 = options_.q2;
  kf_.r2 = options_.r2;
}

Result<MultiPersonTracker> MultiPersonTracker::create(const TrackerOptions& options) {
  if (auto st = options.validate(); !st) return st.error();
  return MultiPersonTracker(options);
}

void MultiPersonTracker::reset() {
  tracks_.clear();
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

void MultiPersonTracker::run(double stamp, const std::vector<PersonCandidate>& candidates,
                             std::vector<TrackEvent>& events, const Eigen::Vector3d* pose) {
  events.clear();
  double dt = 0;
  if (std::isfinite(stamp)) {
    if (has_stamp_ && stamp > last_stamp_) dt = stamp - last_stamp_;
    if (!has_stamp_ || stamp > last_stamp_) last_stamp_ = stamp;
    has_stamp_ = true;
  }
  const double now = last_stamp_;

  // 1. Predict every track with the real dt.
  const size_t nt = tracks_.size(), nc = candidates.size();
  predicted_.resize(nt);
  for (size_t t = 0; t < nt; ++t) {
    kf_.predict(tracks_[t].x, tracks_[t].P, dt);
    predicted_[t] = tracks_[t].x.head<2>();
  }

  // 2. Cost −log S over the valid pairs (S > θv), forbidden otherwise.
  cand_used_.assign(nc, 0);
  row_to_col_.assign(nt, -1);
  if (nt > 0 && nc > 0) {
    cost_.resize(Eigen::Index(nt), Eigen::Index(nc));
    const double inf = std::numeric_limits<double>::infinity();
    for (size_t t = 0; t < nt; ++t)
      for (size_t c = 0; c < nc; ++c) {
        const double s = likelihood(tracks_[t], candidates[c]);
        cost_(Eigen::Index(t), Eigen::Index(c)) = s > options_.gate ? -std::log(s) : inf;
      }
    solver_.solve(cost_, row_to_col_);
  }

  // 3. Correct matched tracks, predict the others.
  for (size_t t = 0; t < nt; ++t) {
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
    cand_used_[size_t(c)] = 1;
    kf_.update(tr.x, tr.P, cand.odom);
    if (!cand.color.empty()) blendColorModel(tr.color, cand.color, options_.color_update);
    tr.matched = true;
    tr.candidate_index = c;
    tr.last_seen = now;
    tr.height = cand.height_region;
    tr.bbox = cand.bbox;
    tr.head_roi = cand.head_roi;
    tr.base = cand.base;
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

  // 4. Drop tracks unseen too long or too uncertain (PersonLost for persons).
  size_t keep = 0;
  for (size_t t = 0; t < nt; ++t) {
    Track& tr = tracks_[t];
    const bool drop = !tr.matched && (now - tr.last_seen > options_.drop_after ||
                                      tr.sigma() > options_.max_sigma || !tr.x.allFinite());
    if (drop) {
      if (isPerson(tr))
        events.push_back({TrackEventType::PersonLost, tr.id, now, tr.x.head<2>(), predicted_[t],
                          tr.sigma(), false});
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

  // 5. Unmatched candidates start tracks: tentative, or confirmed at once with a face.
  for (size_t c = 0; c < nc; ++c) {
    if (cand_used_[c]) continue;
    const PersonCandidate& cand = candidates[c];
    if (!finiteVec(cand.odom)) continue;
    Track tr;
    tr.id = next_id_++;
    kf_.init(tr.x, tr.P, cand.odom, options_.initial_velocity_sigma);
    tr.color = cand.color;
    tr.matched = true;
    tr.face_seen = cand.face;
    tr.face_this_frame = cand.face;
    tr.state = isPerson(tr) ? TrackState::Confirmed : TrackState::Tentative;
    tr.first_seen = tr.last_seen = now;
    tr.candidate_index = int(c);
    tr.height = cand.height_region;
    tr.bbox = cand.bbox;
    tr.head_roi = cand.head_roi;
    tr.base = cand.base;
    if (isPerson(tr))
      events.push_back({TrackEventType::PersonDetected, tr.id, now, cand.odom, cand.odom,
                        tr.sigma(), true});
    tracks_.push_back(std::move(tr));
    predicted_.push_back(cand.odom);
  }

  // 6. Base-link positions of predicted tracks, and PersonTracked for every person.
  for (size_t t = 0; t < tracks_.size(); ++t) {
    Track& tr = tracks_[t];
    if (pose && !tr.matched) {
      const double ct = std::cos((*pose)(2)), st = std::sin((*pose)(2));
      const double dx = tr.x(0) - (*pose)(0), dy = tr.x(1) - (*pose)(1);
      tr.base = Eigen::Vector2d(ct * dx + st * dy, -st * dx + ct * dy);
    }
    if (isPerson(tr))
      events.push_back({TrackEventType::PersonTracked, tr.id, now, tr.x.head<2>(), predicted_[t],
                        tr.sigma(), tr.matched});
  }
}

}  // namespace heed::core
