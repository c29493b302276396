// Table III of the multi-agent paper: Look For Person — how long after a person comes nearer
// than 2 m they are detected as a person (a confirmed track), with the PTU sweeping.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "app/eval/experiments/experiments.h"
#include "app/eval/experiments/skill_runs.h"

namespace heed::app::eval {

namespace {

constexpr double kNear = 2.0;  // m, the paper's "nearer than 2 m" (= Look For Person's d_l)
constexpr double kGate = 0.5;  // m, track ↔ person

struct PaperRow {
  double mean, min, max;
};
const PaperRow kPaper[4] = {{515, 139, 1623}, {677, 134, 1682}, {429, 112, 1886}, {512, 143, 1782}};

struct LookRun {
  std::string subject, run;
  double t_near = -1;    // s, the person crossed 2 m (interpolated between frames)
  double t_detect = -1;  // s, detected (frame stamp + that frame's processing time)
  double latency_ms = -1;
  long frames = 0;
  std::string error;
};

std::string lookProtocol(const RunSettings& settings) {
  return "a person approaches from within ±60° of the robot heading; the robot runs its Look For "
         "Person "
         "skill (robot/skills, as heed-robot does): Inspect Around pans between ±" +
         formatNumber(settings.sweep_amplitude_deg, 0) + "° at " +
         formatNumber(settings.sweep_speed_deg_s, 0) + "°/s, tilt " +
         formatNumber(settings.sweep_tilt_deg, 0) + "°" +
         (settings.sweep_mode == "attend"
              ? "; it follows a face-verified track within 3 m, and looks at the head of the "
                "nearest tentative "
                "track within 3 m for up to 1.2 s so its face can be verified"
              : "") +
         "); time = from the person's floor distance to the robot first dropping "
         "below 2 m (interpolated between frames) to the first frame with a confirmed track within "
         "0.5 m of "
         "them that is itself nearer than 2 m, plus that frame's processing (thread CPU) time; "
         "detected before 2 m "
         "counts from the first frame nearer than 2 m; 15 Hz camera";
}

// The timing of one run: when the person first came nearer than 2 m, and when a confirmed
// track of them nearer than 2 m first appeared. Returns false (ends the run) once detected.
struct LookTimer {
  LookRun& lr;
  double prev_d = -1, prev_t = 0;

