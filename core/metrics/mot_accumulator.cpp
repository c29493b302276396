#include "core/metrics/mot_accumulator.h"

#include "core/metrics/mot_distances.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace heed::core {

namespace {

// Rectangular min-cost assignment (Hungarian with potentials, O(n²m)) on a dense row-major
// matrix with rows ≤ cols and only finite costs. Returns col_of_row.
std::vector<int> hungarian(const std::vector<double>& a, int rows, int cols) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(rows + 1, 0), v(cols + 1, 0), minv(cols + 1);
  std::vector<int> p(cols + 1, 0), way(cols + 1, 0);
  std::vector<char> used(cols + 1);
  for (int i = 1; i <= rows; ++i) {
    p[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= cols; ++j) {
        if (used[j]) continue;
        const double cur = a[(i0 - 1) * cols + (j - 1)] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= cols; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> col_of_row(rows, -1);
  for (int j = 1; j <= cols; ++j)
    if (p[j] > 0) col_of_row[p[j] - 1] = j - 1;
  return col_of_row;
}

// py-motmetrics' lap.add_expensive_edges + unbalanced assignment: forbidden (non-finite)
// entries get a cost so large that the solution first maximises the number of allowed
// pairs, then minimises their summed cost. Returns col_of_row (−1 or a forbidden pair's
// column must be checked by the caller against the original matrix).
std::vector<int> assignWithForbidden(std::vector<double> cost, int rows, int cols) {
  if (rows == 0 || cols == 0) return std::vector<int>(rows, -1);
  double max_abs = -1;
  for (double c : cost)
    if (std::isfinite(c)) max_abs = std::max(max_abs, std::fabs(c));
  if (max_abs < 0) return std::vector<int>(rows, -1);  // nothing allowed
  const double large = 2.0 * std::min(rows, cols) * (max_abs + 1.0) + 1.0;
  for (double& c : cost)
    if (!std::isfinite(c)) c = large;
  if (rows <= cols) return hungarian(cost, rows, cols);
  std::vector<double> t(cost.size());
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) t[c * rows + r] = cost[r * cols + c];
  std::vector<int> row_of_col = hungarian(t, cols, rows);
  std::vector<int> col_of_row(rows, -1);
  for (int c = 0; c < cols; ++c)
    if (row_of_col[c] >= 0) col_of_row[row_of_col[c]] = c;
  return col_of_row;
}

}  // namespace

const char* motEventTypeName(MotEventType type) {
  switch (type) {
    case MotEventType::Match:
      return "MATCH";
    case MotEventType::Switch:
      return "SWITCH";
    case MotEventType::Miss:
      return "MISS";
    case MotEventType::FalsePositive:
      return "FP";
    case MotEventType::Transfer:
      return "TRANSFER";
    case MotEventType::Ascend:
      return "ASCEND";
    case MotEventType::Migrate:
      return "MIGRATE";
  }
  return "?";
}

MotAccumulator::MotAccumulator(double max_switch_time) : max_switch_time_(max_switch_time) {}

void MotAccumulator::reset() { *this = MotAccumulator(max_switch_time_); }

void MotAccumulator::record(long frame, MotEventType type, long oid, long hid, double d) {
  events_.push_back(MotEvent{frame, type, oid, hid, d});
  ++counts_[static_cast<int>(type)];
  switch (type) {
    case MotEventType::Match:
    case MotEventType::Switch: {
      ObjectStats& s = objects_[oid];
      ++s.frequency;
      ++s.tracked;
      if (s.ever_tracked && s.last_missed) ++s.fragments;
      s.ever_tracked = true;
      s.last_missed = false;
      ++hyp_frequency_[hid];
      distance_sum_ += d;
      break;
    }
    case MotEventType::Miss: {
      ObjectStats& s = objects_[oid];
      ++s.frequency;
      s.last_missed = true;
      break;
    }
    case MotEventType::FalsePositive:
      ++hyp_frequency_[hid];
      break;
    default:
      break;
  }
}

namespace {
Status checkFrameIds(long frame, const std::vector<long>& ids, const char* what) {
  std::set<long> seen;
  for (long id : ids) {
    if (id < 0)
      return makeError("MOT frame " + std::to_string(frame) + ": negative " + what + " id " +
                       std::to_string(id));
    if (!seen.insert(id).second)
      return makeError("MOT frame " + std::to_string(frame) + ": " + what + " id " +
                       std::to_string(id) + " appears twice");
  }
  return {};
}
}  // namespace

Status MotAccumulator::checkFrame(long frame, const std::vector<long>& gt_ids,
                                  const std::vector<long>& hyp_ids, std::size_t distances) const {
  const std::size_t no = gt_ids.size(), nh = hyp_ids.size();
  if (has_frame_ && frame <= last_frame_)
    return makeError("MOT frame " + std::to_string(frame) + " does not follow frame " +
                     std::to_string(last_frame_) + ": frames must be given in increasing order");
  if (distances != no * nh)
    return makeError("MOT frame " + std::to_string(frame) + ": the distance matrix has " +
                     std::to_string(distances) + " entries, expected " + std::to_string(no) +
                     " objects x " + std::to_string(nh) +
                     " hypotheses = " + std::to_string(no * nh));
  if (Status s = checkFrameIds(frame, gt_ids, "object"); !s) return s;
  return checkFrameIds(frame, hyp_ids, "hypothesis");
}

