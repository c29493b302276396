#pragma once
// Tables IV and V share one protocol: the robot runs Look For Person until it finds P0 (the
// scenario's first person), then serves them with a person skill (Face Person, Follow
// Person) for the rest of the run, as an operator would start it from the console on
// PersonFound. When the skill fails (the person lost), the run restarts Look For Person and
// then the skill — each such restart is counted, as the paper counts its restarts. Frames are
// scored from PersonFound or from P0 first coming nearer than look_near, whichever is
// earlier; a frame is "tracked" when the served track is confirmed and within 0.5 m of P0.
#include <map>
#include <string>
#include <vector>

#include "app/eval/experiments/eval_common.h"

namespace heed::app::eval {

struct ServeRun {
  std::string subject, run, variant;
  bool found = false;   // Look For Person found someone
  double t_found = -1;  // s, the first PersonFound
  long frames = 0;      // processed frames of the whole run
  long served = 0;      // frames scored (from PersonFound or P0's arrival on)
  long tracked = 0;     // of those, the served track on P0
  long in_view = 0;     // of those, P0 visible in the image
  int restarts = 0;     // the skill failed and was started again
  int collisions = 0;   // collision onsets of the robot (truth)
  bool on_p0_at_end = false;
  double min_distance = -1;       // m, the closest the robot came to P0 while serving
  std::vector<double> distances;  // m, robot–P0 floor distance per served frame
  std::string error;
  double trackedPercent() const { return served ? 100.0 * tracked / served : 0; }
  bool succeeded(bool no_collision) const {
    return error.empty() && found && restarts == 0 && on_p0_at_end &&
           (!no_collision || collisions == 0);
  }
};

// One run of the protocol with `skill` and its arguments (the served track id is added).
ServeRun serveRun(const std::string& path, const robot::sim::ScenarioParams& params,
                  const RunSettings& settings, const std::string& skill,
                  const std::map<std::string, std::string>& skill_arguments, double look_near);

// All planned runs of the scenario, in parallel (settings.jobs); each labelled with the
// value of `variant_param` (empty: no variant).
std::vector<ServeRun> serveRuns(const std::string& path, const robot::sim::Scenario& sc,
                                const RunSettings& settings, const std::string& skill,
                                const std::map<std::string, std::string>& skill_arguments,
                                double look_near, const std::string& variant_param);

// The runs of one variant (all when `variant` is empty), summed up.
struct ServeTally {
  long runs = 0, succeeded = 0, restarts = 0, collisions = 0, failed = 0;
  std::vector<double> tracked, in_view;  // % per run
  std::string first_error;
};
ServeTally tallyRuns(const std::vector<ServeRun>& all, const std::string& variant,
                     bool no_collision);

}  // namespace heed::app::eval
