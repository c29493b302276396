// The crowd experiment: people walking freely; CLEAR-MOT and identity metrics of the tracker
// against ground truth on the floor.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

#include "app/eval/experiments/experiments.h"
#include "core/metrics/mot_accumulator.h"
#include "core/metrics/mot_distances.h"

namespace heed::app::eval {

namespace {

constexpr double kGate = 0.5;         // m
constexpr double kMinVisible = 0.25;  // a person counts when at least this much is unoccluded

struct CrowdRun {
  core::MotMetrics all, confirmed;
  long frames = 0, gt_frames = 0;
  std::string error;
};

// Whether a base_link point falls on the plan-view grid of the frame.
bool onMap(const core::PlanViewGeometry& g, const Eigen::Vector2d& p) {
  int r = 0, c = 0;
  return g.toCell(p, r, c);
}

// The people who count in a frame (in the image, visible enough, on the map) and the ones
// whose nearby hypotheses are ignored.
struct FrameTruth {
  std::vector<long> ids;
  std::vector<cv::Point2d> pos;
  std::vector<Eigen::Vector2d> ignored;
};

void countPeople(const FrameContext& f, FrameTruth& gt) {
  gt.ids.clear();
  gt.pos.clear();
  gt.ignored.clear();
  const auto& people = f.truth.world.people;
  for (size_t k = 0; k < people.size(); ++k) {
    const auto& p = people[k];
    if (!p.present) continue;
    const bool in_view = k < f.truth.views.size() && f.truth.views[k].in_view;
    const bool counts = in_view && f.truth.views[k].visible_fraction >= kMinVisible &&
                        onMap(f.result.maps.grid, p.pos_base);
    if (counts) {
      gt.ids.push_back(p.id);
      gt.pos.emplace_back(p.pos_base.x(), p.pos_base.y());
    } else {
      gt.ignored.push_back(p.pos_base);
    }
  }
}

// --dump DIR: one CSV line per person, candidate, track and track-candidate pair of the frame
// (kind gt / ignored / cand / track / pair; base_link floor m), for looking into identity
// switches.
void dumpFrame(std::ofstream& dump, const FrameContext& f, const FrameTruth& gt) {
  const auto& people = f.truth.world.people;
  const auto& stamp = f.result.stamp;
  for (size_t k = 0; k < people.size(); ++k) {
    const auto& p = people[k];
    if (!p.present) continue;
    const bool counted = std::find(gt.ids.begin(), gt.ids.end(), long(p.id)) != gt.ids.end();
    const double vis = k < f.truth.views.size() ? f.truth.views[k].visible_fraction : 0.0;
    const bool face = k < f.truth.views.size() && f.truth.views[k].face_visible;
    dump << f.index << ',' << stamp << ',' << (counted ? "gt" : "ignored") << ',' << p.id << ','
         << p.pos_base.x() << ',' << p.pos_base.y() << ",," << vis << ',' << face << ",,\n";
  }
  for (size_t k = 0; k < f.result.candidates.size(); ++k) {
    const auto& c = f.result.candidates[k];
    dump << f.index << ',' << stamp << ",cand," << k << ',' << c.base.x() << ',' << c.base.y()
         << ",," << c.likelihood << ',' << c.face << ",,\n";
  }
  for (const auto& t : f.result.tracks)
    dump << f.index << ',' << stamp << ",track," << t.id << ',' << t.base.x() << ',' << t.base.y()
         << ',' << core::toString(t.state) << ",," << t.face_this_frame << ',' << t.sigma() << ','
         << t.matched << '\n';
  for (const auto& t : f.result.tracks)
    for (size_t k = 0; k < f.result.candidates.size(); ++k)
      dump << f.index << ',' << stamp << ",pair," << t.id << ',' << k << ','
           << core::bhattacharyya(t.color, f.result.candidates[k].color) << ",,,,,\n";
}

// The tracker's hypotheses: every live track, and the confirmed ones.
struct Hypotheses {
  std::vector<long> all_ids, confirmed_ids;
  std::vector<cv::Point2d> all_pos, confirmed_pos;
};

void collectHypotheses(const FrameContext& f, const FrameTruth& gt, Hypotheses& h) {
  h.all_ids.clear();
  h.confirmed_ids.clear();
  h.all_pos.clear();
  h.confirmed_pos.clear();
  for (const auto& t : f.result.tracks) {
    if (t.state == core::TrackState::Lost) continue;
    // Near a person who does not count (and no counted one): ignore.
    bool near_counted = false, near_ignored = false;
    for (const auto& g : gt.pos)
      near_counted |= std::hypot(g.x - t.base.x(), g.y - t.base.y()) <= kGate;
    for (const auto& g : gt.ignored) near_ignored |= (g - t.base).norm() <= kGate;
    if (near_ignored && !near_counted) continue;
    h.all_ids.push_back(t.id);
    h.all_pos.emplace_back(t.base.x(), t.base.y());
    if (t.state == core::TrackState::Confirmed) {
      h.confirmed_ids.push_back(t.id);
      h.confirmed_pos.emplace_back(t.base.x(), t.base.y());
    }
  }
}

// One run of the scenario with `params`, scored frame by frame.
CrowdRun crowdRun(const std::string& path, const robot::sim::Scenario& sc,
                  const robot::sim::ScenarioParams& params, const RunSettings& settings,
                  size_t index) {
  CrowdRun cr;
  core::MotAccumulator acc_all, acc_conf;
  RunHooks hooks = ptuHooks(ptuPolicyFor(sc, settings), sc, settings);
  FrameTruth gt;
  Hypotheses h;
  std::string run_error;
  std::ofstream dump;
  if (!settings.dump_dir.empty()) {
    dump.open(settings.dump_dir + "/crowd_run" + std::to_string(index) + ".csv");
    dump << "frame,stamp,kind,id,x,y,state,visible,face,sigma,matched\n";
  }
  hooks.after = [&](const FrameContext& f) {
    countPeople(f, gt);
    if (!gt.ids.empty()) cr.gt_frames++;
    if (dump.is_open()) dumpFrame(dump, f, gt);
    collectHypotheses(f, gt, h);
    auto st = acc_all.update(f.index, gt.ids, h.all_ids,
                             core::euclideanDistanceMatrix(gt.pos, h.all_pos, kGate));
    if (st)
      st = acc_conf.update(f.index, gt.ids, h.confirmed_ids,
                           core::euclideanDistanceMatrix(gt.pos, h.confirmed_pos, kGate));
    if (!st) {
      run_error = "metrics: " + st.message();
      return false;
    }
    return true;
  };
  auto out = simulateRun(path, params, settings, hooks, 1, 4.0);
  if (!out)
    cr.error = out.message();
  else if (!run_error.empty())
    cr.error = run_error;
  if (!cr.error.empty()) return cr;
  cr.frames = out->frames;
  cr.all = acc_all.computeMetrics();
  cr.confirmed = acc_conf.computeMetrics();
  return cr;
}

ReportTable motTable(const core::MotMetrics& a, const core::MotMetrics& c,
                     const std::string& first_error) {
  ReportTable t;
  t.name = "mot";
  t.title = "CLEAR-MOT / identity metrics (floor, 0.5 m gate)";
  t.columns = {"tracks", "MOTA %", "MOTP (m)", "IDF1 %", "IDSW",  "Frag", "MT",     "PT",
               "ML",     "FP",     "FN",       "Prec %", "Rec %", "GT",   "objects"};
  auto row = [](const std::string& name, const core::MotMetrics& m) {
    return std::vector<Cell>{Cell::str(name),
                             Cell::num(100 * m.mota, 1),
                             Cell::num(m.motp, 3),
                             Cell::num(100 * m.idf1, 1),
                             Cell::num(m.num_switches, 0),
                             Cell::num(m.num_fragmentations, 0),
                             Cell::num(m.mostly_tracked, 0),
                             Cell::num(m.partially_tracked, 0),
                             Cell::num(m.mostly_lost, 0),
                             Cell::num(m.num_false_positives, 0),
                             Cell::num(m.num_misses, 0),
                             Cell::num(100 * m.precision, 1),
                             Cell::num(100 * m.recall, 1),
                             Cell::num(m.num_objects, 0),
                             Cell::num(m.num_unique_objects, 0)};
  };
  t.rows.push_back(row("tentative+confirmed", a));
  t.rows.push_back(row("confirmed only", c));
  t.notes.push_back(
      "MOTP = mean floor position error of the matches (lower is better); GT = person-frames "
      "scored; core/README.md §11 sets no number for these");
  if (!first_error.empty()) t.notes.push_back("failed runs: " + first_error);
  return t;
}

}  // namespace

ExperimentReport runCrowd(const std::string& path, const robot::sim::Scenario& sc,
                          const RunSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  ExperimentReport rep = newReport(
      sc, "crowd — CLEAR-MOT and identity metrics",
      "ground truth = people in the image, >= 25 % unoccluded and on the plan-view map, at their "
      "body "
      "centre; hypotheses = the tracker's Tentative + Confirmed tracks (Lost = predicted ones "
      "excluded), "
      "at Track::base; Euclidean floor distance in base_link, gate 0.5 m, matching as "
      "py-motmetrics; "
      "a hypothesis within 0.5 m of a person who does not count (hidden, off the map) is ignored, "
      "not a "
      "false positive; PTU as the scenario sets it; every camera frame");
  const auto runs = plannedRuns(sc, settings);
  std::vector<CrowdRun> slots(runs.size());
  std::vector<std::function<void()>> tasks;
  for (size_t i = 0; i < runs.size(); ++i)
    tasks.push_back([&, i] { slots[i] = crowdRun(path, sc, runs[i], settings, i); });
  const auto thrown = runParallel(settings.jobs, tasks);
  std::vector<core::MotMetrics> all, conf;
  std::string first_error;
  for (size_t i = 0; i < slots.size(); ++i) {
    const std::string err = !thrown[i].empty() ? thrown[i] : slots[i].error;
    if (!err.empty()) {
      if (first_error.empty()) first_error = err;
      continue;
    }
    rep.runs++;
    rep.frames += slots[i].frames;
    all.push_back(slots[i].all);
    conf.push_back(slots[i].confirmed);
  }
  if (rep.runs == 0) {
    rep.status = "error";
    rep.message = first_error.empty() ? "no runs" : first_error;
  } else {
    rep.tables.push_back(
        motTable(core::combineMotMetrics(all), core::combineMotMetrics(conf), first_error));
  }
  rep.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace heed::app::eval
