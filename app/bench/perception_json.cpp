// `heed-bench perception --json`: the report as one JSON object.
#include <opencv2/core/utility.hpp>

#include "app/bench/perception_report.h"
#include "app/common/host_info.h"
#include "app/common/statistics.h"

namespace heed::app::bench {

using app::Json;

namespace {

Json statsJson(const std::vector<double>& v) {
  const app::SampleStats s = app::summarize(v);
  return {{"count", s.count}, {"median", s.median}, {"p95", s.p95},      {"mean", s.mean},
          {"min", s.min},     {"max", s.max},       {"stddev", s.stddev}};
}

Json stagesJson(const StageAllocations& a) {
  return {{"stereo", a.stereo},
          {"projection", a.projection},
          {"likelihood_candidates", a.detect},
          {"candidate_description", a.describe},
          {"faces", a.faces},
          {"tracking", a.tracking},
          {"attention", a.attention},
          {"interest", a.interest}};
}

template <typename Key>
Json runsJson(const std::vector<std::pair<Key, Samples>>& runs, const char* key) {
  Json a = Json::array();
  for (const auto& [k, s] : runs) {
    Json o = samplesJson(s);
    o[key] = k;
    a.push_back(std::move(o));
  }
  return a;
}

Json allocationsJson(const PerceptionReport& r) {
  Json by_stage = {{"frames", r.stage_allocs.frames},
                   {"note",
                    "stages called one by one; the cascade runs on every head-sized "
                    "candidate in every frame"},
                   {"all", stagesJson(r.stage_allocs.all)},
                   {"inside_opencv", stagesJson(r.stage_allocs.opencv)}};
  Json others = Json::array();
  for (const auto& o : otherRuns(r)) {
    const auto own = app::summarize(o.samples->own_allocations);
    others.push_back({{"name", o.name},
                      {"heed_max", own.max},
                      {"heed_mean", own.mean},
                      {"inside_opencv_mean", app::mean(o.samples->opencv_allocations)}});
  }
  return {{"by_stage", std::move(by_stage)}, {"others", std::move(others)}};
}

Json zetasJson(const PerceptionReport& r) {
  Json a = Json::array();
  for (const auto& z : r.zetas) {
    Json o = samplesJson(z.run);
    o["zeta_r_m"] = z.zeta;
    o["window_cells"] = z.window;
    o["likelihood_only_ms"] = statsJson(z.likelihood);
    o["likelihood_only_cpu_ms"] = statsJson(z.likelihood_cpu);
    a.push_back(std::move(o));
  }
  return a;
}

Json simulatorJson(const PerceptionReport& r) {
  Json runs = Json::array();
  for (std::size_t i = 0; i < r.sim.size(); ++i) {
    Json o = samplesJson(r.sim[i].second);
    o["name"] = r.sim[i].first;
    o["render_ms_mean"] = r.sim_render_ms[i];
    runs.push_back(std::move(o));
  }
  return {{"scenario", r.options.scenario_path}, {"runs", std::move(runs)}, {"note", r.sim_note}};
}

}  // namespace

Json perceptionJson(const PerceptionReport& r, const std::vector<app::Goal>& goals) {
  Json j = {{"command", "heed-bench perception"},    {"threads", 1},
            {"opencv_threads", cv::getNumThreads()}, {"frames_per_run", r.options.frames},
            {"warmup_frames", kWarmupFrames},        {"face_photo", r.face_photo},
            {"load_average_at_start", r.load_start}, {"online_cpus", app::onlineCpus()}};
  Json resolution = Json::object();
  for (const auto& [name, s] : r.resolution) resolution[name] = samplesJson(s);
  j["stereo_3_people"] = std::move(resolution);
  const Json allocations = allocationsJson(r);
  j["allocations_by_stage_320x240"] = allocations["by_stage"];
  j["allocations_other_runs"] = allocations["others"];
  j["people_rgbd_320x240"] = runsJson(r.people, "people");
  j["people_rgbd_320x240_without_faces"] = runsJson(r.people_nofaces, "people");
  j["extra_person_ms"] = extraPersonMs(r, false);
  j["extra_person_cpu_ms"] = extraPersonMs(r, true);
  j["cell_size_rgbd_320x240"] = runsJson(r.cells, "cell_m");
  j["region_size_rgbd_320x240"] = zetasJson(r);
  j["real_frames"] = runsJson(r.real, "name");
  j["real_frames_missing"] = r.real_notes;
  j["simulator"] = simulatorJson(r);
  j["papers"] = {
      {"stereo_ms_320x240", 120.0}, {"detection_tracking_ms_320x240", 100.0}, {"rate_hz", 4.0}};
  j["goals"] = app::toJson(goals);
  j["peak_rss_mb"] = r.rss;
  j["peak_rss_after_640x480_mb"] = r.rss_after_640;
  j["wall_time_s"] = r.wall.elapsedMs() / 1000.0;
  j["load_average_at_end"] = app::loadAverage();
  return j;
}

}  // namespace heed::app::bench
