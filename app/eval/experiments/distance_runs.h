#pragma once
// The runs shared by Tables I and II: one person walking at a fixed distance d, the PTU
// fixating them (from ground truth), every processed frame scored per person, tallied by d.
// Threading: runDistanceSweep() runs settings.jobs runs at a time, each with its own world
// and pipeline; the scorer is called concurrently from those threads (it must be pure).
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "app/eval/experiments/eval_common.h"

namespace heed::app::eval {

struct PersonFrameScore {
  bool counted = false;  // the frame counts for this person (protocol)
  bool success = false;
  bool candidate = false;  // a candidate within the gate (Table II reports it too)
  double error = -1;       // m, position error of the matched candidate (< 0: none)
  double face_px = 0;      // true face width in the image (px)
};

struct DistanceTally {
  long frames = 0;  // counted frames
  long success = 0;
  long candidate = 0;
  long excluded = 0;          // frames with the person present but not counted
  long false_candidates = 0;  // candidates farther than the gate from every person
  long processed = 0;         // frames processed
  std::vector<double> errors;
  double face_px_sum = 0;
  double ms_sum = 0;
  void add(const DistanceTally& o);
};

using PersonScorer = std::function<PersonFrameScore(
    const FrameContext&, const robot::sim::PersonTruth&, const robot::sim::PersonView&)>;

struct DistanceSweepResult {
  std::map<double, DistanceTally> by_distance;
  std::map<std::string, std::map<double, DistanceTally>> by_subject;  // subject → d → tally
  std::vector<std::string> errors;
  long runs = 0, frames = 0;
};

// `stride`: camera periods between processed frames.
DistanceSweepResult runDistanceSweep(const std::string& path, const robot::sim::Scenario& sc,
                                     const RunSettings& settings, const PersonScorer& scorer,
                                     int stride);

// The gate of Tables I/II (m, floor distance between a candidate and the person's centre).
constexpr double kCandidateGate = 0.5;

// Candidates farther than the gate from every present person.
long countFalseCandidates(const core::PerceptionResult& r, const robot::sim::FrameTruth& t);

// Appends the "<what> % by subject and distance" table, the failed-run notes and the wall
// time to a distance experiment's report (Tables I and II).
void finishDistanceReport(ExperimentReport& rep, const DistanceSweepResult& res,
                          const std::string& what, double wall_seconds);

}  // namespace heed::app::eval
