#pragma once
// MotAccumulator: collects, frame by frame, which ground-truth objects a tracker's hypotheses
// matched, and turns that into CLEAR-MOT and identity metrics (MotMetrics). It follows
// py-motmetrics 1.2's MOTAccumulator exactly, so that the numbers agree with that reference:
//   1. an object keeps the hypothesis it was last matched to if both are present and their
//      distance is allowed (finite);
//   2. the remaining objects and hypotheses are paired by a minimum-cost assignment that
//      first maximises the number of allowed pairs, then minimises the summed distance;
//      a pair whose object was last matched to another hypothesis is an ID switch (however
//      many frames ago, unless max_switch_time says otherwise);
//   3. unmatched objects are misses, unmatched hypotheses false positives.
// The identity metrics (IDF1, IDP, IDR) use the global min-cost assignment of object tracks
// to hypothesis tracks over the whole sequence, counting a frame as an identity true positive
// when the pair's distance is allowed.
//
// It works on any distance: 1 − IoU of image boxes (MOTChallenge), or the Euclidean distance
// of floor positions in metres for the simulator. The caller gates the distances: a NaN or
// infinite entry means "may not be paired" (see mot_distances.h).
//
// Threading: a plain value; one thread at a time.
#include <limits>
#include <map>
#include <unordered_map>
#include <vector>

#include <opencv2/core/types.hpp>

#include "core/common/result.h"
#include "core/metrics/mot_metrics.h"

namespace heed::core {

enum class MotEventType { Match, Switch, Miss, FalsePositive, Transfer, Ascend, Migrate };
const char* motEventTypeName(MotEventType type);

struct MotEvent {
  long frame = 0;
  MotEventType type = MotEventType::Match;
  long object_id = -1;                                         // −1 for a false positive
  long hypothesis_id = -1;                                     // −1 for a miss
  double distance = std::numeric_limits<double>::quiet_NaN();  // NaN for miss / FP
};

class MotAccumulator {
 public:
  // max_switch_time: a re-match with another hypothesis counts as a switch only when the
  // object was last seen at most this many frame units ago (default: always).
  explicit MotAccumulator(double max_switch_time = std::numeric_limits<double>::infinity());

  // One frame. distances is row-major, gt_ids.size() rows × hyp_ids.size() columns (empty
  // when either is empty). Frame numbers must increase; ids must be unique within a frame
  // and not negative. On error nothing is recorded.
  Status update(long frame, const std::vector<long>& gt_ids, const std::vector<long>& hyp_ids,
                const std::vector<double>& distances);

  // Convenience for floor positions (m): Euclidean distance, pairs farther than
  // max_distance may not be matched; MOTP is then the mean position error in metres.
  Status updateWithPositions(long frame, const std::vector<long>& gt_ids,
                             const std::vector<cv::Point2d>& gt_positions,
                             const std::vector<long>& hyp_ids,
                             const std::vector<cv::Point2d>& hyp_positions,
                             double max_distance = 0.5);

  MotMetrics computeMetrics() const;

  // MATCH / SWITCH / MISS / FP events plus the TRANSFER / ASCEND / MIGRATE annotations, in
  // the order py-motmetrics generates them.
  const std::vector<MotEvent>& events() const { return events_; }
  long frameCount() const { return num_frames_; }
  void reset();

 private:
  struct ObjectStats {
    long frequency = 0;  // frames present (match, switch or miss)
    long tracked = 0;    // frames matched
    long fragments = 0;
    bool ever_tracked = false;
    bool last_missed = false;
  };
  void record(long frame, MotEventType type, long oid, long hid, double d);
  Status checkFrame(long frame, const std::vector<long>& gt_ids, const std::vector<long>& hyp_ids,
                    std::size_t distances) const;
  void keepPrevious(long frame, const std::vector<long>& gt_ids, const std::vector<long>& hyp_ids,
                    const std::vector<double>& distances);
  void assignRest(long frame, const std::vector<long>& gt_ids, const std::vector<long>& hyp_ids,
                  const std::vector<double>& distances);

  double max_switch_time_;
  std::vector<MotEvent> events_;
  long num_frames_ = 0;
  bool has_frame_ = false;
  long last_frame_ = 0;

  // Matching state (py-motmetrics: m, res_m, last_occurrence, last_match, hypHistory).
  std::unordered_map<long, long> object_to_hyp_, hyp_to_object_;
  std::unordered_map<long, long> last_occurrence_, last_match_, hyp_last_match_;

  // Per-id statistics (ordered so that results do not depend on hashing).
  std::map<long, ObjectStats> objects_;
  std::map<long, long> hyp_frequency_;
  std::map<std::pair<long, long>, long> pair_frames_;  // frames with an allowed distance
  long counts_[7] = {0, 0, 0, 0, 0, 0, 0};
  double distance_sum_ = 0;

  // Scratch buffers reused between frames.
  std::vector<double> cost_;
  std::vector<char> gt_used_, hyp_used_;
};

}  // namespace heed::core
