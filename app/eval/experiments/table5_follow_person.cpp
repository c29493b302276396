// Table V of the multi-agent paper: Follow Person — P0 comes to the robot, is found by Look For
// Person, then leads it ≈8 m across the room and back while P1 crosses between them; Follow
// Person keeps d_fp (0.8 m) from P0 through Approach Target's virtual force field.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "app/eval/experiments/experiments.h"
#include "app/eval/experiments/serve_runs.h"

namespace heed::app::eval {

namespace {
constexpr double kLookNear = 1.5;  // m: P0 comes to 0.75 m; P1 enters later, farther away
constexpr double kKeep = 0.8;      // m, d_fp
}  // namespace

ExperimentReport runFollowPerson(const std::string& path, const robot::sim::Scenario& sc,
                                 const RunSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  ExperimentReport rep =
      newReport(sc, "Table V — Follow Person",
                "the robot runs Look For Person (people nearer " + formatNumber(kLookNear, 1) +
                    " m); on PersonFound it starts Follow Person on that track, keeping " +
                    formatNumber(kKeep, 1) +
                    " m (robot/skills, as heed-robot does: Fixate Point + Approach Target with "
                    "sonar repulsion); a failed Follow "
                    "Person restarts Look For Person, then Follow Person (a restart); frames are "
                    "scored from the first "
                    "PersonFound, or from P0 first coming nearer than " +
                    formatNumber(kLookNear, 1) +
                    " m if that was earlier; a "
                    "frame is tracked when the served track is confirmed and within 0.5 m of P0; a "
                    "run succeeds with no restart, no "
                    "collision (the robot's footprint touching a wall, box or person) and the "
                    "served track on P0 at its end");
  const auto runs = serveRuns(path, sc, settings, "FollowPerson",
                              {{"distance", std::to_string(kKeep)}}, kLookNear, "");
  const ServeTally all = tallyRuns(runs, "", true);
  std::vector<double> closest, kept;
  for (const auto& r : runs) {
    if (!r.error.empty()) continue;
    if (r.min_distance >= 0) closest.push_back(r.min_distance);
    for (double d : r.distances) kept.push_back(d);
  }
  ReportTable t;
  t.name = "runs";
  t.title = "Follow Person runs";
  t.columns = {"runs",       "succeeded",       "tracked mean %",  "tracked min %",
               "restarts",   "collisions",      "closest to P0 m", "P0 distance median m",
               "paper runs", "paper tracked %", "paper restarts"};
  if (all.runs > 0)
    t.rows.push_back(
        {Cell::num(all.runs, 0), Cell::num(all.succeeded, 0), Cell::num(mean(all.tracked), 1),
         Cell::num(*std::min_element(all.tracked.begin(), all.tracked.end()), 1),
         Cell::num(all.restarts, 0), Cell::num(all.collisions, 0),
         Cell::num(closest.empty() ? NAN : *std::min_element(closest.begin(), closest.end()), 2),
         Cell::num(median(kept), 2), Cell::str("16/20"), Cell::str("74–92"), Cell::str("1–2")});
  t.notes.push_back(
      "P0 distance: the robot–P0 floor distance over the served frames (P0 also walks away and "
      "comes back, so it is not only the kept distance)");
  if (all.failed)
    t.notes.push_back(std::to_string(all.failed) + " run(s) failed: " + all.first_error);
  rep.tables.push_back(t);
  rep.runs = all.runs;
  for (const auto& r : runs) rep.frames += r.frames;
  if (all.runs > 0) {
    rep.goals.push_back(
        specGoal("runs succeeded", 100.0 * all.succeeded / all.runs, 100, "%", true));
    rep.goals.push_back(specGoal("frames tracked (mean)", mean(all.tracked), 97, "%", true));
    rep.goals.push_back(specGoal("restarts", all.restarts, 0, "", false));
    rep.goals.push_back(specGoal("collisions", all.collisions, 0, "", false));
  } else {
    rep.status = "error";
    rep.message = all.first_error.empty() ? "no runs" : all.first_error;
  }
  rep.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace heed::app::eval
