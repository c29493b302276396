// The budgets of issue 2 / core/README.md §12 from a `heed-bench perception` report.
#include <algorithm>
#include <limits>

#include "app/bench/perception_report.h"
#include "app/common/report_table.h"
#include "app/common/statistics.h"

namespace heed::app::bench {

using app::Goal;

std::vector<NamedRun> otherRuns(const PerceptionReport& r) {
  std::vector<NamedRun> out;
  for (const auto& [n, s] : r.people) out.push_back({std::to_string(n) + " people", &s});
  for (const auto& [n, s] : r.people_nofaces)
    out.push_back({std::to_string(n) + " people, no faces", &s});
  for (const auto& [c, s] : r.cells) out.push_back({"cell " + app::formatNumber(c, 2), &s});
  for (const auto& z : r.zetas) out.push_back({"zeta_R " + app::formatNumber(z.zeta, 1), &z.run});
  for (const auto& [name, s] : r.real) out.push_back({name, &s});
  for (const auto& [name, s] : r.sim) out.push_back({"simulator " + name, &s});
  return out;
}

double extraPersonMs(const PerceptionReport& r, bool cpu) {
  const Samples& one = r.people_nofaces[0].second;
  const Samples& ten = r.people_nofaces[2].second;
  return cpu ? (app::median(ten.cpu_total) - app::median(one.cpu_total)) / 9.0
             : (app::median(ten.non_stereo) - app::median(one.non_stereo)) / 9.0;
}

namespace {
Goal timed(std::string name, double wall, double limit, std::string unit, double cpu) {
  Goal g{std::move(name), wall, limit, std::move(unit)};
  g.measured_cpu = cpu;
  return g;
}

double maxOwnAllocations(const std::vector<const Samples*>& runs) {
  double m = 0;
  for (const Samples* s : runs) m = std::max(m, app::summarize(s->own_allocations).max);
  return m;
}
}  // namespace

std::vector<Goal> perceptionGoals(const PerceptionReport& r) {
  using app::median;
  const Samples& r320 = r.resolution[0].second;
  const Samples& r640 = r.resolution[1].second;
  const double zeta_ratio = median(r.zetas[2].likelihood) / median(r.zetas[0].likelihood);
  const double zeta_ratio_cpu =
      median(r.zetas[2].likelihood_cpu) / median(r.zetas[0].likelihood_cpu);
  // Allocations after warm-up in heed's own code (the goal; OpenCV's SGBM and cascade apart),
  // in the resolution runs and in every other run, where the candidates change per frame.
  std::vector<const Samples*> others;
  for (const auto& o : otherRuns(r)) others.push_back(o.samples);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // CPU columns: thread CPU time of the same runs ("everything but stereo" from the
  // pipeline's per-stage CPU timings, "with stereo" measured around process()).
  return {
      timed("everything but stereo, 320x240, median", median(r320.non_stereo), 2.0, "ms",
            median(r320.cpu.non_stereo)),
      timed("everything but stereo, 640x480, median", median(r640.non_stereo), 5.0, "ms",
            median(r640.cpu.non_stereo)),
      timed("with stereo, 320x240, median", median(r320.total), 15.0, "ms", median(r320.cpu_total)),
      timed("with stereo, 640x480, median", median(r640.total), 40.0, "ms", median(r640.cpu_total)),
      timed("likelihood time zeta_R 0.9 / 0.3", zeta_ratio, 1.2, "x", zeta_ratio_cpu),
      timed("each extra person (1 -> 10, no face detection)", extraPersonMs(r, false), 0.2, "ms",
            extraPersonMs(r, true)),
      timed("allocations per frame in heed's code after warm-up (max)",
            maxOwnAllocations({&r320, &r640}), 0.0, "", nan),
      timed("allocations per frame in heed's code, all other runs (max)", maxOwnAllocations(others),
            0.0, "", nan),
      timed("peak RSS after the 640x480 runs", r.rss_after_640, 200.0, "MiB", nan),
  };
}

}  // namespace heed::app::bench
