#pragma once
// SyntheticScene: a small ray-cast scene for the benchmarks — textured person-like columns
// (legs, torso, head with a real face photo on its front when one is installed) walking on a
// textured floor between textured walls — rendered as rectified stereo pairs or as colour +
// depth frames with known geometry. Every texture is anchored in the world, so stereo
// matching finds the true disparities. It only stands in for the simulator of robot/sim in
// the benchmarks; it is deterministic given its options.
// Threading: make() renders everything up front; frames() / frame() are then read-only.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/sensor_frame.h"

namespace heed::app::bench {

struct SyntheticSceneOptions {
  int width = 320, height = 240;
  int people = 3;
  int frames = 24;  // distinct frames rendered; frame(i) plays them back and forth
  double fps = 10.0;
  bool stereo = true;          // false: colour + depth (CV_32FC1, m)
  double baseline = 0.12;      // m
  double hfov_deg = 66.0;      // horizontal field of view
  double camera_height = 1.0;  // m (PTU at mount height, tilt 0)
  std::uint32_t seed = 1;
  // A face photo put on the front of every head (grey or colour). Empty: plain skin colour.
  std::string face_image_path;
};

struct SyntheticPersonTruth {
  int id = 0;
  double x = 0, y = 0;  // base_link (m)
};

class SyntheticScene {
 public:
  static SyntheticScene make(const SyntheticSceneOptions& options);

  // Frame i of a continuous walk: the rendered clip is played forwards then backwards, so
  // motion never jumps. stamp = i / fps. Pixels are shared, not copied (no allocation).
  core::SensorFrame frame(long i) const;
  const std::vector<SyntheticPersonTruth>& truth(long i) const;
  int distinctFrames() const { return static_cast<int>(frames_.size()); }
  const SyntheticSceneOptions& options() const { return options_; }
  std::size_t pixelBytes() const;  // memory held by the rendered images

  // First existing public-domain face photo among the Debian paths heed knows, or "".
  static std::string findFacePhoto();
  // What to install when findFacePhoto() finds none (the files and their Debian packages).
  static std::string missingFacePhotoMessage();

 private:
  SyntheticSceneOptions options_;
  std::vector<core::SensorFrame> frames_;
  std::vector<std::vector<SyntheticPersonTruth>> truth_;
};

}  // namespace heed::app::bench
