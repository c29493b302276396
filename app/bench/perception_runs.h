#pragma once
// The runs of heed-bench perception: a perception pipeline fed kWarmupFrames + N frames from a
// source (synthetic scene, simulator, real files), timed per stage (wall and thread CPU) and
// counted for allocations; the stages called one by one to attribute allocations; loaders of
// the shared data folder's real frames. Single-threaded helpers.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/bench/synthetic_scene.h"
#include "app/common/json_output.h"
#include "core/common/result.h"
#include "core/pipeline/perception_pipeline.h"

namespace heed::app::bench {

constexpr int kWarmupFrames = 10;

struct Samples {
  // Wall time per stage from the pipeline's timings (ms).
  std::vector<double> stereo, projection, candidates, faces, tracking, interest, total;
  std::vector<double> non_stereo;        // total − stereo
  std::vector<double> non_stereo_faces;  // total − stereo − faces
  std::vector<double> cpu_total;         // thread CPU time of process(), measured around it
  // Thread CPU time per stage from the pipeline's timings (StageTimings::cpu), i.e. what the
  // pipeline pays with its face schedule (ms); interest = face attention + fuzzy interest.
  struct Cpu {
    std::vector<double> stereo, projection, candidates, faces, tracking, interest, non_stereo,
        non_stereo_faces, total;
  } cpu;
  std::vector<double> allocations, alloc_bytes;  // all allocations of process()
  std::vector<double> own_allocations;           // of those, in heed's code
  std::vector<double> opencv_allocations;        // inside StereoSGBM / detectMultiScale
  double candidates_per_frame = 0, faces_per_frame = 0, detected_fraction = -1;
  int frames = 0;
};

struct RunSpec {
  std::string name;
  int people = 3;
  double cell = 0.03, zeta_r = 0.6;
  bool verify_faces = true;
};

core::PerceptionOptions optionsFor(const RunSpec& spec);

using FrameSource = std::function<core::SensorFrame(int)>;
// People the frame shows (base_link), for the "found" sanity check; empty function: none.
using TruthSource = std::function<const std::vector<SyntheticPersonTruth>&(int)>;

// Runs kWarmupFrames + frames frames; only the last `frames` are recorded.
core::Result<Samples> runPipeline(const core::PerceptionOptions& options, int frames,
                                  const FrameSource& frameAt, const TruthSource& truthAt = {});
core::Result<Samples> runSynthetic(const RunSpec& spec, const SyntheticScene& scene, int frames);
// The simulator (robot/sim) on a scenario file, camera resized to width x height; render_ms
// receives the mean rendering time per frame (not part of the timings).
core::Result<Samples> runSimulator(const std::string& scenario_path, int width, int height,
                                   int frames, double& render_ms);

// Allocations per frame (mean) of each stage, found by calling the stages one by one as
// PerceptionPipeline::process does (the pipeline counts no allocations). Unlike the
// pipeline, the face stage runs the cascade on every head-sized candidate in every frame.
struct StageAllocations {
  double stereo = 0, projection = 0, detect = 0, describe = 0, faces = 0, tracking = 0,
         attention = 0, interest = 0;
};
struct StageCosts {
  StageAllocations all;     // every allocation of the stage
  StageAllocations opencv;  // of those, inside StereoSGBM::compute / detectMultiScale
  int frames = 0;
};
core::Result<StageCosts> costsByStage(const core::PerceptionOptions& options,
                                      const SyntheticScene& scene, int frames);

// Real frames of the shared data folder; nullopt with `why` when missing.
std::optional<core::SensorFrame> loadFivePeople(const std::string& data_dir, std::string& why);
std::optional<core::SensorFrame> loadMotorcycle(const std::string& data_dir, int& ndisp,
                                                std::string& why);

// {frames, warmup_frames, stages_ms, stages_thread_cpu_ms, allocations_per_frame, …}
app::Json samplesJson(const Samples& s);

}  // namespace heed::app::bench
