#pragma once
// FaceCheckSchedule: which person candidates the face cascade runs on in a frame — a rate
// policy, not a perception stage. A confirmed person needs no face to stay tracked (core/README.md
// §5), so their face is looked for again only every recheck_interval; a tentative track (no face
// yet) at most every tentative_interval, doubling after each check that finds none, up to
// tentative_max_interval; at most max_per_frame runs per frame (longest wait first) and
// max_per_second on average (a token bucket holding one run). recheck_interval = 0 turns all
// of it off: every head-sized candidate is checked every frame (what a per-frame detection
// rate, the papers' Table II, measures). A person walking away from the robot faster than
// away_speed (Track::approach) shows it the back of their head, where the cascade, which finds
// frontal faces, finds nothing: their candidate waits until they stop or turn.
// Whoever runs the pipeline may change the options while it runs (setOptions, validated);
// the per-track history is kept. Threading: one thread at a time, like the pipeline.
#include <cstddef>
#include <vector>

#include "core/candidates/person_candidate.h"
#include "core/common/result.h"
#include "core/tracking/track.h"

namespace heed::core {

struct FaceCheckScheduleOptions {
  double recheck_interval = 0.5;        // s, confirmed tracks; 0 = schedule off
  double tentative_interval = 0.15;     // s, tentative tracks, first interval
  double tentative_max_interval = 0.6;  // s, after back-off
  double recheck_radius = 0.4;          // m, candidate to predicted track position
  int max_per_frame = 1;                // 0 = no limit
  double max_per_second = 4.0;          // 0 = no limit
  double away_speed = 0.25;             // m/s walking away: not checked; 0 = off
  bool enabled() const { return recheck_interval > 0; }
  Status validate() const;  // names the offending field
};

class FaceCheckSchedule {
 public:
  explicit FaceCheckSchedule(FaceCheckScheduleOptions options = {});
  static Result<FaceCheckSchedule> create(const FaceCheckScheduleOptions& options);
  Status setOptions(const FaceCheckScheduleOptions& options);  // refused: nothing changes
  const FaceCheckScheduleOptions& options() const { return o_; }
  void reserve(std::size_t candidates);

  // Before verification: which candidates are due (a candidate belongs to a track when it
  // lies within recheck_radius of the track's predicted position), longest wait first;
  // refills the token bucket up to `stamp`.
  void plan(double stamp, const std::vector<PersonCandidate>& candidates,
            const std::vector<Track>& tracks);
  // Candidate indices, longest wait since their person's last check first.
  const std::vector<std::size_t>& order() const { return order_; }
  enum class Decision { Check, Skip, Stop };
  // For each index of order() in turn: Check (a run is taken from the budgets), Skip (this
  // candidate is not due) or Stop (the frame's budget is spent; the rest wait).
  Decision next(std::size_t candidate);
  // After tracking: the tracks whose candidate was checked remember when, and whether their
  // face was found (the tentative back-off).
  void record(double stamp, const std::vector<Track>& tracks);
  void reset();  // forget every track's history and refill the bucket

 private:
  FaceCheckScheduleOptions o_;
  struct History {
    int track_id = 0;
    double stamp = 0;  // of its last check
    int misses = 0;    // checks in a row that found no face
  };
  std::vector<History> history_;
  std::vector<unsigned char> skip_, checked_;  // per candidate, this frame
  std::vector<double> wait_;                   // per candidate: s since its person's last check
  std::vector<std::size_t> order_;
  int checks_ = 0;  // this frame
  double tokens_ = 1.0, token_stamp_ = 0;
  bool tokens_started_ = false;
};

}  // namespace heed::core
