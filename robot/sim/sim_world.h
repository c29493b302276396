#pragma once
// SimWorld: the simulated room, people, robot, PTU and camera of one scenario run, with
// ground truth. Deterministic for a given scenario, parameters and seed; headless; runs as
// fast as the caller steps it (time only advances in step()).
// Threading: every public member is thread-safe (one internal mutex); rendering works on a
// snapshot, so a camera grab does not block velocity commands for long.
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/result.h"
#include "core/common/sensor_frame.h"
#include "robot/hw/ptu.h"
#include "robot/hw/robot_platform.h"
#include "robot/sim/ground_truth.h"
#include "robot/sim/scenario.h"

namespace heed::robot::sim {

class SceneRenderer;
struct WorldState;

// One rendered frame: the sensor frame as a camera delivers it plus its ground truth.
struct RenderedFrame {
  core::SensorFrame frame;
  FrameTruth truth;
};

class SimWorld {
 public:
  // Loads a scenario file and builds the world. seed = 0 uses the scenario's own seed; the
  // people enter `delay` later than the scenario says (delayPeople).
  static core::Result<std::shared_ptr<SimWorld>> load(const std::string& path,
                                                      const ScenarioParams& params = {},
                                                      uint64_t seed = 0, PeopleDelay delay = {});
  // Builds the world from an already parsed scenario (textures and faces are read here).
  static core::Result<std::shared_ptr<SimWorld>> create(const Scenario& scenario,
                                                        uint64_t seed = 0);
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  const Scenario& scenario() const { return scenario_; }
  uint64_t seed() const { return seed_; }

  // Advances simulated time by dt (s) in internal steps of ≤ 10 ms: people walk their
  // scripts, the robot and PTU move under their limits, odometry drifts, collisions count.
  void step(double dt);
  double time() const;
  bool finished() const;  // time() ≥ scenario().duration

  // Ground truth now.
  WorldTruth truth() const;

  // --- what the hardware interfaces do (Sim* devices call these) ----------------------
  core::Status commandVelocity(double v, double omega);
  core::Status emergencyStop();  // zero command, braking at the emergency limits
  Odometry odometry() const;
  SonarScan sonars() const;  // ray-cast now, noisy, deterministic per (seed, time)
  const std::vector<SonarPose>& sonarPoses() const { return sonar_poses_; }
  core::Status setPtuTarget(const core::PtuAngles& target);
  core::Status setPtuSpeed(const PtuSpeed& speed);
  PtuState ptuState() const;

  // Renders the camera at the current time: stereo pair (camera.rgbd = false) or colour +
  // depth, with sensor noise. Fills stamp, PTU angles and odometry pose of the frame. The
  // truth of the last 64 frames is kept for frameTruth(), without its depth / id images
  // (those come only with the RenderedFrame, to keep memory flat).
  core::Result<RenderedFrame> render(const CameraSpec& camera);
  core::Result<RenderedFrame> render() { return render(scenario_.camera); }
  std::optional<FrameTruth> frameTruth(double stamp) const;  // exact stamp of a rendered frame

  // Calibration the cameras report for a camera spec (exact: the renderer uses it).
  static core::StereoCalibration stereoCalibration(const CameraSpec& camera);
  static core::RgbdCalibration rgbdCalibration(const CameraSpec& camera);

 private:
  SimWorld(Scenario scenario, uint64_t seed);
  core::Status init();
  void stepOnce(double dt);  // caller holds mutex_
  WorldTruth truthLocked() const;

  Scenario scenario_;
  uint64_t seed_;
  std::vector<SonarPose> sonar_poses_;
  mutable std::mutex mutex_;         // world state
  mutable std::mutex render_mutex_;  // renderer buffers (taken after mutex_ is released)
  std::unique_ptr<WorldState> state_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::deque<FrameTruth> frame_truths_;
};

}  // namespace heed::robot::sim
