#pragma once
// InterestEstimator (core/README.md §9, fuzzy paper §V-B): for every Confirmed track, Distance =
// |base|, Angle = atan2(y, x) in degrees (+ = left) and the track's FaceAttention go through the
// interest rule base (the tools use resources/fuzzy/interest.fll); the crisp Interest is stored
// in Track::interest and an InterestReport with the full trace is appended.
//
// No attention evidence yet (Track::attention < 0): the person is evaluated with Attention at
// the peak of the rule base's "Medium" attention term (0.5 in interest.fll), i.e. neither
// looking at the robot nor away, and the report says attention_known = false. This keeps such
// a person ranked by position alone — nearer and more central is more interesting — instead
// of silently scoring 0 or full interest.
//
// A rule base may also have an input Approach (m/s toward the robot, Track::approach); it is
// given the track's speed toward the robot (resources/fuzzy/interest_approach.fll uses it).
//
// Threading: evaluate() is const and may run on any thread while another edits system();
// each call works on one engine snapshot with thread_local scratch memory. Evaluating into
// reports that already hold a trace of the same engine allocates nothing (evaluateFrame).
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/fuzzy/fuzzy_system.h"
#include "core/interest/interest_report.h"
#include "core/tracking/track.h"

namespace heed::core {

class InterestEstimator {
 public:
  // The rule base is given by the caller (the tools ship resources/fuzzy/interest.fll).
  static Result<InterestEstimator> fromFile(const std::string& fll_path);
  static Result<InterestEstimator> fromText(const std::string& fll);

  // Appends one report per Confirmed track to `out`.
  void evaluate(std::vector<Track>& tracks, std::vector<InterestReport>& out) const;
  // One frame: replaces `out` with one report per Confirmed track (track order), refilling
  // the reports already in `out` in place. Reports `out` no longer needs when the number of
  // confirmed tracks falls are moved to `spare` (when given) and taken back from there when it
  // rises again, so their strings and vectors keep their buffers: once as many confirmed
  // tracks as now have been seen, a frame allocates nothing.
  void evaluateFrame(std::vector<Track>& tracks, std::vector<InterestReport>& out,
                     std::vector<InterestReport>* spare = nullptr) const;
  // One person, without a track: the inputs and the trace.
  InterestReport evaluateOne(double x, double y, double attention, double approach = 0) const;
  // The same into `out`, reusing its trace's buffers (track_id = 0).
  void evaluateOne(double x, double y, double attention, InterestReport& out,
                   double approach = 0) const;

  fuzzy::FuzzySystem& system() { return system_; }
  const fuzzy::FuzzySystem& system() const { return system_; }

  // The rule base must provide inputs Distance, Angle, Attention and output Interest; every
  // edit through system() is checked against this too.
  static Status requirement(const fuzzy::Engine& engine);
  // Attention used when there is no evidence: the "Medium" attention term's peak.
  static double neutralAttention(const fuzzy::Engine& engine);

 private:
  explicit InterestEstimator(fuzzy::FuzzySystem system) : system_(std::move(system)) {}
  fuzzy::FuzzySystem system_;
};

}  // namespace heed::core
