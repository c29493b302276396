#pragma once
// Multi-person tracker (core/README.md §7): one constant-velocity Kalman filter per track in odom,
// association by the paper's position + colour likelihood S with the gate θv, solved jointly
// for all tracks and candidates (Hungarian on −log S), tentative → confirmed (face seen) →
// lost → dropped, colour model blending and PersonDetected / PersonTracked / PersonLost events.
//
// The likelihood of candidate i for track t is
//   S = exp(−½(dx²/p_x² + dy²/p_y² + B²/σc²)) / ((2π)^{3/2} p_x p_y σc)
// with (p_x, p_y) the predicted standard deviations of the track's *measured* position, i.e.
// the square roots of the diagonal of the innovation covariance P̂ + r²·I. Including r² keeps
// p ≥ r (0.1 m by default), so the normaliser stays bounded for a well-converged track, and
// the gate S > θv is a Mahalanobis gate whose radius shrinks as p grows: with θv = 0.5 and
// σc = 0.3, a track with p_x·p_y > 1/((2π)^{3/2}·σc·θv) ≈ 0.42 m² (p ≈ 0.65 m) can no longer
// match anything. A new track therefore starts with position variance r² (what one
// measurement tells) and velocity standard deviation initial_velocity_sigma (0.5 m/s): at
// 10 Hz its first predicted p is ≈ 0.15 m and the gate radius ≈ 0.37 m; at 4 Hz p ≈ 0.2 m
// and the radius ≈ 0.43 m (enough for walking speed); a colour mismatch shrinks both. A
// larger initial velocity σ would open the gate wider but close it sooner at low frame rates.
// A missing colour model (candidate or track) makes the colour term uninformative (B = 0).
// Beyond the paper (see TrackerOptions): a colour-gated second association pass for what the
// gate leaves, no birth from a second blob of a tracked person, and re-identification of a
// dropped track's id when its colour comes back.
//
// Not thread-safe: one tracker per pipeline, called from one thread.
#include <vector>

#include <Eigen/Core>

#include "core/candidates/person_candidate.h"
#include "core/common/result.h"
#include "core/tracking/hungarian.h"
#include "core/tracking/kalman_filter.h"
#include "core/tracking/track.h"

namespace heed::core {

struct TrackerOptions {
  double q2 = 0.01;          // process noise variance per second (Q = q²·dt·I)
  double r2 = 0.01;          // measurement variance (R = r²·I), m²
  double sigma_c = 0.3;      // σc of the colour term
  double gate = 0.5;         // θv: a pair is valid only if S > θv
  double drop_after = 2.0;   // s unseen before a track is dropped
  double max_sigma = 1.0;    // m; a track whose position σ exceeds it is dropped
  bool require_face = true;  // false: every track is confirmed at once (no face check)
  // λc. core/README.md §7 / the paper say 0.1; with 0.05 one frame whose blob holds a neighbour's
  // pixels moves the model half as much (the crowd figures that chose it: README, Identity
  // keeping).
  double color_update = 0.05;
  double initial_velocity_sigma = 0.5;  // m/s, velocity std of a new track

  // --- Identity keeping in a crowd (not in the paper, which tracks one user at 4 Hz). ---
  // The paper's gate is in effect a ≤ 0.56 m disc that shrinks with colour mismatch and
  // closes for p > 0.65 m; in the simulated crowd a stereo candidate 4–5 m away jumps up to
  // 0.45 m in one frame and a lost track's σ passes 0.65 m within about a second, so most
  // tracks were re-born under a new id after one bad frame. Three additions, all colour-gated:
  //
  // 1. Second pass: the tracks and candidates the paper's gate left unmatched are assigned
  //    (Hungarian on d²/p² + B²/σc²) when the candidate lies within reassociate_noise +
  //    max_speed·(time since the track was last matched) of the prediction or of where it was
  //    last matched (a lost person may have stopped or turned) and its colour
  //    distance B ≤ reassociate_max_color. 0.35 m covers the stereo depth error at 4–5 m,
  //    1.5 m/s is a brisk walk; B = 0.4 separates the crowd's clothes (same person: 90 % of
  //    B below 0.2; different clothes: 90 % above 0.47). reassociate_noise = 0 turns it off.
  double reassociate_noise = 0.35;     // m
  double max_speed = 1.5;              // m/s
  double reassociate_max_color = 0.4;  // Bhattacharyya distance ∈ [0, 1]
  // 2. No birth from a candidate within birth_exclusion of a track matched this frame whose
  //    colour is within reassociate_max_color: a second blob of the same person (split by a
  //    hole in the disparity), not a second person. 0 turns it off.
  double birth_exclusion = 0.5;  // m
  // 3. Re-identification: a dropped track (PersonLost as core/README.md §7 says) is remembered for
  //    reid_window s after it was last seen; a new track that starts within reach of it
  //    (reassociate_noise + max_speed·elapsed) with colour distance ≤ reid_max_color takes
  //    its id back (and its face: confirmed at once, PersonDetected again). In the crowd
  //    scenario people leave the view for up to ~5 s, and one id per absence caps IDF1 at
  //    49 % even for a perfect detector. 0 turns it off.
  //    The window is long because the reach soon covers the whole room anyway and colour
  //    decides; 0.4 as in the second pass (the colour of a candidate 4–5 m away is noisy; a
  //    tighter threshold loses people it should find again). Two people in the same clothes
  //    can swap ids this way; nothing but colour tells them apart after a long absence.
  double reid_window = 30.0;    // s
  double reid_max_color = 0.4;  // Bhattacharyya distance ∈ [0, 1]
  Status validate() const;
};

class MultiPersonTracker {
 public:
  // `options` should have passed validate(); create() checks it and says what is wrong.
  explicit MultiPersonTracker(const TrackerOptions& options = {});
  static Result<MultiPersonTracker> create(const TrackerOptions& options);