// 1. Keep the previous correspondences that are still allowed.
void MotAccumulator::keepPrevious(long frame, const std::vector<long>& gt_ids,
                                  const std::vector<long>& hyp_ids,
                                  const std::vector<double>& distances) {
  const std::size_t no = gt_ids.size(), nh = hyp_ids.size();
  for (std::size_t i = 0; i < no; ++i) {
    auto it = object_to_hyp_.find(gt_ids[i]);
    if (it == object_to_hyp_.end()) continue;
    for (std::size_t j = 0; j < nh; ++j) {
      if (hyp_used_[j] || hyp_ids[j] != it->second) continue;
      const double d = distances[i * nh + j];
      if (std::isfinite(d)) {
        gt_used_[i] = hyp_used_[j] = 1;
        record(frame, MotEventType::Match, gt_ids[i], hyp_ids[j], d);
        last_match_[gt_ids[i]] = frame;
        hyp_last_match_[hyp_ids[j]] = frame;
      }
      break;
    }
  }
}

// 2. Min-cost assignment over the rest: matches, switches, transfers, ascends, migrations.
void MotAccumulator::assignRest(long frame, const std::vector<long>& gt_ids,
                                const std::vector<long>& hyp_ids,
                                const std::vector<double>& distances) {
  const std::size_t no = gt_ids.size(), nh = hyp_ids.size();
  cost_.assign(distances.begin(), distances.end());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < no; ++i)
    for (std::size_t j = 0; j < nh; ++j)
      if (gt_used_[i] || hyp_used_[j]) cost_[i * nh + j] = nan;
  const std::vector<double> masked = cost_;
  const std::vector<int> col =
      assignWithForbidden(cost_, static_cast<int>(no), static_cast<int>(nh));
  for (std::size_t i = 0; i < no; ++i) {
    if (col[i] < 0) continue;
    const auto j = static_cast<std::size_t>(col[i]);
    const double d = masked[i * nh + j];
    if (!std::isfinite(d)) continue;
    const long o = gt_ids[i], h = hyp_ids[j];
    auto prev = object_to_hyp_.find(o);
    const bool is_switch =
        prev != object_to_hyp_.end() && prev->second != h &&
        std::fabs(static_cast<double>(frame - last_occurrence_[o])) <= max_switch_time_;
    if (is_switch && !hyp_last_match_.count(h)) record(frame, MotEventType::Ascend, o, h, d);
    auto owner = hyp_to_object_.find(h);
    const bool is_transfer = owner != hyp_to_object_.end() && owner->second != o;
    if (is_transfer) {
      if (!last_match_.count(o)) record(frame, MotEventType::Migrate, o, h, d);
      record(frame, MotEventType::Transfer, o, h, d);
    }
    hyp_last_match_[h] = frame;
    last_match_[o] = frame;
    record(frame, is_switch ? MotEventType::Switch : MotEventType::Match, o, h, d);
    gt_used_[i] = hyp_used_[j] = 1;
    object_to_hyp_[o] = h;
    hyp_to_object_[h] = o;
  }
}

Status MotAccumulator::update(long frame, const std::vector<long>& gt_ids,
                              const std::vector<long>& hyp_ids,
                              const std::vector<double>& distances) {
  if (Status s = checkFrame(frame, gt_ids, hyp_ids, distances.size()); !s) return s;
  const std::size_t no = gt_ids.size(), nh = hyp_ids.size();
  has_frame_ = true;
  last_frame_ = frame;
  if (no + nh > 0) ++num_frames_;  // py-motmetrics counts frames that have events

  // Raw pair statistics for the identity metrics.
  for (std::size_t i = 0; i < no; ++i)
    for (std::size_t j = 0; j < nh; ++j)
      if (std::isfinite(distances[i * nh + j])) ++pair_frames_[{gt_ids[i], hyp_ids[j]}];

  gt_used_.assign(no, 0);
  hyp_used_.assign(nh, 0);
  if (no > 0 && nh > 0) {
    keepPrevious(frame, gt_ids, hyp_ids, distances);
    assignRest(frame, gt_ids, hyp_ids, distances);
  }
  // 3. Misses, 4. false positives, 5. occurrences.
  for (std::size_t i = 0; i < no; ++i)
    if (!gt_used_[i]) record(frame, MotEventType::Miss, gt_ids[i], -1, std::nan(""));
  for (std::size_t j = 0; j < nh; ++j)
    if (!hyp_used_[j]) record(frame, MotEventType::FalsePositive, -1, hyp_ids[j], std::nan(""));
  for (long o : gt_ids) last_occurrence_[o] = frame;
  return {};
}

