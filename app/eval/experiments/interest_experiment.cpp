// The interest experiments (interest.scn, interest-classes.scn): who wants to interact gets
// the highest interest; AUROC of interest against the wants-to-interact label; with --dump
// DIR one interest-over-time PNG per run.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>

#include "app/common/resource_dir.h"
#include "app/eval/experiments/experiments.h"
#include "app/eval/experiments/interest_plot.h"
#include "core/interest/interest_estimator.h"

namespace heed::app::eval {

namespace {

constexpr double kGate = 0.5;
constexpr double kBin = 2.0;  // s, timeline bins

struct Bin {
  long tracked = 0, first = 0;
  std::map<std::string, std::vector<double>> interest;  // person → interests in the bin
};

struct InterestRun {
  long frames = 0;
  long interested_in_view = 0, interested_tracked = 0, ranked_first = 0, ranked_first_in_view = 0;
  // Frames where the interested person is tracked and at least one other person is confirmed
  // too: the only frames where "ranked first" is a choice.
  long contested = 0, contested_first = 0;
  std::vector<double> scores;
  std::vector<bool> labels;
  std::map<int, Bin> bins;
  std::map<std::string, std::vector<double>> per_person;
  std::map<std::string, InterestSeries> series;  // per person, this run only (for the plot)
  bool pipeline_interest = false;
  std::string error;
};

// Greedy one-to-one match of confirmed tracks to present people by floor distance.
std::vector<int> matchTracks(const std::vector<const core::Track*>& tracks,
                             const std::vector<robot::sim::PersonTruth>& people) {
  struct Pair {
    double d;
    size_t t, p;
  };
  std::vector<Pair> pairs;
  for (size_t t = 0; t < tracks.size(); ++t)
    for (size_t p = 0; p < people.size(); ++p) {
      if (!people[p].present) continue;
      const double d = (tracks[t]->base - people[p].pos_base).norm();
      if (d <= kGate) pairs.push_back({d, t, p});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
  std::vector<int> person_of(tracks.size(), -1);
  std::vector<char> used(people.size(), 0);
  for (const auto& pr : pairs) {
    if (person_of[pr.t] >= 0 || used[pr.p]) continue;
    person_of[pr.t] = static_cast<int>(pr.p);
    used[pr.p] = 1;
  }
  return person_of;
}

int binOf(double stamp) { return static_cast<int>(std::floor(stamp / kBin)); }

// Scratch of one run's interest evaluation when the pipeline reports none.
struct InterestScratch {
  std::vector<core::Track> tracks;
  std::vector<core::InterestReport> reports;
};

// Interest per confirmed track: the pipeline's when it reports it (and `own` is set), else
// `estimator`'s, evaluated here on the pipeline's tracks.
std::map<int, double> frameInterest(const FrameContext& f, const core::InterestEstimator& estimator,
                                    bool own, InterestScratch& scratch, InterestRun& ir) {
  std::map<int, double> interest;
  if (own && !f.result.interest.empty()) {
    for (const auto& r : f.result.interest) interest[r.track_id] = r.interest;
    ir.pipeline_interest = true;
    return interest;
  }
  scratch.tracks = f.result.tracks;
  scratch.reports.clear();
  estimator.evaluate(scratch.tracks, scratch.reports);
  for (const auto& r : scratch.reports) interest[r.track_id] = r.interest;
  return interest;
}

// Whether the interested person(s) of the frame are tracked and ranked first.
void scoreInterested(const FrameContext& f, const std::vector<const core::Track*>& confirmed,
                     const std::vector<int>& person_of, std::map<int, double>& interest,
                     InterestRun& ir) {
  const auto& people = f.truth.world.people;
  for (size_t p = 0; p < people.size(); ++p) {
    if (!people[p].present || !people[p].wants_to_interact) continue;
    const bool in_view = p < f.truth.views.size() && f.truth.views[p].in_view;
    if (in_view) ir.interested_in_view++;
    int mine = -1;
    for (size_t k = 0; k < confirmed.size(); ++k)
      if (person_of[k] == static_cast<int>(p)) mine = static_cast<int>(k);
    Bin& bin = ir.bins[binOf(f.truth.world.stamp)];
    if (mine < 0) continue;
    ir.interested_tracked++;
    bin.tracked++;
    const double mine_i = interest[confirmed[mine]->id];
    bool first = true;
    for (size_t k = 0; k < confirmed.size(); ++k)
      if (static_cast<int>(k) != mine && interest[confirmed[k]->id] >= mine_i) first = false;
    if (confirmed.size() >= 2) {
      ir.contested++;
      ir.contested_first += first;
    }
    if (first) {
      ir.ranked_first++;
      bin.first++;
      if (in_view) ir.ranked_first_in_view++;
    }
  }
}

void scoreFrame(const FrameContext& f, const core::InterestEstimator& estimator, bool own,
                InterestScratch& scratch, InterestRun& ir) {
  const auto& people = f.truth.world.people;
  std::map<int, double> interest = frameInterest(f, estimator, own, scratch, ir);
  std::vector<const core::Track*> confirmed;
  for (const auto& t : f.result.tracks)
    if (t.state == core::TrackState::Confirmed && interest.count(t.id)) confirmed.push_back(&t);
  const std::vector<int> person_of = matchTracks(confirmed, people);
  scoreInterested(f, confirmed, person_of, interest, ir);
  for (size_t k = 0; k < confirmed.size(); ++k) {
    if (person_of[k] < 0) continue;
    const auto& p = people[person_of[k]];
    const double v = interest[confirmed[k]->id];
    ir.scores.push_back(v);
    ir.labels.push_back(p.wants_to_interact);
    ir.per_person[p.name].push_back(v);
    InterestSeries& line = ir.series[p.name];
    line.points.emplace_back(f.truth.world.stamp, v);
    line.wants_to_interact = line.wants_to_interact || p.wants_to_interact;
    ir.bins[binOf(f.truth.world.stamp)].interest[p.name].push_back(v);
  }
}

// One run. `other` is the rule base compared with the run's own on the same tracks; its
// scores go to `alt`.
InterestRun interestRun(const std::string& path, const robot::sim::Scenario& sc,
                        const robot::sim::ScenarioParams& params, const RunSettings& settings,
                        const core::InterestEstimator& estimator,
                        const core::InterestEstimator& other, InterestRun& alt) {
  InterestRun ir;
  RunHooks hooks = ptuHooks(ptuPolicyFor(sc, settings), sc, settings);
  InterestScratch scratch;
  hooks.after = [&](const FrameContext& f) {
    scoreFrame(f, estimator, true, scratch, ir);
    scoreFrame(f, other, false, scratch, alt);
    return true;
  };
  auto out = simulateRun(path, params, settings, hooks, 1, 4.0);
  if (!out)
    ir.error = out.message();
  else
    ir.frames = out->frames;
  if (out && !settings.dump_dir.empty()) {
    std::string tag = sc.name, where;
    for (const auto& [k, v] : params) {
      tag += "_" + k + v;
      where += " " + k + "=" + v;
    }
    if (auto st = writeInterestPlot(settings.dump_dir + "/" + tag + "_interest.png",
                                    sc.name + where + ": interest of the confirmed tracks",
                                    ir.series, out->sim_seconds);
        !st)
      ir.error = st.message();
  }
  return ir;
}

void addRun(const InterestRun& s, InterestRun& all) {
  all.interested_in_view += s.interested_in_view;
  all.interested_tracked += s.interested_tracked;
  all.ranked_first += s.ranked_first;
  all.ranked_first_in_view += s.ranked_first_in_view;
  all.contested += s.contested;
  all.contested_first += s.contested_first;
  all.scores.insert(all.scores.end(), s.scores.begin(), s.scores.end());
  all.labels.insert(all.labels.end(), s.labels.begin(), s.labels.end());
  all.pipeline_interest = all.pipeline_interest || s.pipeline_interest;
  for (const auto& [k, b] : s.bins) {
    Bin& dst = all.bins[k];
    dst.tracked += b.tracked;
    dst.first += b.first;
    for (const auto& [n, v] : b.interest)
      dst.interest[n].insert(dst.interest[n].end(), v.begin(), v.end());
  }
  for (const auto& [n, v] : s.per_person)
    all.per_person[n].insert(all.per_person[n].end(), v.begin(), v.end());
}

ReportTable summaryTable(const InterestRun& all, double first_pct, double first_view_pct,
                         double area, const std::string& first_error) {
  ReportTable s;
  s.name = "summary";
  s.title = "interested person ranked first among confirmed tracks";
  s.columns = {"measure", "value"};
  s.rows.push_back(
      {Cell::str("frames interested person in view"), Cell::num(all.interested_in_view, 0)});
  s.rows.push_back({Cell::str("frames interested person tracked (confirmed)"),
                    Cell::num(all.interested_tracked, 0)});
  s.rows.push_back({Cell::str("frames with the interested person and >= 1 other person confirmed"),
                    Cell::num(all.contested, 0)});
  s.rows.push_back(
      {Cell::str("ranked first, % of those frames"),
       Cell::num(all.contested ? 100.0 * all.contested_first / all.contested : NAN, 1)});
  s.rows.push_back(
      {Cell::str("ranked first, % of tracked frames (incl. frames with no one else confirmed)"),
       Cell::num(first_pct, 1)});
  s.rows.push_back(
      {Cell::str("ranked first, % of in-view frames (incl. frames with no one else confirmed)"),
       Cell::num(first_view_pct, 1)});
  s.rows.push_back({Cell::str("AUROC interest vs wants-to-interact"), Cell::num(area, 3)});
  s.rows.push_back(
      {Cell::str("samples (frame x track)"), Cell::num(static_cast<double>(all.scores.size()), 0)});
  if (!first_error.empty()) s.notes.push_back("failed runs: " + first_error);
  return s;
}

ReportTable perPersonTable(const InterestRun& all) {
  ReportTable pp;
  pp.name = "per_person";
  pp.title = "interest per person (frames tracked as confirmed)";
  pp.columns = {"person", "frames", "mean", "median"};
  for (const auto& [n, v] : all.per_person)
    pp.rows.push_back({Cell::str(n), Cell::num(static_cast<double>(v.size()), 0),
                       Cell::num(mean(v), 3), Cell::num(median(v), 3)});
  return pp;
}

ReportTable timelineTable(const InterestRun& all, const robot::sim::Scenario& sc) {
  ReportTable tl;
  tl.name = "timeline";
  tl.title =
      "over time (" + formatNumber(kBin, 0) + " s bins): % ranked first, mean interest per person";
  tl.columns = {"t (s)", "first %"};
  std::vector<std::string> names;
  for (const auto& p : sc.people) names.push_back(p.name);
  for (const auto& n : names) tl.columns.push_back(n);
  for (const auto& [k, b] : all.bins) {
    std::vector<Cell> row{
        Cell::str(formatNumber(k * kBin, 0) + "–" + formatNumber((k + 1) * kBin, 0)),
        Cell::num(b.tracked ? 100.0 * b.first / b.tracked : NAN, 0)};
    for (const auto& n : names) {
      auto it = b.interest.find(n);
      row.push_back(Cell::num(it != b.interest.end() ? mean(it->second) : NAN, 2));
    }
    tl.rows.push_back(std::move(row));
  }
  return tl;
}

double contestedPct(const InterestRun& r) {
  return r.contested ? 100.0 * r.contested_first / r.contested : NAN;
}

// The run's own rule base beside the other one, evaluated on the same tracks.
ReportTable comparisonTable(const InterestRun& own, const std::string& own_name,
                            const InterestRun& other, const std::string& other_name) {
  ReportTable t;
  t.name = "rule_bases";
  t.title = "rule bases on the same tracks";
  t.columns = {"measure", own_name, other_name};
  t.rows.push_back({Cell::str("ranked first with >= 2 confirmed, %"),
                    Cell::num(contestedPct(own), 1), Cell::num(contestedPct(other), 1)});
  t.rows.push_back({Cell::str("AUROC interest vs wants-to-interact"),
                    Cell::num(auroc(own.scores, own.labels), 3),
                    Cell::num(auroc(other.scores, other.labels), 3)});
  for (const auto& [n, v] : own.per_person) {
    auto it = other.per_person.find(n);
    t.rows.push_back({Cell::str("mean interest of " + n), Cell::num(mean(v), 3),
                      Cell::num(it != other.per_person.end() ? mean(it->second) : NAN, 3)});
  }
  return t;
}

// A shipped rule base's name (empty: the default), or the file's name.
std::string ruleBaseName(const std::string& interest) {
  if (interest.empty()) return interestRuleBases().front();
  return interest.substr(interest.find_last_of('/') + 1);
}

std::string interestProtocol(bool pipeline_interest) {
  return std::string(
             "PTU as the scenario sets it; confirmed tracks matched one-to-one to people within "
             "0.5 m "
             "(floor, nearest first); interest from ") +
         (pipeline_interest
              ? "the pipeline's InterestReports"
              : "the default interest rule base evaluated by heed-eval on the pipeline's "
                "tracks (the pipeline reports none yet; attention as the tracks carry it)") +
         "; AUROC over (frame, matched confirmed track) samples against wants-to-interact";
}

}  // namespace

ExperimentReport runInterest(const std::string& path, const robot::sim::Scenario& sc,
                             const RunSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  ExperimentReport rep = newReport(sc, "interest — who wants to interact", "");
  const std::string own_name = ruleBaseName(settings.interest);
  const std::string other_name = own_name == "paper" ? "approach" : "paper";
  auto estimator = core::InterestEstimator::fromFile(interestFile(settings.interest));
  auto other = core::InterestEstimator::fromFile(interestFile(other_name));
  if (!estimator || !other) {
    rep.status = "error";
    rep.message = "interest rule base: " + (!estimator ? estimator.message() : other.message());
    return rep;
  }
  const auto runs = plannedRuns(sc, settings);
  std::vector<InterestRun> slots(runs.size()), alt_slots(runs.size());
  std::vector<std::function<void()>> tasks;
  for (size_t i = 0; i < runs.size(); ++i)
    tasks.push_back([&, i] {
      slots[i] = interestRun(path, sc, runs[i], settings, *estimator, *other, alt_slots[i]);
    });
  const auto thrown = runParallel(settings.jobs, tasks);
  InterestRun all, alt;
  std::string first_error;
  for (size_t i = 0; i < slots.size(); ++i) {
    const std::string err = !thrown[i].empty() ? thrown[i] : slots[i].error;
    if (!err.empty()) {
      if (first_error.empty()) first_error = err;
      continue;
    }
    rep.runs++;
    rep.frames += slots[i].frames;
    addRun(slots[i], all);
    addRun(alt_slots[i], alt);
  }
  rep.protocol = interestProtocol(all.pipeline_interest);
  const double first_pct =
      all.interested_tracked ? 100.0 * all.ranked_first / all.interested_tracked : NAN;
  const double first_view_pct =
      all.interested_in_view ? 100.0 * all.ranked_first_in_view / all.interested_in_view : NAN;
  const double area = auroc(all.scores, all.labels);
  rep.tables.push_back(summaryTable(all, first_pct, first_view_pct, area, first_error));
  rep.tables.push_back(perPersonTable(all));
  rep.tables.push_back(timelineTable(all, sc));
  rep.tables.push_back(comparisonTable(all, own_name, alt, other_name));
  // Not in core/README.md §11: our own bar for "the first must get the highest interest".
  rep.goals.push_back(
      specGoal("ranked first with >= 2 confirmed (own target)", contestedPct(all), 95, "%", true));
  rep.goals.push_back(specGoal("AUROC x100 (own target)", 100 * area, 90, "", true));
  if (rep.runs == 0) {
    rep.status = "error";
    rep.message = first_error.empty() ? "no runs" : first_error;
  }
  rep.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace heed::app::eval