  // One frame at `stamp` (s, monotonic). `events` is cleared and receives this frame's events:
  // PersonDetected when a track is confirmed, PersonTracked for every confirmed track still
  // alive (matched or predicted), PersonLost when a confirmed track is dropped. A stamp that
  // is not finite or goes backwards is treated as dt = 0 (no prediction).
  void update(double stamp, const std::vector<PersonCandidate>& candidates,
              std::vector<TrackEvent>& events);
  // The same, and also fills Track::base of every track (predicted ones included) from the
  // robot pose in odom (x, y, θ).
  void update(double stamp, const std::vector<PersonCandidate>& candidates,
              std::vector<TrackEvent>& events, const Eigen::Vector3d& robot_pose_odom);

  const std::vector<Track>& tracks() const { return tracks_; }
  // Attention / interest are written by later stages onto the tracks they read.
  std::vector<Track>& mutableTracks() { return tracks_; }
  const TrackerOptions& options() const { return options_; }
  void reset();

  // The association likelihood S of a candidate for a track whose state has been predicted.
  double likelihood(const Track& track, const PersonCandidate& candidate) const;

 private:
  bool isPerson(const Track& t) const;  // confirmed once (face seen, or no face required)
  // A dropped track kept for re-identification.
  struct Remembered {
    int id = 0;
    Eigen::Vector2d position{0, 0};  // odom, last matched
    ColorModel color;
    bool face_seen = false;
    double first_seen = 0, last_seen = 0;
  };
  double reach(double unseen) const;
  double colorDistance(const ColorModel& a, const ColorModel& b) const;
  bool reassociable(const Track& track, const PersonCandidate& c, double now, double& cost) const;
  void reassociate(const std::vector<PersonCandidate>& candidates, double now);
  bool isDuplicate(const PersonCandidate& c) const;
  void reidentify(const std::vector<PersonCandidate>& candidates, double now);
  // One frame, in passes: clock, predict, associate (paper's gate, then the second pass),
  // correct, drop, birth / re-identify, report.
  void run(double stamp, const std::vector<PersonCandidate>& candidates,
           std::vector<TrackEvent>& events, const Eigen::Vector3d* pose);
  double advanceClock(double stamp);  // dt of this frame
  void predictAll(double dt);
  void associate(const std::vector<PersonCandidate>& candidates, double now);
  void correctMatched(const std::vector<PersonCandidate>& candidates, double now,
                      std::vector<TrackEvent>& events);
  void dropStale(double now, std::vector<TrackEvent>& events);
  void startTracks(const std::vector<PersonCandidate>& candidates, double now,
                   std::vector<TrackEvent>& events);
  Track birth(const PersonCandidate& cand, size_t c, double now);
  void report(double now, const Eigen::Vector3d* pose, std::vector<TrackEvent>& events);
  static void adopt(Track& tr, const PersonCandidate& cand, int c, double now);

  TrackerOptions options_;
  KalmanFilter kf_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
  double last_stamp_ = 0;
  bool has_stamp_ = false;
  // Per-frame workspace (reused).
  std::vector<double> cost_;  // storage of the frame's cost matrix (reusedMatrix)
  std::vector<int> row_to_col_;
  std::vector<char> cand_used_;
  std::vector<Eigen::Vector2d> predicted_;
  std::vector<double> cost2_;  // storage of the second pass's / re-identification's matrix
  std::vector<int> row_to_col2_;
  std::vector<size_t> rows_, cols_;
  std::vector<Remembered> memory_;
  std::vector<std::vector<float>> spare_bins_;  // colour buffers of dropped tracks / memories
  bool bins_prepared_ = false;
  std::vector<float> takeBins(const std::vector<float>& src);  // a spare buffer holding src
  void keepBins(std::vector<float>&& bins);
  // Per candidate: −1 starts no track, 0 a new one, k > 0 re-identifies memory_[k − 1].
  std::vector<int> birth_id_;
  std::vector<char> forget_;
  HungarianSolver solver_;
};

}  // namespace heed::core
