// Table III of the multi-agent paper: Look For Person — how long after a person comes nearer
// than 2 m they are detected as a person (a confirmed track), with the PTU sweeping.
#include <chrono>
#include <cmath>
#include <map>

#include "app/eval/experiments/experiments.h"

namespace heed::app::eval {

namespace {

constexpr double kNear = 2.0;   // m, the paper's "nearer than 2 m" (= Look For Person's d_l)
constexpr double kGate = 0.5;   // m, track ↔ person

struct PaperRow {
  double mean, min, max;
};
const PaperRow kPaper[4] = {{515, 139, 1623}, {677, 134, 1682}, {429, 112, 1886}, {512, 143, 1782}};

struct LookRun {
  std::string subject, run;
  double t_near = -1;     // s, the person crossed 2 m (interpolated between frames)
  double t_detect = -1;   // s, detected (frame stamp + that frame's processing time)
  double latency_ms = -1;
  long frames = 0;
  std::string error;
};

}  // namespace

ExperimentReport runLookForPerson(const std::string& path, const robot::sim::Scenario& sc,
                                  const RunSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  ExperimentReport rep;
  rep.scenario = sc.name;
  rep.experiment = sc.experiment;
  rep.title = "Table III — Look For Person";
  rep.protocol =
      "a person approaches from within ±60° of the robot heading; the PTU sweeps (Inspect-Around-like: "
      "pan between ±" + fixed(settings.sweep_amplitude_deg, 0) + "° at " + fixed(settings.sweep_speed_deg_s, 0) +
      "°/s, tilt " + fixed(settings.sweep_tilt_deg, 0) + "°); time = from the person's floor distance to the robot first dropping "
      "below 2 m (interpolated between frames) to the first frame with a confirmed track within 0.5 m of "
      "them that is itself nearer than 2 m, plus that frame's processing time; detected before 2 m counts "
      "from the first frame nearer than 2 m; 15 Hz camera";
  const auto runs = plannedRuns(sc, settings);
  std::vector<LookRun> slots(runs.size());
  std::vector<std::function<void()>> tasks;
  for (size_t i = 0; i < runs.size(); ++i) {
    tasks.push_back([&, i] {
      LookRun& lr = slots[i];
      lr.subject = paramText(runs[i], "subject");
      lr.run = paramText(runs[i], "run");
      RunHooks hooks = ptuHooks("sweep", sc, settings);
      double prev_d = -1, prev_t = 0;
      hooks.after = [&](const FrameContext& f) {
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
          lr.t_detect = stamp + f.process_ms / 1000.0;
          lr.latency_ms = 1000.0 * (lr.t_detect - lr.t_near);
          return false;
        }
        return true;
      };
      auto out = simulateRun(path, runs[i], settings, hooks, 1, 6.0);
      if (!out) lr.error = out.message();
      else lr.frames = out->frames;
    });
  }
  const auto thrown = runParallel(settings.jobs, tasks);

  std::map<std::string, std::vector<const LookRun*>> by_subject;
  std::vector<double> all;
  long missed = 0, never_near = 0, failed = 0;
  std::string first_error;
  for (size_t i = 0; i < slots.size(); ++i) {
    if (!thrown[i].empty()) slots[i].error = thrown[i];
    if (!slots[i].error.empty()) {
      ++failed;
      if (first_error.empty()) first_error = slots[i].error;
      continue;
    }
    rep.runs++;
    rep.frames += slots[i].frames;
    by_subject[slots[i].subject].push_back(&slots[i]);
    if (slots[i].t_near < 0) ++never_near;
    else if (slots[i].latency_ms < 0) ++missed;
    else all.push_back(slots[i].latency_ms);
  }

  Table t;
  t.name = "by_person";
  t.title = "time from < 2 m to detected (ms), per person";
  t.columns = {"person", "runs", "detected", "mean", "median", "min", "max", "paper mean", "paper min",
               "paper max"};
  int row = 0;
  for (const auto& [subject, list] : by_subject) {
    std::vector<double> v;
    long reached = 0;
    for (const auto* lr : list) {
      if (lr->t_near >= 0) ++reached;
      if (lr->latency_ms >= 0) v.push_back(lr->latency_ms);
    }
    double mn = NAN, mx = NAN;
    for (double x : v) {
      mn = std::isnan(mn) ? x : std::min(mn, x);
      mx = std::isnan(mx) ? x : std::max(mx, x);
    }
    const PaperRow* p = row < 4 ? &kPaper[row] : nullptr;
    t.rows.push_back({Value::str(subject.empty() ? "-" : subject), Value::num(static_cast<double>(reached), 0),
                      Value::num(static_cast<double>(v.size()), 0), Value::num(mean(v), 0), Value::num(median(v), 0),
                      Value::num(mn, 0), Value::num(mx, 0), Value::num(p ? p->mean : NAN, 0),
                      Value::num(p ? p->min : NAN, 0), Value::num(p ? p->max : NAN, 0)});
    ++row;
  }
  double mx_all = NAN, mn_all = NAN;
  for (double x : all) {
    mx_all = std::isnan(mx_all) ? x : std::max(mx_all, x);
    mn_all = std::isnan(mn_all) ? x : std::min(mn_all, x);
  }
  t.rows.push_back({Value::str("all"), Value::num(static_cast<double>(all.size() + missed), 0),
                    Value::num(static_cast<double>(all.size()), 0), Value::num(mean(all), 0),
                    Value::num(median(all), 0), Value::num(mn_all, 0), Value::num(mx_all, 0),
                    Value::num(533, 0), Value::num(112, 0), Value::num(1886, 0)});
  t.notes.push_back("paper: 10 tries x 4 people; its person rows are matched to ours in order");
  if (missed) t.notes.push_back(std::to_string(missed) + " run(s) reached < 2 m but were never detected before the run ended");
  if (never_near) t.notes.push_back(std::to_string(never_near) + " run(s) never came nearer than 2 m (not scored)");
  if (failed) t.notes.push_back(std::to_string(failed) + " run(s) failed: " + first_error);
  rep.tables.push_back(std::move(t));

  const double med = median(all);
  const bool all_detected = missed == 0;
  rep.goals.push_back({"median time", med, "ms", "≤ 200 ms", std::isfinite(med) && med <= 200});
  rep.goals.push_back({"max time" + std::string(all_detected ? "" : " (misses count as ∞)"),
                       all_detected ? mx_all : INFINITY, "ms", "≤ 600 ms",
                       all_detected && std::isfinite(mx_all) && mx_all <= 600});
  if (rep.runs == 0) {
    rep.status = "error";
    rep.message = first_error.empty() ? "no runs" : first_error;
  }
  rep.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace heed::app::eval
