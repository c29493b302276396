// Table IV of the multi-agent paper: Face Person — P0 comes to the robot, is found by Look For
// Person, then walks a ≈6.5 m path in front of P1 and behind P2 while Face Person keeps the
// PTU and the robot turned to them; also with P1 in P0's clothes.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "app/eval/experiments/experiments.h"
#include "app/eval/experiments/serve_runs.h"

namespace heed::app::eval {

namespace {

constexpr double kLookNear = 1.5;  // m: P0 comes to 1 m; P2 stands at ≥ 1.77 m

std::string variantName(const std::string& v) {
  if (v == "own") return "P1 in own clothes";
  if (v == "same") return "P1 in P0's clothes";
  return v.empty() ? "all" : v;
}

}  // namespace

ExperimentReport runFacePerson(const std::string& path, const robot::sim::Scenario& sc,
                               const RunSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  ExperimentReport rep =
      newReport(sc, "Table IV — Face Person",
                "the robot runs Look For Person (people nearer " + formatNumber(kLookNear, 1) +
                    " m); on PersonFound it starts Face Person on that track (robot/skills, as "
                    "heed-robot does: Fixate Point + "
                    "Align Robot To PTU); a failed Face Person restarts Look For Person, then Face "
                    "Person (a restart); frames are "
                    "scored from the first PersonFound, or from P0 first coming nearer than " +
                    formatNumber(kLookNear, 1) +
                    " m if that was earlier; a frame is tracked when the served track is confirmed "
                    "and within 0.5 m of P0; a run "
                    "succeeds with no restart and the served track on P0 at its end; 15 Hz camera");
  const auto runs = serveRuns(path, sc, settings, "FacePerson", {}, kLookNear, "p1dress");
  ReportTable t;
  t.name = "by_variant";
  t.title = "Face Person runs, frames tracked (%)";
  t.columns = {"variant",    "runs",     "succeeded",  "tracked mean", "tracked min",
               "P0 in view", "restarts", "paper runs", "paper tracked"};
  std::vector<std::string> variants;
  for (const auto& r : runs)
    if (std::find(variants.begin(), variants.end(), r.variant) == variants.end())
      variants.push_back(r.variant);
  const ServeTally all = tallyRuns(runs, "", false);
  for (const auto& v : variants) {
    const ServeTally vt = tallyRuns(runs, v, false);
    if (vt.runs == 0) continue;
    t.rows.push_back({Cell::str(variantName(v)), Cell::num(vt.runs, 0), Cell::num(vt.succeeded, 0),
                      Cell::num(mean(vt.tracked), 1),
                      Cell::num(*std::min_element(vt.tracked.begin(), vt.tracked.end()), 1),
                      Cell::num(mean(vt.in_view), 1), Cell::num(vt.restarts, 0),
                      Cell::str(v == "same" ? "-" : "17/20"),
                      Cell::str(v == "same" ? "-" : "80–95")});
    rep.goals.push_back(specGoal("runs succeeded, " + variantName(v),
                                 100.0 * vt.succeeded / vt.runs, 100, "%", true));
    rep.goals.push_back(
        specGoal("frames tracked (mean), " + variantName(v), mean(vt.tracked), 98, "%", true));
  }
  t.notes.push_back(
      "paper: 20 runs, P1 in their own clothes; it reports no run with P1 dressed as P0");
  if (all.failed)
    t.notes.push_back(std::to_string(all.failed) + " run(s) failed: " + all.first_error);
  rep.tables.push_back(t);
  rep.runs = all.runs;
  for (const auto& r : runs) rep.frames += r.frames;
  if (all.runs == 0) {
    rep.status = "error";
    rep.message = all.first_error.empty() ? "no runs" : all.first_error;
  }
  rep.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace heed::app::eval
