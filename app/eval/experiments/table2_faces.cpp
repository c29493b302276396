// Table II of the multi-agent paper: faces verified on the person's candidate at a fixed
// distance, the person always looking at the camera.
#include <chrono>
#include <cmath>
#include <map>

#include "app/eval/experiments/distance_runs.h"
#include "app/eval/experiments/experiments.h"

namespace heed::app::eval {

namespace {

const std::map<double, double> kPaperTable2 = {
    {1.0, 95.2}, {1.5, 83.4}, {2.0, 70.8}, {2.5, 14.7}, {3.0, 0.0}};

// core/README.md §11: ≥ 95 % to 2.5 m, ≥ 80 % @ 3 m, ≥ 50 % @ 3.5 m at 320×240.
double goalTable2(double d) {
  if (d <= 2.5 + 1e-9) return 95.0;
  if (std::abs(d - 3.0) < 1e-9) return 80.0;
  if (std::abs(d - 3.5) < 1e-9) return 50.0;
  return std::nan("");
}

double lookup(const std::map<double, double>& m, double d) {
  for (const auto& [k, v] : m)
    if (std::abs(k - d) < 1e-6) return v;
  return std::nan("");
}

// The verified face lies on the person's true face (its centre inside the true face box,
// enlarged by half its size): a face found on a poster or a shirt does not count.
bool onTrueFace(const cv::Rect& found, const cv::Rect& truth) {
  if (truth.empty()) return true;  // no box to check against
  const cv::Point2d c(found.x + 0.5 * found.width, found.y + 0.5 * found.height);
  const double mx = 0.5 * truth.width, my = 0.5 * truth.height;
  return c.x >= truth.x - mx && c.x <= truth.x + truth.width + mx && c.y >= truth.y - my &&
         c.y <= truth.y + truth.height + my;
}

}  // namespace

ExperimentReport runFacesAtDistance(const std::string& path, const robot::sim::Scenario& sc,
                                    const RunSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  ExperimentReport rep = newReport(
      sc, "Table II — faces at distance",
      "one person walks on an arc at distance d looking at the camera; " +
          ptuPolicyText(ptuPolicyFor(sc, settings)) +
          "; a frame counts when the person is in the image and their face is "
          "turned to the camera (< 45°) and >= 50 % unoccluded; success = a candidate "
          "within 0.5 m of the "
          "person with a verified face whose centre lies on the true face box; every camera "
          "frame at 15 Hz, "
          "the face check run on every frame (face_schedule.recheck_interval = 0: the "
          "default re-checks a "
          "confirmed person only every 0.5 s, which this table would count as misses)");
  const int width = sc.camera.width, height = sc.camera.height;
  auto scorer = [](const FrameContext& f, const robot::sim::PersonTruth& p,
                   const robot::sim::PersonView& v) {
    PersonFrameScore s;
    s.counted = v.in_view && v.face_visible;
    s.face_px = v.face_size_px;
    double best = kCandidateGate + 1;
    for (const auto& c : f.result.candidates) {
      const double d = (c.base - p.pos_base).norm();
      if (d > kCandidateGate) continue;
      best = std::min(best, d);
      if (c.face && onTrueFace(c.face_rect, v.face_box)) s.success = true;
    }
    s.candidate = best <= kCandidateGate;
    if (s.candidate) s.error = best;
    return s;
  };
  const DistanceSweepResult res = runDistanceSweep(path, sc, settings, scorer, 1);
  rep.runs = res.runs;
  rep.frames = res.frames;

  ReportTable t;
  t.name = "by_distance";
  t.title = "face verified on the person, by distance (all subjects), " + std::to_string(width) +
            "x" + std::to_string(height);
  t.columns = {"d (m)", "frames",      "ours %",  "paper %",  "goal %",
               "met",   "candidate %", "face px", "excluded", "cpu ms/frame"};
  for (const auto& [d, tally] : res.by_distance) {
    const double pct = tally.frames ? 100.0 * tally.success / tally.frames : std::nan("");
    const double cand = tally.frames ? 100.0 * tally.candidate / tally.frames : std::nan("");
    const double goal = goalTable2(d);
    std::string met = "–";
    if (std::isfinite(goal)) {
      met = pct >= goal ? "met" : "NOT MET";
      rep.goals.push_back(specGoal("face @" + formatNumber(d, 1) + " m", pct, goal, "%", true));
    }
    t.rows.push_back(
        {Cell::num(d, 1), Cell::num(tally.frames, 0), Cell::num(pct, 1),
         Cell::num(lookup(kPaperTable2, d), 1), Cell::num(goal, 0), Cell::str(met),
         Cell::num(cand, 1),
         Cell::num(tally.frames ? tally.face_px_sum / tally.frames : std::nan(""), 1),
         Cell::num(tally.excluded, 0),
         Cell::num(tally.processed ? tally.ms_sum / tally.processed : std::nan(""), 1)});
  }
  t.notes.push_back(
      "paper: 4 people, 320x240, 15 s per distance, 838–944 frames per distance; "
      "face px = true face width (0.15 m) in the image");
  rep.tables.push_back(std::move(t));

  finishDistanceReport(
      rep, res, "face",
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return rep;
}

}  // namespace heed::app::eval