Status MotAccumulator::updateWithPositions(long frame, const std::vector<long>& gt_ids,
                                           const std::vector<cv::Point2d>& gt_positions,
                                           const std::vector<long>& hyp_ids,
                                           const std::vector<cv::Point2d>& hyp_positions,
                                           double max_distance) {
  if (gt_ids.size() != gt_positions.size() || hyp_ids.size() != hyp_positions.size())
    return makeError("MOT frame " + std::to_string(frame) +
                     ": every id needs one position (objects " + std::to_string(gt_ids.size()) +
                     " ids, " + std::to_string(gt_positions.size()) + " positions; hypotheses " +
                     std::to_string(hyp_ids.size()) + " ids, " +
                     std::to_string(hyp_positions.size()) + " positions)");
  if (!(max_distance > 0) || !std::isfinite(max_distance))
    return makeError("MOT max distance must be positive and finite");
  return update(frame, gt_ids, hyp_ids,
                euclideanDistanceMatrix(gt_positions, hyp_positions, max_distance));
}

MotMetrics MotAccumulator::computeMetrics() const {
  MotMetrics m;
  m.num_frames = num_frames_;
  m.num_matches = counts_[static_cast<int>(MotEventType::Match)];
  m.num_switches = counts_[static_cast<int>(MotEventType::Switch)];
  m.num_misses = counts_[static_cast<int>(MotEventType::Miss)];
  m.num_false_positives = counts_[static_cast<int>(MotEventType::FalsePositive)];
  m.num_transfer = counts_[static_cast<int>(MotEventType::Transfer)];
  m.num_ascend = counts_[static_cast<int>(MotEventType::Ascend)];
  m.num_migrate = counts_[static_cast<int>(MotEventType::Migrate)];
  m.distance_sum = distance_sum_;
  m.num_unique_objects = static_cast<long>(objects_.size());
  m.num_unique_predictions = static_cast<long>(hyp_frequency_.size());
  for (const auto& [id, s] : objects_) {
    m.num_objects += s.frequency;
    m.num_fragmentations += s.fragments;
    const double ratio = s.frequency > 0 ? static_cast<double>(s.tracked) / s.frequency : 0.0;
    if (ratio > 0.8)
      ++m.mostly_tracked;
    else if (ratio >= 0.2)
      ++m.partially_tracked;
    else
      ++m.mostly_lost;
  }
  for (const auto& [id, f] : hyp_frequency_) m.num_predictions += f;

  // Identity metrics: square (no + nh) problem of py-motmetrics' id_global_assignment.
  // Rows: objects then "unmatched hypothesis" slots; columns: hypotheses then "unmatched
  // object" slots. Pairing object r with hypothesis c costs FP + FN = (hc − tp) + (oc − tp).
  const int no = static_cast<int>(objects_.size()), nh = static_cast<int>(hyp_frequency_.size());
  const int n = no + nh;
  if (n > 0) {
    std::map<long, int> oindex, hindex;
    std::vector<double> oc, hc;
    for (const auto& [id, s] : objects_) {
      oindex[id] = static_cast<int>(oc.size());
      oc.push_back(static_cast<double>(s.frequency));
    }
    for (const auto& [id, f] : hyp_frequency_) {
      hindex[id] = static_cast<int>(hc.size());
      hc.push_back(static_cast<double>(f));
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> fp(static_cast<std::size_t>(n) * n, 0.0), fn(fp.size(), 0.0);
    auto at = [n](int r, int c) { return static_cast<std::size_t>(r) * n + c; };
    for (int r = no; r < n; ++r)
      for (int c = 0; c < nh; ++c) fp[at(r, c)] = nan;
    for (int r = 0; r < no; ++r)
      for (int c = nh; c < n; ++c) fn[at(r, c)] = nan;
    for (int r = 0; r < no; ++r) {
      for (int c = 0; c < nh; ++c) fn[at(r, c)] = oc[r];
      fn[at(r, nh + r)] = oc[r];
    }
    for (int c = 0; c < nh; ++c) {
      for (int r = 0; r < no; ++r) fp[at(r, c)] = hc[c];
      fp[at(c + no, c)] = hc[c];
    }
    for (const auto& [pair, tp] : pair_frames_) {
      const int r = oindex.at(pair.first), c = hindex.at(pair.second);
      fp[at(r, c)] -= static_cast<double>(tp);
      fn[at(r, c)] -= static_cast<double>(tp);
    }
    std::vector<double> cost(fp.size());
    for (std::size_t k = 0; k < cost.size(); ++k) cost[k] = fp[k] + fn[k];
    const std::vector<int> col = assignWithForbidden(cost, n, n);
    double idfp = 0, idfn = 0;
    for (int r = 0; r < n; ++r) {
      if (col[r] < 0) continue;
      idfp += fp[at(r, col[r])];
      idfn += fn[at(r, col[r])];
    }
    m.idfp = std::lround(idfp);
    m.idfn = std::lround(idfn);
    m.idtp = m.num_objects - m.idfn;
  }
  m.computeRatios();
  return m;
}

}  // namespace heed::core
