#include "app/eval/experiments/experiments.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

namespace heed::app::eval {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// Which person the PTU fixates: the scenario's first person present (tables I/II have one).
const robot::sim::PersonTruth* fixationTarget(const robot::sim::WorldTruth& w) {
  for (const auto& p : w.people)
    if (p.present) return &p;
  return nullptr;
}
}  // namespace

const std::vector<KnownExperiment>& knownExperiments() {
  static const std::vector<KnownExperiment> known = {
      {{"table1"}, "candidates-at-distance", runCandidatesAtDistance, PtuDefault::ScenarioOrChosen},
      {{"table2"}, "faces-at-distance", runFacesAtDistance, PtuDefault::ScenarioOrChosen},
      {{"table3"}, "look-for-person", runLookForPerson, PtuDefault::Sweep},
      {{"table4"}, "face-person", runFacePerson},
      {{"table5"}, "follow-person", runFollowPerson},
      {{"interact"}, "interact", runInteract},
      {{"interest"}, "interest", runInterest},
      {{"mot", "crowd"}, "crowd", runCrowd},
  };
  return known;
}

const KnownExperiment* experimentFor(const robot::sim::Scenario& sc) {
  for (const auto& k : knownExperiments()) {
    if (std::find(k.names.begin(), k.names.end(), sc.experiment) != k.names.end() ||
        sc.name == k.scenario)
      return &k;
  }
  return nullptr;
}

std::string ptuPolicyFor(const robot::sim::Scenario& sc, const RunSettings& settings) {
  const KnownExperiment* k = experimentFor(sc);
  const PtuDefault ptu = k ? k->ptu : PtuDefault::Scenario;
  if (ptu == PtuDefault::Sweep) return "sweep";
  if (ptu == PtuDefault::ScenarioOrChosen && !settings.ptu.empty()) return settings.ptu;
  return "scenario";
}

std::string ptuPolicyText(const std::string& policy) {
  if (policy == "fixate")
    return "PTU fixates the true person (pan at their direction, tilt so the head top is in the "
           "image)";
  if (policy == "sweep") return "PTU sweeps back and forth";
  return "camera still, PTU as the scenario sets it (the person stays in its field of view)";
}

RunHooks ptuHooks(const std::string& policy, const robot::sim::Scenario& sc,
                  const RunSettings& settings) {
  RunHooks h;
  if (policy == "fixate") {
    h.before = [sc](robot::sim::SimWorld& w, const robot::sim::WorldTruth& t) {
      if (const auto* p = fixationTarget(t)) (void)w.setPtuTarget(fixateAngles(sc, *p));
    };
  } else if (policy == "sweep") {
    auto dir = std::make_shared<int>(1);
    auto started = std::make_shared<bool>(false);
    const double a = settings.sweep_amplitude_deg * kDeg, tilt = settings.sweep_tilt_deg * kDeg;
    const double speed = settings.sweep_speed_deg_s * kDeg;
    h.before = [a, tilt, speed, dir, started](robot::sim::SimWorld& w,
                                              const robot::sim::WorldTruth& t) {
      if (!*started) {
        robot::PtuSpeed s;
        s.pan = speed;
        (void)w.setPtuSpeed(s);
        *started = true;
      }
      if (*dir > 0 && t.ptu.pan >= a - 0.5 * kDeg)
        *dir = -1;
      else if (*dir < 0 && t.ptu.pan <= -a + 0.5 * kDeg)
        *dir = 1;
      (void)w.setPtuTarget(core::PtuAngles{*dir * a, tilt});
    };
  }
  return h;
}

ExperimentReport runExperiment(const std::string& path, const robot::sim::Scenario& sc,
                               const RunSettings& settings) {
  if (const KnownExperiment* k = experimentFor(sc)) return k->run(path, sc, settings);
  std::string known;
  for (const auto& k : knownExperiments()) known += " " + k.names.front();
  ExperimentReport r;
  r.scenario = sc.name;
  r.experiment = sc.experiment;
  r.title = "unknown experiment";
  r.status = "error";
  r.message = "scenario '" + sc.name + "' declares experiment '" + sc.experiment +
              "', which heed-eval run does not score (known:" + known + ")";
  return r;
}

}  // namespace heed::app::eval
