#pragma once
// The experiments `heed-eval run` knows (multi-agent paper §6, core/README.md §11), one function
// per table, each running all the runs of one scenario and returning its report. Threading: each
// function may start settings.jobs threads of its own; call one at a time.
#include <string>
#include <vector>

#include "app/eval/experiments/eval_common.h"

namespace heed::app::eval {

// Table I: % of frames with a person candidate within 0.5 m of the person, by distance.
ExperimentReport runCandidatesAtDistance(const std::string& path, const robot::sim::Scenario& sc,
                                         const RunSettings& settings);
// Table II: % of frames with a face verified on the person's candidate, by distance.
ExperimentReport runFacesAtDistance(const std::string& path, const robot::sim::Scenario& sc,
                                    const RunSettings& settings);
// Table III: Look For Person — time from < 2 m to a confirmed track, PTU sweeping.
ExperimentReport runLookForPerson(const std::string& path, const robot::sim::Scenario& sc,
                                  const RunSettings& settings);
// Table IV: Face Person — frames P0 stays tracked while walking past two others.
ExperimentReport runFacePerson(const std::string& path, const robot::sim::Scenario& sc,
                               const RunSettings& settings);
// Table V: Follow Person — frames tracked, restarts and collisions over an 8 m path.
ExperimentReport runFollowPerson(const std::string& path, const robot::sim::Scenario& sc,
                                 const RunSettings& settings);
// Fig. 7: the Interact application's phases, in order, from the event stream.
ExperimentReport runInteract(const std::string& path, const robot::sim::Scenario& sc,
                             const RunSettings& settings);
// Interest: rank of the interested person over time, AUROC of interest vs the label.
ExperimentReport runInterest(const std::string& path, const robot::sim::Scenario& sc,
                             const RunSettings& settings);
// Crowd: CLEAR-MOT and identity metrics on the floor with a 0.5 m gate.
ExperimentReport runCrowd(const std::string& path, const robot::sim::Scenario& sc,
                          const RunSettings& settings);

using ExperimentFn = ExperimentReport (*)(const std::string& path, const robot::sim::Scenario& sc,
                                          const RunSettings& settings);

// How an experiment points the PTU unless told otherwise.
enum class PtuDefault { Scenario, ScenarioOrChosen, Sweep };

// An experiment heed-eval run scores: the names a scenario may declare for it
// (Scenario::experiment), the shipped scenario that runs it, and the function.
struct KnownExperiment {
  std::vector<std::string> names;  // the first is the one reports carry
  std::string scenario;
  ExperimentFn run;
  PtuDefault ptu = PtuDefault::Scenario;
};

// Every experiment, in the papers' order.
const std::vector<KnownExperiment>& knownExperiments();

// The experiment a scenario declares (by Scenario::experiment, else by the scenario's name);
// null if none.
const KnownExperiment* experimentFor(const robot::sim::Scenario& sc);

// Runs the scenario's experiment; an unknown experiment is an "error" report.
ExperimentReport runExperiment(const std::string& path, const robot::sim::Scenario& sc,
                               const RunSettings& settings);

// The PTU policy each experiment uses, shared with `heed-eval calibrate` so that it fits on
// the frames `run` scores: "fixate" (tables I/II: on the true person), "sweep" (table III:
// Inspect-Around-like pan back and forth), "scenario" (as the scenario file sets it).
// Tables I/II default to "scenario" (a still camera, as the paper's); settings.ptu overrides.
std::string ptuPolicyFor(const robot::sim::Scenario& sc, const RunSettings& settings);
// The policy in words, for the protocol line.
std::string ptuPolicyText(const std::string& policy);
// Hooks that drive the PTU by that policy (before() only). Make one per run: they keep state.
RunHooks ptuHooks(const std::string& policy, const robot::sim::Scenario& sc,
                  const RunSettings& settings);

}  // namespace heed::app::eval
