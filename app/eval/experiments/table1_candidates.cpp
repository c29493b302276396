// Table I of the multi-agent paper: person candidates detected at a fixed distance.
#include <chrono>
#include <cmath>
#include <map>

#include "app/eval/experiments/distance_runs.h"
#include "app/eval/experiments/experiments.h"

namespace heed::app::eval {

namespace {

const std::map<double, double> kPaperTable1 = {{1.0, 95.3}, {1.5, 94.1}, {2.0, 94.2}, {2.5, 85.3},
                                               {3.0, 83.2}, {3.5, 80.1}, {4.0, 68.4}};

// core/README.md §11: ≥ 98 % to 3 m, ≥ 95 % @ 4 m, ≥ 90 % @ 5 m (no goal stated in between).
double goalTable1(double d) {
  if (d <= 3.0 + 1e-9) return 98.0;
  if (std::abs(d - 4.0) < 1e-9) return 95.0;
  if (std::abs(d - 5.0) < 1e-9) return 90.0;
  return std::nan("");
}

double lookup(const std::map<double, double>& m, double d) {
  for (const auto& [k, v] : m)
    if (std::abs(k - d) < 1e-6) return v;
  return std::nan("");
}

// Counted frames: the person is present, some of them is in the image and at least half of
// them is unoccluded (the paper's camera looked at the walking person).
bool countedForCandidates(const robot::sim::PersonView& v) {
  return v.in_view && v.visible_fraction >= 0.5;
}

}  // namespace

ExperimentReport runCandidatesAtDistance(const std::string& path, const robot::sim::Scenario& sc,
                                         const RunSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  ExperimentReport rep = newReport(
      sc, "Table I — person candidates at distance",
      "one person walks on an arc at distance d, facing every way; " +
          ptuPolicyText(ptuPolicyFor(sc, settings)) +
          "; a frame counts when the person is in the image and >= 50 % unoccluded; success "
          "= a candidate "
          "within 0.5 m (floor, base_link) of the person's body centre; every 2nd camera "
          "frame at 15 Hz is "
          "processed");
  auto scorer = [](const FrameContext& f, const robot::sim::PersonTruth& p,
                   const robot::sim::PersonView& v) {
    PersonFrameScore s;
    s.counted = countedForCandidates(v);
    double best = kCandidateGate + 1;
    for (const auto& c : f.result.candidates) best = std::min(best, (c.base - p.pos_base).norm());
    s.candidate = s.success = best <= kCandidateGate;
    if (s.success) s.error = best;
    return s;
  };
  const DistanceSweepResult res = runDistanceSweep(path, sc, settings, scorer, 2);
  rep.runs = res.runs;
  rep.frames = res.frames;

  ReportTable t;
  t.name = "by_distance";
  t.title = "candidate within 0.5 m, by distance (all subjects)";
  t.columns = {
      "d (m)",          "frames",   "ours %",      "paper %", "goal %", "met", "false cand./frame",
      "median err (m)", "excluded", "cpu ms/frame"};
  for (const auto& [d, tally] : res.by_distance) {
    const double pct = tally.frames ? 100.0 * tally.success / tally.frames : std::nan("");
    const double goal = goalTable1(d);
    std::string met = "–";
    if (std::isfinite(goal)) {
      met = pct >= goal ? "met" : "NOT MET";
      rep.goals.push_back(
          specGoal("candidate @" + formatNumber(d, 1) + " m", pct, goal, "%", true));
    }
    t.rows.push_back(
        {Cell::num(d, 1), Cell::num(tally.frames, 0), Cell::num(pct, 1),
         Cell::num(lookup(kPaperTable1, d), 1), Cell::num(goal, 0), Cell::str(met),
         Cell::num(
             tally.processed ? double(tally.false_candidates) / tally.processed : std::nan(""), 2),
         Cell::num(median(tally.errors), 3), Cell::num(tally.excluded, 0),
         Cell::num(tally.processed ? tally.ms_sum / tally.processed : std::nan(""), 1)});
  }
  t.notes.push_back("paper: 4 people, 15 fps colour-with-depth, 1021–1121 frames per distance");
  rep.tables.push_back(std::move(t));

  finishDistanceReport(
      rep, res, "candidate",
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return rep;
}

}  // namespace heed::app::eval
