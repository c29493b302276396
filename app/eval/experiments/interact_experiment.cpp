// The multi-agent paper's application (its Fig. 7) through the real Interact skill: Look For
// Person → Face Person when someone is nearer 0.8 m → Follow Person when they step beyond
// 1 m → Face Person at 0.8 m → Look For Person once they are lost for more than 2 s. Scored
// from the event stream alone, as a console sees it.
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "app/eval/experiments/experiments.h"
#include "app/eval/experiments/skill_runs.h"

namespace heed::app::eval {

namespace {

// The scenario's script under Fig. 7's rules: found at 0.7 m (Look → Face); steps back to
// 2 m (→ Follow, which brings the robot to 0.8 m → Face); walks off to the door (beyond 1 m
// → Follow); gone from the room for 2 s (→ Look).
const std::vector<std::string> kExpected = {"Look", "Face", "Follow", "Face", "Follow", "Look"};

struct InteractRun {
  std::string subject, run;
  std::vector<std::string> phases;  // entered, in order
  std::vector<double> stamps;       // s, when
  std::vector<double> distances;    // m, P0's true distance then (−1: not in the room)
  long frames = 0;
  std::string error;
  bool inOrder() const { return error.empty() && phases == kExpected; }
};

// "Look -> Face: person 3 found" → "Face".
std::string enteredPhase(const std::string& text) {
  const auto arrow = text.find("-> ");
  if (arrow == std::string::npos) return {};
  const auto end = text.find(':', arrow);
  return text.substr(arrow + 3, end == std::string::npos ? std::string::npos : end - arrow - 3);
}

InteractRun interactRun(const std::string& path, const robot::sim::ScenarioParams& params,
                        const RunSettings& settings) {
  InteractRun r;
  r.subject = paramText(params, "subject");
  r.run = paramText(params, "run");
  double p0_distance = -1;
  SkillScript script;
  script.skill = "Interact";
  script.after = [&](const FrameContext& f) {
    p0_distance = -1;
    for (const auto& p : f.truth.world.people)
      if (p.name == "P0" && p.present) p0_distance = p.distance;
    return true;
  };
  script.on_event = [&](const net::EventMessage& e) {
    if (e.type == "InteractPhase") {
      r.phases.push_back(enteredPhase(e.text));
      r.stamps.push_back(e.stamp);
      r.distances.push_back(p0_distance);
    }
    return std::vector<net::CommandBody>{};
  };
  script.quick_seconds = 40.0;
  auto out = skillRun(path, params, settings, script);
  if (!out)
    r.error = out.message();
  else
    r.frames = out->frames;
  return r;
}

std::string sequenceText(const InteractRun& r) {
  std::string s;
  for (size_t i = 0; i < r.phases.size(); ++i)
    s += (i ? " → " : "") + r.phases[i] + " " + formatNumber(r.stamps[i], 1) + " s" +
         (r.distances[i] < 0 ? " (gone)" : " (" + formatNumber(r.distances[i], 2) + " m)");
  return s.empty() ? "(no phase)" : s;
}

}  // namespace

ExperimentReport runInteract(const std::string& path, const robot::sim::Scenario& sc,
                             const RunSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  ExperimentReport rep =
      newReport(sc, "Fig. 7 — the Interact application",
                "the robot runs the Interact skill (robot/skills, as heed-robot does) from t = 0; "
                "P0 comes up to it, steps "
                "back to 2 m, waits, then leaves the room; the phases are read from the "
                "InteractPhase events alone; a run "
                "is in order when it enters exactly Look → Face → Follow → Face → Follow (P0 walks "
                "off) → Look (P0 gone "
                "for 2 s); each phase with P0's true distance when it was entered");
  auto [slots, thrown] =
      runPlanned<InteractRun>(sc, settings, [&](const robot::sim::ScenarioParams& p, std::size_t) {
        return interactRun(path, p, settings);
      });
  ReportTable t;
  t.name = "runs";
  t.title = "phases entered, with their times";
  t.columns = {"subject", "run", "in order", "phases"};
  long in_order = 0;
  std::string first_error;
  for (size_t i = 0; i < slots.size(); ++i) {
    auto& r = slots[i];
    if (!thrown[i].empty()) r.error = thrown[i];
    if (!r.error.empty()) {
      if (first_error.empty()) first_error = r.error;
      continue;
    }
    ++rep.runs;
    rep.frames += r.frames;
    in_order += r.inOrder();
    t.rows.push_back({Cell::str(r.subject), Cell::str(r.run), Cell::str(r.inOrder() ? "yes" : "NO"),
                      Cell::str(sequenceText(r))});
  }
  if (!first_error.empty()) t.notes.push_back("failed run(s): " + first_error);
  rep.tables.push_back(t);
  if (rep.runs > 0) {
    rep.goals.push_back(specGoal("runs with every transition in order", 100.0 * in_order / rep.runs,
                                 100, "%", true));
  } else {
    rep.status = "error";
    rep.message = first_error.empty() ? "no runs" : first_error;
  }
  rep.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace heed::app::eval
