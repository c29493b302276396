#include "app/eval/experiments/experiments.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace heed::app::eval {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

ExperimentReport skipped(const robot::sim::Scenario& sc, const std::string& title) {
  ExperimentReport r;
  r.scenario = sc.name;
  r.experiment = sc.experiment;
  r.title = title;
  r.status = "skipped";
  r.message = "needs skills (robot server issue): Face Person / Follow Person are not available yet";
  return r;
}

// Which person the PTU fixates: the scenario's first person present (tables I/II have one).
const robot::sim::PersonTruth* fixationTarget(const robot::sim::WorldTruth& w) {
  for (const auto& p : w.people)
    if (p.present) return &p;
  return nullptr;
}
}  // namespace

std::string ptuPolicyFor(const robot::sim::Scenario& sc, const RunSettings& settings) {
  const std::string& e = sc.experiment;
  if (e == "table3" || sc.name == "look-for-person") return "sweep";
  if (e == "table1" || e == "table2" || sc.name == "candidates-at-distance" || sc.name == "faces-at-distance")
    return settings.ptu.empty() ? "scenario" : settings.ptu;
  return "scenario";
}

std::string ptuPolicyText(const std::string& policy) {
  if (policy == "fixate")
    return "PTU fixates the true person (pan at their direction, tilt so the head top is in the image)";
  if (policy == "sweep") return "PTU sweeps back and forth";
  return "camera still, PTU as the scenario sets it (the person stays in its field of view)";
}

RunHooks ptuHooks(const std::string& policy, const robot::sim::Scenario& sc, const RunSettings& settings) {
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
    h.before = [a, tilt, speed, dir, started](robot::sim::SimWorld& w, const robot::sim::WorldTruth& t) {
      if (!*started) {
        robot::PtuSpeed s;
        s.pan = speed;
        (void)w.setPtuSpeed(s);
        *started = true;
      }
      if (*dir > 0 && t.ptu.pan >= a - 0.5 * kDeg) *dir = -1;
      else if (*dir < 0 && t.ptu.pan <= -a + 0.5 * kDeg) *dir = 1;
      (void)w.setPtuTarget(core::PtuAngles{*dir * a, tilt});
    };
  }
  return h;
}

ExperimentReport runExperiment(const std::string& path, const robot::sim::Scenario& sc,
                               const RunSettings& settings) {
  const std::string& e = sc.experiment;
  const std::string& n = sc.name;
  if (e == "table1" || n == "candidates-at-distance") return runCandidatesAtDistance(path, sc, settings);
  if (e == "table2" || n == "faces-at-distance") return runFacesAtDistance(path, sc, settings);
  if (e == "table3" || n == "look-for-person") return runLookForPerson(path, sc, settings);
  if (e == "table4" || n == "face-person") return skipped(sc, "Table IV — Face Person");
  if (e == "table5" || n == "follow-person") return skipped(sc, "Table V — Follow Person");
  if (e == "interest" || n == "interest") return runInterest(path, sc, settings);
  if (e == "mot" || e == "crowd" || n == "crowd") return runCrowd(path, sc, settings);
  ExperimentReport r;
  r.scenario = n;
  r.experiment = e;
  r.title = "unknown experiment";
  r.status = "error";
  r.message = "scenario '" + n + "' declares experiment '" + e +
              "', which heed-eval run does not score (known: table1 table2 table3 table4 table5 "
              "interest mot)";
  return r;
}

}  // namespace heed::app::eval
