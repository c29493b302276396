// The measurements of `heed-bench perception`, one function per sweep.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>

#include <opencv2/core/utility.hpp>

#include "app/bench/perception_report.h"
#include "app/bench/synthetic_scene.h"
#include "app/common/host_info.h"
#include "core/common/path_exists.h"
#include "core/maps/likelihood_map.h"
#include "core/pipeline/perception_pipeline.h"

namespace heed::app::bench {
namespace {

namespace fs = std::filesystem;
using core::makeError;
using core::SensorFrame;
using core::Status;

constexpr std::pair<int, int> kSizes[] = {{320, 240}, {640, 480}};

std::string sizeName(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

Status failed(const std::string& what, const std::string& message) {
  return makeError(what + ": " + message);
}

SyntheticScene scene(const PerceptionReport& r, int w, int h, int people, bool stereo) {
  SyntheticSceneOptions o;
  o.width = w;
  o.height = h;
  o.people = people;
  o.stereo = stereo;
  o.face_image_path = r.face_photo;
  o.frames = std::min(o.frames, r.options.frames + kWarmupFrames);  // tiny runs render fewer
  return SyntheticScene::make(o);
}

const RunSpec kBase{"stereo 3 people", 3, 0.03, 0.6, true};

// 1. Resolutions, stereo, 3 people, default options; then the stages one by one.
Status measureResolutions(PerceptionReport& r) {
  for (auto [w, h] : kSizes) {
    auto s = runSynthetic(kBase, scene(r, w, h, 3, true), r.options.frames);
    if (!s) return failed("stereo run", s.message());
    r.resolution.emplace_back(sizeName(w, h), std::move(*s));
  }
  r.rss_after_640 = app::peakRssMb();
  auto a =
      costsByStage(optionsFor(kBase), scene(r, 320, 240, 3, true), std::min(r.options.frames, 100));
  if (!a) return failed("stages one by one", a.message());
  r.stage_allocs = std::move(*a);
  return {};
}

// 2. People in view (RGB-D frames: stereo excluded), 320x240, with face verification (its
// cost grows per candidate) and without (the per-person goal excludes face detection).
Status measurePeople(PerceptionReport& r) {
  for (int n : {1, 3, 10}) {
    const SyntheticScene s = scene(r, 320, 240, n, false);
    auto with = runSynthetic(RunSpec{"people", n, 0.03, 0.6, true}, s, r.options.frames);
    if (!with) return failed("people run", with.message());
    r.people.emplace_back(n, std::move(*with));
    auto without = runSynthetic(RunSpec{"people", n, 0.03, 0.6, false}, s, r.options.frames);
    if (!without) return failed("people run", without.message());
    r.people_nofaces.emplace_back(n, std::move(*without));
  }
  return {};
}

// 3. Cell size, RGB-D 320x240, 3 people, without face verification (it depends on neither).
Status measureCells(PerceptionReport& r, const SyntheticScene& rgbd3) {
  for (double c : {0.01, 0.03, 0.05}) {
    auto s = runSynthetic(RunSpec{"cell", 3, c, 0.6, false}, rgbd3, r.options.frames);
    if (!s) return failed("cell-size run", s.message());
    r.cells.emplace_back(c, std::move(*s));
  }
  return {};
}

// 4. Region size: the likelihood map alone on one frame's maps, and the whole pipeline.
Status measureZetas(PerceptionReport& r, const SyntheticScene& rgbd3) {
  auto p = core::PerceptionPipeline::create(optionsFor(kBase));
  if (!p) return failed("pipeline", p.message());
  core::PerceptionResult out;
  if (auto st = p->process(rgbd3.frame(0), out); !st) return failed("frame", st.message());
  core::PlanViewMaps maps = out.maps;  // compute() takes the maps to fill its likelihood layer
  for (double z : {0.3, 0.6, 0.9}) {
    core::LikelihoodOptions lo;
    lo.zeta_r = z;
    auto lm = core::LikelihoodMap::create(lo);
    if (!lm) return failed("likelihood map", lm.message());
    ZetaResult zr{z, lm->windowCells(maps.grid.cell), {}, {}, {}};
    for (int i = 0; i < kWarmupFrames; ++i) lm->compute(maps);
    for (int i = 0; i < std::max(r.options.frames, 200); ++i) {
      app::Stopwatch w;
      app::CpuStopwatch c;
      lm->compute(maps);
      zr.likelihood_cpu.push_back(c.elapsedMs());
      zr.likelihood.push_back(w.elapsedMs());
    }
    auto s = runSynthetic(RunSpec{"zeta", 3, 0.03, z, false}, rgbd3, r.options.frames);
    if (!s) return failed("region-size run", s.message());
    zr.run = std::move(*s);
    r.zetas.push_back(std::move(zr));
  }
  return {};
}

core::Result<Samples> repeatFrame(const core::PerceptionOptions& o, int frames,
                                  const SensorFrame& f) {
  return runPipeline(o, frames, [&](int i) {
    SensorFrame g = f;
    g.stamp = i * 0.1;
    return g;
  });
}

// 5. Real frames of the shared data folder.
Status measureRealFrames(PerceptionReport& r) {
  const std::string& dir = r.options.data_dir;
  if (dir.empty()) return {};
  std::string why;
  if (auto f = loadFivePeople(dir, why)) {
    auto s = repeatFrame(optionsFor(kBase), r.options.frames, *f);
    if (!s) return failed("rgbd/five_people", s.message());
    r.real.emplace_back("rgbd/five_people 640x480", std::move(*s));
  } else {
    r.real_notes.push_back("rgbd/five_people " + why);
  }
  int ndisp = 64;
  if (auto f = loadMotorcycle(dir, ndisp, why)) {
    core::PerceptionOptions o = optionsFor(kBase);
    o.stereo.num_disparities = ndisp;
    auto s = repeatFrame(o, r.options.frames, *f);
    if (!s) return failed("stereo/motorcycle", s.message());
    r.real.emplace_back("stereo/motorcycle 741x500", std::move(*s));
  } else {
    r.real_notes.push_back("stereo/motorcycle " + why);
  }
  return {};
}

// 6. Simulator frames.
Status measureSimulator(PerceptionReport& r) {
  const std::string& path = r.options.scenario_path;
  if (path == "none") return {};
  if (!core::pathExists(path)) {
    r.sim_note = "scenario " + path + " not found";
    return {};
  }
  // 640x480 rendering costs ~4x the pipeline's non-stereo work: fewer frames there.
  for (auto [w, h] : kSizes) {
    double render_ms = 0;
    const int frames = w > 320 ? std::min(r.options.frames, 60) : r.options.frames;
    auto s = runSimulator(path, w, h, frames, render_ms);
    if (!s) return failed("simulator run", s.message());
    r.sim.emplace_back(sizeName(w, h), std::move(*s));
    r.sim_render_ms.push_back(render_ms);
  }
  return {};
}

}  // namespace

core::Result<PerceptionReport> measurePerception(const PerceptionBenchOptions& options) {
  PerceptionReport r;
  r.options = options;
  r.face_photo = SyntheticScene::findFacePhoto();
  if (r.face_photo.empty())
    std::cerr << "heed-bench perception: " << SyntheticScene::missingFacePhotoMessage()
              << "; the synthetic people are measured without faces\n";
  r.load_start = app::loadAverage();
  if (auto st = measureResolutions(r); !st) return st.error();
  if (auto st = measurePeople(r); !st) return st.error();
  const SyntheticScene rgbd3 = scene(r, 320, 240, 3, false);
  if (auto st = measureCells(r, rgbd3); !st) return st.error();
  if (auto st = measureZetas(r, rgbd3); !st) return st.error();
  if (auto st = measureRealFrames(r); !st) return st.error();
  if (auto st = measureSimulator(r); !st) return st.error();
  r.rss = app::peakRssMb();
  return r;
}

}  // namespace heed::app::bench
