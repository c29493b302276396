#pragma once
// The hardware interfaces of core/README.md §10 implemented on a SimWorld, so that nothing above
// knows it is simulated. They share the world (shared_ptr) and are thread-safe like it.
#include <memory>
#include <optional>

#include "robot/hw/ptu.h"
#include "robot/hw/rgbd_camera.h"
#include "robot/hw/robot_platform.h"
#include "robot/hw/stereo_camera.h"
#include "robot/sim/sim_world.h"

namespace heed::robot::sim {

class SimRobotPlatform final : public RobotPlatform {
 public:
  explicit SimRobotPlatform(std::shared_ptr<SimWorld> world);
  core::Status setVelocity(double v, double omega) override;
  core::Status emergencyStop() override;
  core::Result<Odometry> odometry() const override;
  core::Result<SonarScan> sonars() const override;
  const std::vector<SonarPose>& sonarPoses() const override;
  PlatformLimits limits() const override;
  std::string name() const override { return "sim-platform"; }

 private:
  std::shared_ptr<SimWorld> world_;
  std::vector<SonarPose> empty_;
};

class SimPtu final : public Ptu {
 public:
  explicit SimPtu(std::shared_ptr<SimWorld> world);
  core::Status setTarget(const core::PtuAngles& target) override;
  core::Status setSpeed(const PtuSpeed& speed) override;
  core::Result<PtuState> state() const override;
  core::PtuLimits limits() const override { return {}; }
  PtuSpeed maxSpeed() const override;
  std::string name() const override { return "sim-ptu"; }

 private:
  std::shared_ptr<SimWorld> world_;
};

// Renders the world at its current time on every grab() (the caller steps the world).
// lastTruth() is the ground truth of the last grabbed frame.
class SimStereoCamera final : public StereoCamera {
 public:
  explicit SimStereoCamera(std::shared_ptr<SimWorld> world);
  SimStereoCamera(std::shared_ptr<SimWorld> world, CameraSpec spec);  // spec.rgbd is ignored
  core::Result<core::SensorFrame> grab() override;
  core::StereoCalibration calibration() const override;
  core::CameraMount mount() const override { return spec_.mount; }
  std::string name() const override { return "sim-stereo"; }
  const std::optional<FrameTruth>& lastTruth() const { return last_; }

 private:
  std::shared_ptr<SimWorld> world_;
  CameraSpec spec_;
  std::optional<FrameTruth> last_;
};

class SimRgbdCamera final : public RgbdCamera {
 public:
  explicit SimRgbdCamera(std::shared_ptr<SimWorld> world);
  SimRgbdCamera(std::shared_ptr<SimWorld> world, CameraSpec spec);  // spec.rgbd is forced on
  core::Result<core::SensorFrame> grab() override;
  core::RgbdCalibration calibration() const override;
  core::CameraMount mount() const override { return spec_.mount; }
  std::string name() const override { return "sim-rgbd"; }
  const std::optional<FrameTruth>& lastTruth() const { return last_; }

 private:
  std::shared_ptr<SimWorld> world_;
  CameraSpec spec_;
  std::optional<FrameTruth> last_;
};

}  // namespace heed::robot::sim