  bool operator()(const FrameContext& f) {
    const double stamp = f.truth.world.stamp;
    const robot::sim::PersonTruth* person = nullptr;
    for (const auto& p : f.truth.world.people)
      if (p.present) {
        person = &p;
        break;
      }
    if (!person) return true;
    if (lr.t_near < 0 && person->distance < kNear) {
      lr.t_near = stamp;
      if (prev_d >= kNear && prev_d > person->distance)
        lr.t_near = prev_t + (prev_d - kNear) / (prev_d - person->distance) * (stamp - prev_t);
    }
    prev_d = person->distance;
    prev_t = stamp;
    if (lr.t_near < 0) return true;
    for (const auto& t : f.result.tracks) {
      if (t.state != core::TrackState::Confirmed) continue;
      if (t.base.norm() >= kNear || (t.base - person->pos_base).norm() > kGate) continue;
      lr.t_detect = stamp + f.process_cpu_ms / 1000.0;
      lr.latency_ms = 1000.0 * (lr.t_detect - lr.t_near);
      return false;
    }
    return true;
  }
};

LookRun lookRun(const std::string& path, const robot::sim::Scenario& sc,
                const robot::sim::ScenarioParams& params, const RunSettings& settings) {
  LookRun lr;
  lr.subject = paramText(params, "subject");
  lr.run = paramText(params, "run");
  LookTimer timer{lr};
  // The robot's own Look For Person, with the sweep the paper's Table III describes.
  SkillScript script;
  script.skill = "LookForPerson";
  script.arguments = lookArguments(settings, kNear);
  script.after = [&](const FrameContext& f) { return timer(f); };
  script.quick_seconds = 6.0;
  auto out = skillRun(path, params, settings, script);
  if (!out)
    lr.error = out.message();
  else
    lr.frames = out->frames;
  if (settings.verbose)
    std::fprintf(stderr, "  %s subject=%s run=%s: < 2 m at %.2f s, detected at %.2f s: %.0f ms\n",
                 sc.name.c_str(), lr.subject.c_str(), lr.run.c_str(), lr.t_near, lr.t_detect,
                 lr.latency_ms);
  return lr;
}

// NaN-aware minimum and maximum (NaN when empty).
std::pair<double, double> range(const std::vector<double>& v) {
  double mn = NAN, mx = NAN;
  for (double x : v) {
    mn = std::isnan(mn) ? x : std::min(mn, x);
    mx = std::isnan(mx) ? x : std::max(mx, x);
  }
  return {mn, mx};
}

// What the runs add up to: latencies of the detected ones, and the runs that do not count.
struct LookTally {
  std::map<std::string, std::vector<const LookRun*>> by_subject;
  std::vector<double> all;
  long missed = 0, never_near = 0, failed = 0;
  std::string first_error;
};

LookTally tally(std::vector<LookRun>& slots, const std::vector<std::string>& thrown,
                ExperimentReport& rep) {
  LookTally t;
  for (size_t i = 0; i < slots.size(); ++i) {
    if (!thrown[i].empty()) slots[i].error = thrown[i];
    if (!slots[i].error.empty()) {
      ++t.failed;
      if (t.first_error.empty()) t.first_error = slots[i].error;
      continue;
    }
    rep.runs++;
    rep.frames += slots[i].frames;
    t.by_subject[slots[i].subject].push_back(&slots[i]);
    if (slots[i].t_near < 0)
      ++t.never_near;
    else if (slots[i].latency_ms < 0)
      ++t.missed;
    else
      t.all.push_back(slots[i].latency_ms);
  }
  return t;
}

ReportTable byPersonTable(const LookTally& tl) {
  ReportTable t;
  t.name = "by_person";
  t.title = "time from < 2 m to detected (ms), per person";
  t.columns = {"person", "runs", "detected",   "mean",      "median",
               "min",    "max",  "paper mean", "paper min", "paper max"};
  int row = 0;
  for (const auto& [subject, list] : tl.by_subject) {
    std::vector<double> v;
    long reached = 0;
    for (const auto* lr : list) {
      if (lr->t_near >= 0) ++reached;
      if (lr->latency_ms >= 0) v.push_back(lr->latency_ms);
    }
    const auto [mn, mx] = range(v);
    const PaperRow* p = row < 4 ? &kPaper[row] : nullptr;
    t.rows.push_back({Cell::str(subject.empty() ? "-" : subject),
                      Cell::num(static_cast<double>(reached), 0),
                      Cell::num(static_cast<double>(v.size()), 0), Cell::num(mean(v), 0),
                      Cell::num(median(v), 0), Cell::num(mn, 0), Cell::num(mx, 0),
                      Cell::num(p ? p->mean : NAN, 0), Cell::num(p ? p->min : NAN, 0),
                      Cell::num(p ? p->max : NAN, 0)});
    ++row;
  }
  const auto [mn_all, mx_all] = range(tl.all);
  t.rows.push_back({Cell::str("all"), Cell::num(static_cast<double>(tl.all.size() + tl.missed), 0),
                    Cell::num(static_cast<double>(tl.all.size()), 0), Cell::num(mean(tl.all), 0),
                    Cell::num(median(tl.all), 0), Cell::num(mn_all, 0), Cell::num(mx_all, 0),
                    Cell::num(533, 0), Cell::num(112, 0), Cell::num(1886, 0)});
  t.notes.push_back("paper: 10 tries x 4 people; its person rows are matched to ours in order");
  if (tl.missed)
    t.notes.push_back(std::to_string(tl.missed) +
                      " run(s) reached < 2 m but were never detected before the run ended");
  if (tl.never_near)
    t.notes.push_back(std::to_string(tl.never_near) +
                      " run(s) never came nearer than 2 m (not scored)");
  if (tl.failed) t.notes.push_back(std::to_string(tl.failed) + " run(s) failed: " + tl.first_error);
  return t;
}

}  // namespace

ExperimentReport runLookForPerson(const std::string& path, const robot::sim::Scenario& sc,
                                  const RunSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  ExperimentReport rep = newReport(sc, "Table III — Look For Person", lookProtocol(settings));
  const auto runs = plannedRuns(sc, settings);
  std::vector<LookRun> slots(runs.size());
  std::vector<std::function<void()>> tasks;
  for (size_t i = 0; i < runs.size(); ++i)
    tasks.push_back([&, i] { slots[i] = lookRun(path, sc, runs[i], settings); });
  const auto thrown = runParallel(settings.jobs, tasks);
  const LookTally tl = tally(slots, thrown, rep);
  rep.tables.push_back(byPersonTable(tl));
  const double med = median(tl.all);
  const bool all_detected = tl.missed == 0;
  const double mx_all = range(tl.all).second;
  rep.goals.push_back(specGoal("median time", med, 200, "ms", false));
  // A miss counts as an infinite time, which meets no goal.
  rep.goals.push_back(specGoal("max time" + std::string(all_detected ? "" : " (misses count as ∞)"),
                               all_detected ? mx_all : INFINITY, 600, "ms", false));
  if (rep.runs == 0) {
    rep.status = "error";
    rep.message = tl.first_error.empty() ? "no runs" : tl.first_error;
  }
  rep.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace heed::app::eval
