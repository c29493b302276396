#include "app/bench/perception_runs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/common/allocation_counter.h"
#include "app/common/resource_dir.h"
#include "app/common/statistics.h"
#include "app/common/stopwatch.h"
#include "core/attention/face_attention.h"
#include "core/interest/interest_estimator.h"
#include "core/io/rgbd_camera_file.h"
#include "robot/sim/sim_world.h"

namespace heed::app::bench {

namespace fs = std::filesystem;
using app::AllocationCounts;
using app::AllocationScope;
using app::CpuStopwatch;
using app::Json;
using app::Stopwatch;
using core::PerceptionOptions;
using core::PerceptionPipeline;
using core::PerceptionResult;
using core::SensorFrame;

namespace {

// Simulator frames rendered on the fly (outside the timed and counted region).
struct SimSource {
  std::shared_ptr<robot::sim::SimWorld> world;
  robot::sim::CameraSpec camera;
  std::vector<SyntheticPersonTruth> truth;
  double render_ms = 0;
  int rendered = 0;
  std::string error;

  SensorFrame next() {
    world->step(1.0 / camera.rate);
    Stopwatch w;
    auto r = world->render(camera);
    render_ms += w.elapsedMs();
    ++rendered;
    truth.clear();
    if (!r) {
      error = r.message();
      return {};
    }
    for (std::size_t i = 0; i < r->truth.views.size(); ++i) {
      const auto& v = r->truth.views[i];
      const auto& p = r->truth.world.people[i];
      if (v.in_view && v.visible_fraction > 0.5 && p.present)
        truth.push_back({p.id, p.pos_base.x(), p.pos_base.y()});
    }
    return r->frame;
  }
};

}  // namespace

// ---- one run -------------------------------------------------------------------------------

PerceptionOptions optionsFor(const RunSpec& spec) {
  PerceptionOptions o;
  o.interest_file = app::interestFile();
  o.plan_view.grid.cell = spec.cell;
  o.candidates.likelihood.zeta_r = spec.zeta_r;
  o.verify_faces = spec.verify_faces;
  return o;
}

// Runs kWarmupFrames + frames frames; the frame source returns frame i and (optionally) the
// true people positions for a detection sanity check.
core::Result<Samples> runPipeline(const PerceptionOptions& options, int frames,
                                  const FrameSource& frameAt, const TruthSource& truthAt) {
  auto pipeline = PerceptionPipeline::create(options);
  if (!pipeline) return pipeline.error();
  PerceptionResult out;
  Samples s;
  long detected = 0, expected = 0;
  for (int i = 0; i < kWarmupFrames + frames; ++i) {
    const SensorFrame frame = frameAt(i);
    AllocationScope scope;
    CpuStopwatch cpu;
    if (auto st = pipeline->process(frame, out); !st) return st.error();
    const double cpu_ms = cpu.elapsedMs();
    const AllocationCounts a = scope.count();
    if (i < kWarmupFrames) continue;
    const auto& t = out.timings;
    s.stereo.push_back(t.stereo);
    s.projection.push_back(t.projection);
    s.candidates.push_back(t.candidates);
    s.faces.push_back(t.faces);
    s.tracking.push_back(t.tracking);
    s.interest.push_back(t.attention + t.interest);
    s.total.push_back(t.total);
    s.cpu_total.push_back(cpu_ms);
    s.non_stereo.push_back(t.total - t.stereo);
    s.non_stereo_faces.push_back(t.total - t.stereo - t.faces);
    const auto& c = t.cpu;
    s.cpu.stereo.push_back(c.stereo);
    s.cpu.projection.push_back(c.projection);
    s.cpu.candidates.push_back(c.candidates);
    s.cpu.faces.push_back(c.faces);
    s.cpu.tracking.push_back(c.tracking);
    s.cpu.interest.push_back(c.attention + c.interest);
    s.cpu.non_stereo.push_back(c.total - c.stereo);
    s.cpu.non_stereo_faces.push_back(c.total - c.stereo - c.faces);
    s.cpu.total.push_back(c.total);
    s.allocations.push_back(static_cast<double>(a.allocations));
    s.alloc_bytes.push_back(static_cast<double>(a.bytes));
    s.own_allocations.push_back(static_cast<double>(a.ownAllocations()));
    s.opencv_allocations.push_back(static_cast<double>(a.external_allocations));
    s.candidates_per_frame += static_cast<double>(out.candidates.size());
    s.faces_per_frame += static_cast<double>(out.faces.size());
    if (!truthAt) continue;
    for (const auto& p : truthAt(i)) {
      ++expected;
      for (const auto& c : out.candidates)
        if (std::hypot(c.base.x() - p.x, c.base.y() - p.y) < 0.3) {
          ++detected;
          break;
        }
    }
  }
  s.frames = frames;
  s.candidates_per_frame /= std::max(frames, 1);
  s.faces_per_frame /= std::max(frames, 1);
  if (expected > 0) s.detected_fraction = static_cast<double>(detected) / expected;
  return s;
}

core::Result<StageCosts> costsByStage(const PerceptionOptions& o, const SyntheticScene& scene,
                                      int frames) {
  auto matcher = core::StereoMatcher::create(o.stereo);
  auto builder = core::PlanViewBuilder::create(o.plan_view);
  auto detector = core::CandidateDetector::create(o.candidates);
  auto faces = core::FaceVerifier::create(o.faces);
  auto interest = core::InterestEstimator::fromFile(o.interest_file);
  if (!matcher || !builder || !detector || !faces || !interest)
    return core::makeError("cannot create the pipeline stages");
  core::MultiPersonTracker tracker(o.tracker);
  core::FaceAttention attention;  // default options, as the pipeline's
  core::PlanViewMaps maps;
  std::vector<core::PersonCandidate> candidates;
  std::vector<core::TrackEvent> events;
  std::vector<core::InterestReport> reports, spare_reports;
  std::vector<cv::Mat> crops;  // face crops, refilled in place as the pipeline does
  cv::Mat depth, grey;
  StageCosts a;
  for (int i = 0; i < kWarmupFrames + frames; ++i) {
    const SensorFrame f = scene.frame(i);
    const bool measure = i >= kWarmupFrames;
    auto count = [&](double StageAllocations::*stage, auto&& fn) {
      AllocationScope scope;
      fn();
      const AllocationCounts n = scope.count();
      if (!measure) return;
      a.all.*stage += static_cast<double>(n.allocations);
      a.opencv.*stage += static_cast<double>(n.external_allocations);
    };
    using S = StageAllocations;
    const auto& k = f.intrinsics();
    const Eigen::Isometry3d cam = core::cameraToBase(o.mount, f.ptu);
    const Eigen::Vector3d fwd = cam.linear() * Eigen::Vector3d::UnitZ();
    const double yaw = std::atan2(fwd.y(), fwd.x());
    count(&S::stereo, [&] { (void)matcher->computeDepth(f.left, f.right, f.stereo, depth); });
    count(&S::projection, [&] { (void)builder->build(depth, 1.0, k, cam, yaw, maps); });
    count(&S::detect, [&] { detector->detect(maps, cam.translation().head<2>(), candidates); });
    count(&S::describe, [&] {
      detector->describe(f.left, depth, 1.0, builder->pixelCells(), builder->pixelHeights(), k, cam,
                         candidates);
    });
    count(&S::faces, [&] {
      cv::cvtColor(f.left, grey, cv::COLOR_BGR2GRAY);
      std::size_t n = 0;
      for (auto& c : candidates) {
        if (!c.head_sized || c.head_roi.empty()) continue;
        const auto face = faces->verify(grey, c.head_roi, c.distance, k.fx);
        c.face = face.has_value();
        if (!face || !o.copy_face_crops) continue;
        if (n == crops.size()) crops.emplace_back();
        cv::Mat& store = crops[n++];
        if (store.cols < face->width || store.rows < face->height)  // as the pipeline's store
          store.create(std::max({store.rows, face->height + face->height / 4, 96}),
                       std::max({store.cols, face->width + face->width / 4, 96}), f.left.type());
        cv::Mat view = store(cv::Rect(0, 0, face->width, face->height));
        f.left(*face).copyTo(view);
      }
    });
    count(&S::tracking,
          [&] { tracker.update(f.stamp, candidates, events, Eigen::Vector3d(0, 0, 0)); });
    count(&S::attention, [&] {
      attention.update(f.left, tracker.mutableTracks(), candidates, k, f.stamp);
      for (const auto& e : events)
        if (e.type == core::TrackEventType::PersonLost) attention.forget(e.track_id);
    });
    count(&S::interest,
          [&] { interest->evaluateFrame(tracker.mutableTracks(), reports, &spare_reports); });
  }
  const double n = std::max(frames, 1);
  for (StageAllocations* s : {&a.all, &a.opencv})
    for (double* v : {&s->stereo, &s->projection, &s->detect, &s->describe, &s->faces, &s->tracking,
                      &s->attention, &s->interest})
      *v /= n;
  a.frames = frames;
  return a;
}

core::Result<Samples> runSimulator(const std::string& scenario_path, int width, int height,
                                   int frames, double& render_ms) {
  auto world = robot::sim::SimWorld::load(scenario_path);
  if (!world) return world.error();
  SimSource src{*world, (*world)->scenario().camera, {}, 0, 0, {}};
  src.camera.width = width;
  src.camera.height = height;
  PerceptionOptions o;
  o.interest_file = app::interestFile();
  o.mount = src.camera.mount;
  auto r = runPipeline(
      o, frames, [&](int) { return src.next(); },
      [&](int) -> const std::vector<SyntheticPersonTruth>& { return src.truth; });
  if (!src.error.empty()) return core::makeError("simulator: " + src.error);
  render_ms = src.rendered > 0 ? src.render_ms / src.rendered : 0;
  return r;
}

core::Result<Samples> runSynthetic(const RunSpec& spec, const SyntheticScene& scene, int frames) {
  return runPipeline(
      optionsFor(spec), frames, [&](int i) { return scene.frame(i); },
      [&](int i) -> const std::vector<SyntheticPersonTruth>& { return scene.truth(i); });
}

// ---- JSON ----------------------------------------------------------------------------------

namespace {
Json statsJson(const std::vector<double>& v) {
  const app::SampleStats s = app::summarize(v);
  return {{"count", s.count}, {"median", s.median}, {"p95", s.p95},      {"mean", s.mean},
          {"min", s.min},     {"max", s.max},       {"stddev", s.stddev}};
}
}  // namespace

Json samplesJson(const Samples& s) {
  Json st = {{"stereo", statsJson(s.stereo)},
             {"projection", statsJson(s.projection)},
             {"candidates", statsJson(s.candidates)},
             {"faces", statsJson(s.faces)},
             {"tracking", statsJson(s.tracking)},
             {"attention_interest", statsJson(s.interest)},
             {"non_stereo", statsJson(s.non_stereo)},
             {"non_stereo_without_faces", statsJson(s.non_stereo_faces)},
             {"total", statsJson(s.total)},
             {"total_thread_cpu", statsJson(s.cpu_total)}};
  Json cpu = {{"stereo", statsJson(s.cpu.stereo)},
              {"projection", statsJson(s.cpu.projection)},
              {"candidates", statsJson(s.cpu.candidates)},
              {"faces", statsJson(s.cpu.faces)},
              {"tracking", statsJson(s.cpu.tracking)},
              {"attention_interest", statsJson(s.cpu.interest)},
              {"non_stereo", statsJson(s.cpu.non_stereo)},
              {"non_stereo_without_faces", statsJson(s.cpu.non_stereo_faces)},
              {"total", statsJson(s.cpu.total)}};
  const app::SampleStats a = app::summarize(s.allocations);
  const app::SampleStats own = app::summarize(s.own_allocations);
  const app::SampleStats cvs = app::summarize(s.opencv_allocations);
  Json o = {{"frames", s.frames},
            {"warmup_frames", kWarmupFrames},
            {"stages_ms", st},
            {"stages_thread_cpu_ms", cpu}};
  o["allocations_per_frame"] = {{"mean", a.mean},
                                {"max", a.max},
                                {"bytes_mean", app::mean(s.alloc_bytes)},
                                {"heed_mean", own.mean},
                                {"heed_max", own.max},
                                {"inside_opencv_mean", cvs.mean},
                                {"inside_opencv_max", cvs.max}};
  o["candidates_per_frame"] = s.candidates_per_frame;
  o["faces_per_frame"] = s.faces_per_frame;
  if (s.detected_fraction >= 0) o["people_detected_fraction"] = s.detected_fraction;
  return o;
}

// ---- real frames ---------------------------------------------------------------------------

std::optional<SensorFrame> loadFivePeople(const std::string& data_dir, std::string& why) {
  const fs::path d = fs::path(data_dir) / "rgbd" / "five_people";
  auto f = core::loadRgbdFrame((d / "color.png").string(), (d / "depth.png").string(),
                               (d / "meta.yaml").string());
  if (!f) {
    why = "not found in " + d.string() + " (" + f.message() + ")";
    return std::nullopt;
  }
  if (!f->has_camera_pose) {
    why = "meta.yaml has no ground_plane.coefficients";
    return std::nullopt;
  }
  return std::move(*f);
}

std::optional<SensorFrame> loadMotorcycle(const std::string& data_dir, int& ndisp,
                                          std::string& why) {
  const fs::path dir(data_dir);
  const fs::path d = dir / "stereo" / "motorcycle";
  cv::Mat left = cv::imread((d / "left.png").string(), cv::IMREAD_COLOR);
  cv::Mat right = cv::imread((d / "right.png").string(), cv::IMREAD_COLOR);
  auto calib = core::loadMiddleburyCalib((d / "calib.txt").string());
  if (left.empty() || right.empty() || !calib) {
    why = calib ? "not found in " + d.string() : calib.message();
    return std::nullopt;
  }
  SensorFrame f;
  f.kind = core::FrameKind::Stereo;
  f.left = left;
  f.right = right;
  f.stereo = calib->calib;
  ndisp = calib->ndisp;
  return f;
}

}  // namespace heed::app::bench
