// heed-bench perception: per-stage cost of the perception pipeline (SPEC §12, issue 2) on one
// core, at 320x240 and 640x480, against the number of people, the cell size and the region
// size; allocations per frame after warm-up; peak resident memory; optionally the real
// frames of the shared data folder. Prints a table beside the papers' figures (or --json).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/bench/bench_support.h"
#include "app/bench/perception_runs.h"
#include "app/bench/synthetic_scene.h"
#include "app/common/command_registry.h"
#include "core/maps/likelihood_map.h"
#include "core/pipeline/perception_pipeline.h"

namespace heed::bench {
namespace {

namespace fs = std::filesystem;
using core::PerceptionOptions;
using core::PerceptionPipeline;
using core::PerceptionResult;
using core::SensorFrame;

const char* kUsage =
    "usage: heed-bench perception [--frames N] [--quick] [--data DIR] [--json]\n"
    "                             [--save-frames DIR]\n"
    "  Times every stage of the perception pipeline on one core (cv::setNumThreads(1)):\n"
    "  median and p95 over N frames (default 200) after a warm-up, at 320x240 and 640x480,\n"
    "  against people in view (1, 3, 10), cell size (0.01, 0.03, 0.05 m) and region size\n"
    "  zeta_R (0.3, 0.6, 0.9 m); allocations per frame after warm-up; peak RSS.\n"
    "  Frames are synthesised (ray-cast textured people, floor and walls); --data DIR (the\n"
    "  shared data folder) also times rgbd/five_people and stereo/motorcycle.\n"
    "  --scenario FILE: simulator scenario also timed at 320x240 and 640x480 (default\n"
    "  resources/scenarios/crowd.scn; 'none' skips it).\n"
    "  --quick: 40 frames per run (fewer than the 200 the budgets are stated for).\n"
    "  --save-frames DIR: write the first synthetic frame of each scene as PNG and exit.\n";

constexpr int kWarmup = kWarmupFrames;

std::string med(const std::vector<double>& v) { return formatNumber(computeStats(v).median, 3); }
std::string p95(const std::vector<double>& v) { return formatNumber(computeStats(v).p95, 3); }
double medianOf(const std::vector<double>& v) { return computeStats(v).median; }

// ---- the command ---------------------------------------------------------------------------

int runPerception(const std::vector<std::string>& args) {
  ArgParser parser({"--json", "--quick", "--help", "-h"}, {"--frames", "--data", "--save-frames", "--scenario"});
  if (!parser.parse(args)) {
    std::cerr << "heed-bench perception: " << parser.error() << "\n" << kUsage;
    return 2;
  }
  if (parser.has("--help") || parser.has("-h")) {
    std::cout << kUsage;
    return 0;
  }
  int frames = 0;
  if (!parser.intValue("--frames", parser.has("--quick") ? 40 : 200, frames) || frames < 1) {
    std::cerr << "heed-bench perception: "
              << (parser.error().empty() ? "--frames must be at least 1" : parser.error()) << "\n";
    return 2;
  }
  const bool json = parser.has("--json");
  const std::string data_dir = parser.value("--data");
  if (!data_dir.empty() && !fs::is_directory(data_dir)) {
    std::cerr << "heed-bench perception: --data " << data_dir << " is not a folder\n";
    return 2;
  }
  cv::setNumThreads(1);  // one core, as the budgets are stated
  const std::string face = SyntheticScene::findFacePhoto();
  auto scene = [&](int w, int h, int people, bool stereo) {
    SyntheticSceneOptions o;
    o.width = w;
    o.height = h;
    o.people = people;
    o.stereo = stereo;
    o.face_image_path = face;
    o.frames = std::min(o.frames, frames + kWarmup);  // tiny runs render fewer frames
    return SyntheticScene::make(o);
  };

  if (parser.has("--save-frames")) {
    const fs::path out = parser.value("--save-frames");
    fs::create_directories(out);
    for (auto [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
      const SyntheticScene s = scene(w, h, 3, true);
      const SensorFrame f = s.frame(0);
      const std::string tag = std::to_string(w) + "x" + std::to_string(h);
      cv::imwrite((out / ("synthetic_" + tag + "_left.png")).string(), f.left);
      cv::imwrite((out / ("synthetic_" + tag + "_right.png")).string(), f.right);
    }
    std::cout << "wrote synthetic frames to " << out.string() << "\n";
    return 0;
  }

  Stopwatch wall;
  JsonValue report = JsonValue::object();
  report.set("command", "heed-bench perception");
  report.set("threads", 1);
  report.set("opencv_threads", cv::getNumThreads());
  report.set("frames_per_run", frames);
  report.set("warmup_frames", kWarmup);
  report.set("face_photo", face);
  report.set("load_average_at_start", loadAverage());
  report.set("online_cpus", onlineCpus());
  const double load_start = loadAverage();
  auto fail = [](const std::string& what, const std::string& msg) {
    std::cerr << "heed-bench perception: " << what << ": " << msg << "\n";
    return 1;
  };

  // 1. Resolutions, stereo, 3 people, default options.
  RunSpec base{"stereo 3 people", 3, 0.03, 0.6, true};
  std::vector<std::pair<std::string, Samples>> resolution;
  for (auto [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
    const SyntheticScene s = scene(w, h, 3, true);
    auto r = runSynthetic(base, s, frames);
    if (!r) return fail("stereo run", r.message());
    resolution.emplace_back(std::to_string(w) + "x" + std::to_string(h), std::move(*r));
  }
  const double rss_after_640 = peakRssMb();
  // Stages one by one (allocations per stage; the times come from the pipeline runs).
  StageCosts stage_allocs;
  {
    const SyntheticScene s = scene(320, 240, 3, true);
    auto a = costsByStage(optionsFor(base), s, std::min(frames, 100));
    if (!a) return fail("stages one by one", a.message());
    stage_allocs = std::move(*a);
  }

  // 2. People in view (RGB-D frames: stereo excluded), 320x240.
  // Each count runs with face verification (its cost grows per candidate) and without (the
  // per-person goal excludes face detection).
  std::vector<std::pair<int, Samples>> people, people_nofaces;
  for (int n : {1, 3, 10}) {
    const SyntheticScene s = scene(320, 240, n, false);
    auto r = runSynthetic(RunSpec{"people", n, 0.03, 0.6, true}, s, frames);
    if (!r) return fail("people run", r.message());
    people.emplace_back(n, std::move(*r));
    r = runSynthetic(RunSpec{"people", n, 0.03, 0.6, false}, s, frames);
    if (!r) return fail("people run", r.message());
    people_nofaces.emplace_back(n, std::move(*r));
  }
  // 3. Cell size and 4. region size, RGB-D 320x240, 3 people, without face verification
  // (it does not depend on either).
  const SyntheticScene rgbd3 = scene(320, 240, 3, false);
  std::vector<std::pair<double, Samples>> cells;
  for (double c : {0.01, 0.03, 0.05}) {
    auto r = runSynthetic(RunSpec{"cell", 3, c, 0.6, false}, rgbd3, frames);
    if (!r) return fail("cell-size run", r.message());
    cells.emplace_back(c, std::move(*r));
  }
  struct ZetaResult {
    double zeta;
    int window;
    std::vector<double> likelihood, likelihood_cpu;
    Samples run;
  };
  std::vector<ZetaResult> zetas;
  core::PlanViewMaps maps;
  {
    auto p = PerceptionPipeline::create(optionsFor(base));
    if (!p) return fail("pipeline", p.message());
    PerceptionResult out;
    if (auto st = p->process(rgbd3.frame(0), out); !st) return fail("frame", st.message());
    maps = out.maps;
  }
  for (double z : {0.3, 0.6, 0.9}) {
    core::LikelihoodOptions lo;
    lo.zeta_r = z;
    auto lm = core::LikelihoodMap::create(lo);
    if (!lm) return fail("likelihood map", lm.message());
    ZetaResult zr{z, lm->windowCells(maps.grid.cell), {}, {}, {}};
    for (int i = 0; i < kWarmup; ++i) lm->compute(maps);
    for (int i = 0; i < std::max(frames, 200); ++i) {
      Stopwatch w;
      CpuStopwatch c;
      lm->compute(maps);
      zr.likelihood_cpu.push_back(c.elapsedMs());
      zr.likelihood.push_back(w.elapsedMs());
    }
    auto r = runSynthetic(RunSpec{"zeta", 3, 0.03, z, false}, rgbd3, frames);
    if (!r) return fail("region-size run", r.message());
    zr.run = std::move(*r);
    zetas.push_back(std::move(zr));
  }

  // 5. Real frames.
  std::vector<std::pair<std::string, Samples>> real;
  std::vector<std::string> real_notes;
  if (!data_dir.empty()) {
    std::string why;
    if (auto f = loadFivePeople(data_dir, why)) {
      auto r = runPipeline(optionsFor(base), frames, [&](int i) {
        SensorFrame g = *f;
        g.stamp = i * 0.1;
        return g;
      });
      if (!r) return fail("rgbd/five_people", r.message());
      real.emplace_back("rgbd/five_people 640x480", std::move(*r));
    } else {
      real_notes.push_back("rgbd/five_people " + why);
    }
    int ndisp = 64;
    if (auto f = loadMotorcycle(data_dir, ndisp, why)) {
      PerceptionOptions o = optionsFor(base);
      o.stereo.num_disparities = ndisp;
      auto r = runPipeline(o, frames, [&](int i) {
        SensorFrame g = *f;
        g.stamp = i * 0.1;
        return g;
      });
      if (!r) return fail("stereo/motorcycle", r.message());
      real.emplace_back("stereo/motorcycle 741x500", std::move(*r));
    } else {
      real_notes.push_back("stereo/motorcycle " + why);
    }
  }
  // 6. Simulator frames.
  std::string scenario_path = parser.value("--scenario", std::string(HEED_RESOURCES_DIR) +
                                                             "/scenarios/crowd.scn");
  std::vector<std::pair<std::string, Samples>> sim;
  std::vector<double> sim_render_ms;
  std::string sim_note;
  if (scenario_path != "none") {
    if (!fs::exists(scenario_path)) {
      sim_note = "scenario " + scenario_path + " not found";
    } else {
      // 640x480 rendering costs ~4x the pipeline's non-stereo work: fewer frames there.
      for (auto [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
        double render_ms = 0;
        auto r = runSimulator(scenario_path, w, h, w > 320 ? std::min(frames, 60) : frames,
                              render_ms);
        if (!r) return fail("simulator run", r.message());
        sim.emplace_back(std::to_string(w) + "x" + std::to_string(h), std::move(*r));
        sim_render_ms.push_back(render_ms);
      }
    }
  }
  const double rss = peakRssMb();

  // Goals (issue 2, SPEC §12).
  const Samples& r320 = resolution[0].second;
  const Samples& r640 = resolution[1].second;
  const double per_person = (medianOf(people_nofaces[2].second.non_stereo) -
                             medianOf(people_nofaces[0].second.non_stereo)) / 9.0;
  const double per_person_cpu = (medianOf(people_nofaces[2].second.cpu_total) -
                                 medianOf(people_nofaces[0].second.cpu_total)) / 9.0;
  const double zeta_ratio = medianOf(zetas[2].likelihood) / medianOf(zetas[0].likelihood);
  const double zeta_ratio_cpu =
      medianOf(zetas[2].likelihood_cpu) / medianOf(zetas[0].likelihood_cpu);
  // Allocations after warm-up: heed's own (the goal) and inside OpenCV's SGBM / cascade.
  double max_own = 0;
  for (const auto* s : {&r320, &r640}) max_own = std::max(max_own, computeStats(s->own_allocations).max);
  // The same over every other pipeline run (people, cell and region sizes, real frames,
  // simulator), where the number of candidates changes from frame to frame.
  struct OtherRun {
    std::string name;
    const Samples* s;
  };
  std::vector<OtherRun> others;
  for (const auto& [n, s] : people) others.push_back({std::to_string(n) + " people", &s});
  for (const auto& [n, s] : people_nofaces)
    others.push_back({std::to_string(n) + " people, no faces", &s});
  for (const auto& [c, s] : cells) others.push_back({"cell " + formatNumber(c, 2), &s});
  for (const auto& z : zetas) others.push_back({"zeta_R " + formatNumber(z.zeta, 1), &z.run});
  for (const auto& [name, s] : real) others.push_back({name, &s});
  for (const auto& [name, s] : sim) others.push_back({"simulator " + name, &s});
  double max_own_others = 0;
  std::vector<std::string> allocating_runs;
  for (const auto& o : others) {
    const double m = computeStats(o.s->own_allocations).max;
    max_own_others = std::max(max_own_others, m);
    if (m > 0) allocating_runs.push_back(o.name + " (" + formatNumber(m, 0) + " in " +
                                         formatNumber(std::count_if(o.s->own_allocations.begin(),
                                                                    o.s->own_allocations.end(),
                                                                    [](double v) { return v > 0; }), 0) +
                                         " of " + std::to_string(o.s->frames) + " frames)");
  }
  auto goal = [](std::string name, double wall, double limit, std::string unit, double cpu) {
    Goal g{std::move(name), wall, limit, std::move(unit)};
    g.measured_cpu = cpu;
    return g;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // CPU columns: thread CPU time of the same pipeline runs ("everything but stereo" from
  // the pipeline's per-stage CPU timings, "with stereo" measured around process()).
  std::vector<Goal> goals = {
      goal("everything but stereo, 320x240, median", medianOf(r320.non_stereo), 2.0, "ms",
           medianOf(r320.cpu.non_stereo)),
      goal("everything but stereo, 640x480, median", medianOf(r640.non_stereo), 5.0, "ms",
           medianOf(r640.cpu.non_stereo)),
      goal("with stereo, 320x240, median", medianOf(r320.total), 15.0, "ms",
           medianOf(r320.cpu_total)),
      goal("with stereo, 640x480, median", medianOf(r640.total), 40.0, "ms",
           medianOf(r640.cpu_total)),
      goal("likelihood time zeta_R 0.9 / 0.3", zeta_ratio, 1.2, "x", zeta_ratio_cpu),
      goal("each extra person (1 -> 10, no face detection)", per_person, 0.2, "ms",
           per_person_cpu),
      goal("allocations per frame in heed's code after warm-up (max)", max_own, 0.0, "", nan),
      goal("allocations per frame in heed's code, all other runs (max)", max_own_others, 0.0, "", nan),
      goal("peak RSS after the 640x480 runs", rss_after_640, 200.0, "MiB", nan),
  };

  if (json) {
    JsonValue res = JsonValue::object();
    for (const auto& [name, s] : resolution) res.set(name, samplesJson(s));
    report.set("stereo_3_people", res);
    auto stagesJson = [](const StageAllocations& a) {
      return JsonValue::object()
          .set("stereo", a.stereo)
          .set("projection", a.projection)
          .set("likelihood_candidates", a.detect)
          .set("candidate_description", a.describe)
          .set("faces", a.faces)
          .set("tracking", a.tracking)
          .set("attention", a.attention)
          .set("interest", a.interest);
    };
    report.set("allocations_by_stage_320x240",
               JsonValue::object()
                   .set("frames", stage_allocs.frames)
                   .set("note", "stages called one by one; the cascade runs on every head-sized "
                                "candidate in every frame")
                   .set("all", stagesJson(stage_allocs.all))
                   .set("inside_opencv", stagesJson(stage_allocs.opencv)));
    JsonValue runs_alloc = JsonValue::array();
    for (const auto& o : others)
      runs_alloc.push(JsonValue::object()
                          .set("name", o.name)
                          .set("heed_max", computeStats(o.s->own_allocations).max)
                          .set("heed_mean", computeStats(o.s->own_allocations).mean)
                          .set("inside_opencv_mean", computeStats(o.s->opencv_allocations).mean));
    report.set("allocations_other_runs", runs_alloc);
    JsonValue pj = JsonValue::array();
    for (const auto& [n, s] : people) pj.push(samplesJson(s).set("people", n));
    report.set("people_rgbd_320x240", pj);
    JsonValue pn = JsonValue::array();
    for (const auto& [n, s] : people_nofaces) pn.push(samplesJson(s).set("people", n));
    report.set("people_rgbd_320x240_without_faces", pn);
    report.set("extra_person_ms", per_person);
    report.set("extra_person_cpu_ms", per_person_cpu);
    JsonValue cj = JsonValue::array();
    for (const auto& [c, s] : cells) cj.push(samplesJson(s).set("cell_m", c));
    report.set("cell_size_rgbd_320x240", cj);
    JsonValue zj = JsonValue::array();
    for (const auto& z : zetas)
      zj.push(samplesJson(z.run)
                  .set("zeta_r_m", z.zeta)
                  .set("window_cells", z.window)
                  .set("likelihood_only_ms", toJson(computeStats(z.likelihood)))
                  .set("likelihood_only_cpu_ms", toJson(computeStats(z.likelihood_cpu))));
    report.set("region_size_rgbd_320x240", zj);
    JsonValue rj = JsonValue::array();
    for (const auto& [name, s] : real) rj.push(samplesJson(s).set("name", name));
    report.set("real_frames", rj);
    JsonValue notes = JsonValue::array();
    for (const auto& n : real_notes) notes.push(n);
    report.set("real_frames_missing", notes);
    JsonValue sj = JsonValue::array();
    for (std::size_t i = 0; i < sim.size(); ++i)
      sj.push(samplesJson(sim[i].second)
                  .set("name", sim[i].first)
                  .set("render_ms_mean", sim_render_ms[i]));
    report.set("simulator", JsonValue::object()
                                .set("scenario", scenario_path)
                                .set("runs", sj)
                                .set("note", sim_note));
    report.set("papers", JsonValue::object()
                             .set("stereo_ms_320x240", 120.0)
                             .set("detection_tracking_ms_320x240", 100.0)
                             .set("rate_hz", 4.0));
    JsonValue gj = JsonValue::array();
    for (const auto& g : goals) gj.push(toJson(g));
    report.set("goals", gj);
    report.set("peak_rss_mb", rss);
    report.set("peak_rss_after_640x480_mb", rss_after_640);
    report.set("wall_time_s", wall.elapsedMs() / 1000.0);
    report.set("load_average_at_end", loadAverage());
    std::cout << report.dump() << "\n";
    return 0;
  }

  std::ostream& os = std::cout;
  os << "heed-bench perception: one core (cv::setNumThreads(1)), " << frames
     << " frames per run after " << kWarmup << " warm-up frames; median / p95 in ms.\n"
     << "Synthetic scene: ray-cast people (legs, torso, head"
     << (face.empty() ? "" : " with a face photo") << ") walking 1.8-5.2 m away on a textured "
     << "floor between textured walls; SGBM 64 disparities, cell 0.03 m, zeta_R 0.6 m.\n";
  {
    const double load = std::max(load_start, loadAverage());
    os << "Load average " << formatNumber(load, 1) << " on " << onlineCpus() << " CPUs";
    if (load > onlineCpus() - 0.5)
      os << ": the machine is busy, so wall times include waiting for a core; thread CPU "
            "times are given beside them";
    os << ".\n\n";
  }
  {
    Table t({"stage (stereo, 3 people)", "320x240 med", "p95", "CPU", "640x480 med", "p95",
             "CPU", "paper 320x240"},
            "Per stage (the pipeline's own timings: wall time, and CPU = its thread CPU time "
            "per stage, median; faces as the pipeline schedules them)");
    using CpuField = std::vector<double> Samples::Cpu::*;
    auto row = [&](const char* name, auto member, CpuField cpu, const std::string& paper) {
      t.addRow({name, med(r320.*member), p95(r320.*member),
                cpu ? med(r320.cpu.*cpu) : "", med(r640.*member), p95(r640.*member),
                cpu ? med(r640.cpu.*cpu) : "", paper});
    };
    using C = Samples::Cpu;
    row("stereo (SGBM + depth)", &Samples::stereo, &C::stereo, "120");
    row("projection + maps", &Samples::projection, &C::projection, "");
    row("likelihood + candidates", &Samples::candidates, &C::candidates, "");
    row("face verification", &Samples::faces, &C::faces, "");
    row("tracking", &Samples::tracking, &C::tracking, "");
    row("face attention + fuzzy interest", &Samples::interest, &C::interest, "");
    t.addSeparator();
    row("everything but stereo", &Samples::non_stereo, &C::non_stereo, "100");
    row("everything but stereo and faces", &Samples::non_stereo_faces, &C::non_stereo_faces, "");
    row("total", &Samples::total, &C::total, "220");
    row("total, thread CPU time", &Samples::cpu_total, nullptr, "");
    t.addRow({"rate (1 / median total, Hz)", formatNumber(1000.0 / medianOf(r320.total), 1), "",
              "", formatNumber(1000.0 / medianOf(r640.total), 1), "", "", "4"});
    auto allocRow = [&](const char* name, std::vector<double> Samples::*member) {
      t.addRow({name,
                formatNumber(computeStats(r320.*member).mean, 1) + ", " +
                    formatNumber(computeStats(r320.*member).max, 0), "", "",
                formatNumber(computeStats(r640.*member).mean, 1) + ", " +
                    formatNumber(computeStats(r640.*member).max, 0), "", "", ""});
    };
    allocRow("allocations / frame, heed's code (mean, max)", &Samples::own_allocations);
    allocRow("allocations / frame, inside OpenCV", &Samples::opencv_allocations);
    allocRow("allocations / frame, all (mean, max)", &Samples::allocations);
    t.addRow({"candidates / faces per frame",
              formatNumber(r320.candidates_per_frame, 1) + " / " +
                  formatNumber(r320.faces_per_frame, 1), "", "",
              formatNumber(r640.candidates_per_frame, 1) + " / " +
                  formatNumber(r640.faces_per_frame, 1), "", "", ""});
    t.addRow({"people found (candidate < 0.3 m)",
              formatNumber(100 * r320.detected_fraction, 1) + "%", "", "",
              formatNumber(100 * r640.detected_fraction, 1) + "%", "", "", ""});
    t.print(os);
    const StageAllocations& all = stage_allocs.all;
    const StageAllocations& in_cv = stage_allocs.opencv;
    auto split = [](double a, double c) {
      const double own = a - c;
      return formatNumber(own, own > 0 && own < 0.1 ? 2 : 1) +
             (c > 0 ? " (+" + formatNumber(c, 1) + " in OpenCV)" : "");
    };
    os << "allocations per frame by stage (320x240, stages called one by one, the cascade on "
          "every head-sized candidate; heed's code, + inside OpenCV): stereo "
       << split(all.stereo, in_cv.stereo) << ", projection "
       << split(all.projection, in_cv.projection) << ", likelihood + candidates "
       << split(all.detect, in_cv.detect) << ", candidate bbox/colour "
       << split(all.describe, in_cv.describe) << ", faces " << split(all.faces, in_cv.faces)
       << ", tracking " << split(all.tracking, in_cv.tracking) << ", attention "
       << split(all.attention, in_cv.attention) << ", interest "
       << split(all.interest, in_cv.interest) << "\n";
    os << "allocations inside OpenCV are those of cv::StereoSGBM::compute (cost buffers, "
          "medianBlur copy) and cv::CascadeClassifier::detectMultiScale (pyramid, candidate "
          "lists), the calls SPEC §2 and §5 mandate; they take no buffers from the caller.\n";
  }
  os << "\n";
  {
    Table t({"people (RGB-D 320x240)", "no face detection", "p95", "CPU", "with faces",
             "faces stage", "candidates/frame", "found"},
            "Cost against people in view");
    for (std::size_t i = 0; i < people.size(); ++i) {
      const Samples& s = people_nofaces[i].second;
      const Samples& f = people[i].second;
      t.addRow({std::to_string(people[i].first), med(s.non_stereo), p95(s.non_stereo),
                med(s.cpu_total), med(f.non_stereo), med(f.faces),
                formatNumber(s.candidates_per_frame, 1),
                formatNumber(100 * s.detected_fraction, 1) + "%"});
    }
    t.addRow({"per extra person (1 -> 10)", formatNumber(per_person, 3), "",
              formatNumber(per_person_cpu, 3), "", "", "", ""});
    t.print(os);
  }
  os << "\n";
  {
    Table t({"cell (RGB-D 320x240, 3 people)", "map cells", "projection", "candidates",
             "no stereo", "p95"},
            "Cost against cell size (no face verification)");
    for (const auto& [c, s] : cells) {
      core::PlanViewGeometry g;
      g.cell = c;
      t.addRow({formatNumber(c, 2) + " m", std::to_string(g.rows() * g.cols()), med(s.projection),
                med(s.candidates), med(s.non_stereo), p95(s.non_stereo)});
    }
    t.print(os);
  }
  os << "\n";
  {
    Table t({"zeta_R (RGB-D 320x240, 3 people)", "window", "likelihood only", "p95", "CPU",
             "candidates stage", "no stereo"},
            "Cost against region size (no face verification)");
    for (const auto& z : zetas)
      t.addRow({formatNumber(z.zeta, 1) + " m", std::to_string(z.window) + " cells",
                med(z.likelihood), p95(z.likelihood), med(z.likelihood_cpu), med(z.run.candidates),
                med(z.run.non_stereo)});
    t.print(os);
  }
  if (!data_dir.empty()) {
    os << "\n";
    Table t({"real frame", "frames", "stereo", "projection", "candidates", "faces", "tracking",
             "interest", "total",
             "p95 total", "CPU total", "cands"},
            "Real frames (" + data_dir + ")");
    for (const auto& [name, s] : real)
      t.addRow({name, std::to_string(s.frames), med(s.stereo), med(s.projection),
                med(s.candidates), med(s.faces),
                med(s.tracking), med(s.interest), med(s.total), p95(s.total), med(s.cpu_total),
                formatNumber(s.candidates_per_frame, 1)});
    t.print(os);
    for (const auto& n : real_notes) os << "  skipped: " << n << "\n";
  }
  if (!sim.empty() || !sim_note.empty()) {
    os << "\n";
    Table t({"simulator (stereo)", "frames", "stereo", "projection", "candidates", "faces", "tracking",
             "no stereo", "total", "p95 total", "CPU total", "found"},
            "Simulator frames (" + fs::path(scenario_path).filename().string() + ")");
    for (const auto& [name, s] : sim)
      t.addRow({name, std::to_string(s.frames), med(s.stereo), med(s.projection),
                med(s.candidates), med(s.faces),
                med(s.tracking), med(s.non_stereo), med(s.total), p95(s.total),
                med(s.cpu_total),
                s.detected_fraction >= 0 ? formatNumber(100 * s.detected_fraction, 1) + "%" : "-"});
    t.print(os);
    for (std::size_t i = 0; i < sim.size(); ++i)
      os << "  " << sim[i].first << ": simulator rendering " << formatNumber(sim_render_ms[i], 1)
         << " ms per frame (not timed); found = visible people (> 50 %) with a candidate "
            "within 0.3 m\n";
    if (!sim_note.empty()) os << "  skipped: " << sim_note << "\n";
  }
  os << "\n";
  printGoals(os, goals, "Goals (issue 2; SPEC §12; synthetic frames)");
  os << "allocations: heed's own code only (the pipeline's process() minus what OpenCV's "
        "StereoSGBM::compute and detectMultiScale allocate inside; those: 320x240 "
     << formatNumber(computeStats(r320.opencv_allocations).mean, 1) << " per frame, 640x480 "
     << formatNumber(computeStats(r640.opencv_allocations).mean, 1) << ").\n";
  if (!allocating_runs.empty()) {
    os << "heed's code allocated after warm-up in: ";
    for (std::size_t i = 0; i < allocating_runs.size(); ++i)
      os << (i ? "; " : "") << allocating_runs[i];
    os << ".\n";
  }
  {
    // Which stages of heed's code still allocate (from the stages called one by one).
    const StageAllocations& all = stage_allocs.all;
    const StageAllocations& in_cv = stage_allocs.opencv;
    const std::pair<const char*, double> stages[] = {
        {"projection + maps (core/maps)", all.projection - in_cv.projection},
        {"likelihood + candidates (core/maps)", all.detect - in_cv.detect},
        {"candidate bbox/colour (core/maps, core/color)", all.describe - in_cv.describe},
        {"faces", all.faces - in_cv.faces},
        {"tracking (core/tracking)", all.tracking - in_cv.tracking},
        {"face attention (core/attention)", all.attention - in_cv.attention},
        {"interest", all.interest - in_cv.interest},
        {"stereo", all.stereo - in_cv.stereo}};
    std::string list;
    for (const auto& [name, n] : stages)
      if (n > 0)
        list += (list.empty() ? "" : ", ") + std::string(name) + " " + formatNumber(n, n < 0.1 ? 2 : 1);
    if (!list.empty())
      os << "stages of heed's code that still allocate (per frame, 320x240, one by one): " << list
         << ".\n";
  }
  os << "the pipeline's own result storage (tracks, interest reports with their traces, face "
        "crops) is prepared for "
     << PerceptionOptions().reserve_people
     << " people (PerceptionOptions::reserve_people) and reused; more people, or a larger face "
        "crop than seen before, grow it once.\n";
  os << "\npeak RSS " << formatNumber(rss, 1) << " MiB (whole process, including the "
     << "rendered synthetic frames); wall time " << formatNumber(wall.elapsedMs() / 1000.0, 1)
     << " s\n";
  return 0;
}

}  // namespace
}  // namespace heed::bench

HEED_COMMAND("perception",
             "per-stage timing, allocations and memory of the perception pipeline (one core)",
             heed::bench::runPerception);
