#include "core/pipeline/face_check_schedule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace heed::core {

namespace {
bool seconds(double v) { return std::isfinite(v) && v >= 0; }
}  // namespace

Status FaceCheckScheduleOptions::validate() const {
  if (!seconds(recheck_interval))
    return makeError(
        "face_schedule.recheck_interval: must be a finite number of seconds >= 0 (0 = off)");
  if (!seconds(tentative_interval))
    return makeError("face_schedule.tentative_interval: must be a finite number of seconds >= 0");
  if (!seconds(tentative_max_interval))
    return makeError(
        "face_schedule.tentative_max_interval: must be a finite number of seconds >= 0");
  if (!(std::isfinite(max_per_second) && max_per_second >= 0))
    return makeError("face_schedule.max_per_second: must be a finite rate >= 0 (0 = no limit)");
  if (max_per_frame < 0)
    return makeError("face_schedule.max_per_frame: must be >= 0 (0 = no limit), got " +
                     std::to_string(max_per_frame));
  if (!seconds(away_speed))
    return makeError("face_schedule.away_speed: must be a finite speed >= 0 (m/s; 0 = off)");
  if (!(std::isfinite(recheck_radius) && recheck_radius > 0))
    return makeError("face_schedule.recheck_radius: must be a finite distance > 0 (m)");
  return {};
}

FaceCheckSchedule::FaceCheckSchedule(FaceCheckScheduleOptions options) : o_(options) {}

Result<FaceCheckSchedule> FaceCheckSchedule::create(const FaceCheckScheduleOptions& options) {
  if (auto s = options.validate(); !s) return s.error();
  return FaceCheckSchedule(options);
}

Status FaceCheckSchedule::setOptions(const FaceCheckScheduleOptions& options) {
  if (auto s = options.validate(); !s) return s;
  o_ = options;
  return {};
}

void FaceCheckSchedule::reserve(std::size_t n) {
  skip_.reserve(n);
  checked_.reserve(n);
  wait_.reserve(n);
  order_.reserve(n);
  history_.reserve(n);
}

void FaceCheckSchedule::plan(double stamp, const std::vector<PersonCandidate>& cands,
                             const std::vector<Track>& tracks) {
  skip_.assign(cands.size(), 0);
  checked_.assign(cands.size(), 0);
  wait_.assign(cands.size(), std::numeric_limits<double>::infinity());
  order_.resize(cands.size());
  for (std::size_t i = 0; i < cands.size(); ++i) order_[i] = i;
  checks_ = 0;
  if (!o_.enabled()) return;
  if (o_.max_per_second > 0) {
    if (tokens_started_ && stamp > token_stamp_)
      tokens_ = std::min(1.0, tokens_ + (stamp - token_stamp_) * o_.max_per_second);
    token_stamp_ = stamp;
    tokens_started_ = true;
  }
  const double r2 = o_.recheck_radius * o_.recheck_radius;
  for (const Track& t : tracks) {
    double last = -1e300;
    int misses = 0;
    for (const History& h : history_)
      if (h.track_id == t.id) {
        last = h.stamp;
        misses = h.misses;
      }
    const double interval =
        t.face_seen ? o_.recheck_interval
                    : std::min(o_.tentative_interval * std::ldexp(1.0, std::min(misses, 20)),
                               std::max(o_.tentative_interval, o_.tentative_max_interval));
    const double dt = stamp - t.last_seen;
    const Eigen::Vector2d predicted = t.x.head<2>() + dt * t.x.tail<2>();
    const bool walking_away = o_.away_speed > 0 && t.approach < -o_.away_speed;
    for (std::size_t i = 0; i < cands.size(); ++i) {
      if ((cands[i].odom - predicted).squaredNorm() > r2) continue;
      wait_[i] = std::min(wait_[i], stamp - last);
      if (stamp - last < interval || walking_away) skip_[i] = 1;
    }
  }
  // Longest wait first; ties (e.g. two unknown candidates) keep the detector's order.
  // Insertion sort: a handful of candidates, stable, and unlike std::stable_sort no buffer.
  for (std::size_t i = 1; i < order_.size(); ++i)
    for (std::size_t j = i; j > 0 && wait_[order_[j]] > wait_[order_[j - 1]]; --j)
      std::swap(order_[j], order_[j - 1]);
}

FaceCheckSchedule::Decision FaceCheckSchedule::next(std::size_t i) {
  if (i >= skip_.size() || skip_[i]) return Decision::Skip;
  if (o_.enabled()) {
    if (o_.max_per_frame > 0 && checks_ >= o_.max_per_frame) return Decision::Stop;
    if (o_.max_per_second > 0) {
      if (tokens_ < 1.0) return Decision::Stop;
      tokens_ -= 1.0;
    }
  }
  ++checks_;
  checked_[i] = 1;
  return Decision::Check;
}

void FaceCheckSchedule::record(double stamp, const std::vector<Track>& tracks) {
  // Forget tracks that are gone (keeps the list as long as the track list).
  std::erase_if(history_, [&](const History& h) {
    return std::none_of(tracks.begin(), tracks.end(),
                        [&](const Track& t) { return t.id == h.track_id; });
  });
  for (const Track& t : tracks) {
    if (!t.matched || t.candidate_index < 0 ||
        t.candidate_index >= static_cast<int>(checked_.size()) || !checked_[t.candidate_index])
      continue;
    auto it = std::find_if(history_.begin(), history_.end(),
                           [&](const History& h) { return h.track_id == t.id; });
    if (it == history_.end()) it = history_.insert(history_.end(), {t.id, stamp, 0});
    it->stamp = stamp;
    it->misses = t.face_this_frame ? 0 : it->misses + 1;
  }
}

void FaceCheckSchedule::reset() {
  history_.clear();
  tokens_ = 1.0;
  tokens_started_ = false;
}

}  // namespace heed::core
