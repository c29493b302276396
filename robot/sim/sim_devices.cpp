#include "robot/sim/sim_devices.h"

namespace heed::robot::sim {

namespace {
core::Error absent(const std::string& what) {
  return core::makeError(what + ": no simulated world attached (device absent)");
}
}  // namespace

SimRobotPlatform::SimRobotPlatform(std::shared_ptr<SimWorld> world) : world_(std::move(world)) {}

core::Status SimRobotPlatform::setVelocity(double v, double omega) {
  if (!world_) return absent(name());
  return world_->commandVelocity(v, omega);
}
core::Status SimRobotPlatform::emergencyStop() {
  if (!world_) return absent(name());
  return world_->emergencyStop();
}
core::Result<Odometry> SimRobotPlatform::odometry() const {
  if (!world_) return absent(name());
  return world_->odometry();
}
core::Result<SonarScan> SimRobotPlatform::sonars() const {
  if (!world_) return absent(name());
  return world_->sonars();
}
const std::vector<SonarPose>& SimRobotPlatform::sonarPoses() const {
  return world_ ? world_->sonarPoses() : empty_;
}
PlatformLimits SimRobotPlatform::limits() const {
  return world_ ? world_->scenario().robot.limits : PlatformLimits{};
}

SimPtu::SimPtu(std::shared_ptr<SimWorld> world) : world_(std::move(world)) {}
core::Status SimPtu::setTarget(const core::PtuAngles& target) {
  if (!world_) return absent(name());
  return world_->setPtuTarget(target);
}
core::Status SimPtu::setSpeed(const PtuSpeed& speed) {
  if (!world_) return absent(name());
  return world_->setPtuSpeed(speed);
}
core::Result<PtuState> SimPtu::state() const {
  if (!world_) return absent(name());
  return world_->ptuState();
}
PtuSpeed SimPtu::maxSpeed() const {
  return world_ ? world_->scenario().robot.ptu_speed : PtuSpeed{};
}

SimStereoCamera::SimStereoCamera(std::shared_ptr<SimWorld> world)
    : world_(std::move(world)), spec_(world_ ? world_->scenario().camera : CameraSpec{}) {
  spec_.rgbd = false;
}
SimStereoCamera::SimStereoCamera(std::shared_ptr<SimWorld> world, CameraSpec spec)
    : world_(std::move(world)), spec_(spec) {
  spec_.rgbd = false;
}
core::Result<core::SensorFrame> SimStereoCamera::grab() {
  if (!world_) return absent(name());
  auto r = world_->render(spec_);
  if (!r) return r.error();
  last_ = std::move(r->truth);
  return std::move(r->frame);
}
core::StereoCalibration SimStereoCamera::calibration() const {
  return SimWorld::stereoCalibration(spec_);
}

SimRgbdCamera::SimRgbdCamera(std::shared_ptr<SimWorld> world)
    : world_(std::move(world)), spec_(world_ ? world_->scenario().camera : CameraSpec{}) {
  spec_.rgbd = true;
}
SimRgbdCamera::SimRgbdCamera(std::shared_ptr<SimWorld> world, CameraSpec spec)
    : world_(std::move(world)), spec_(spec) {
  spec_.rgbd = true;
}
core::Result<core::SensorFrame> SimRgbdCamera::grab() {
  if (!world_) return absent(name());
  auto r = world_->render(spec_);
  if (!r) return r.error();
  last_ = std::move(r->truth);
  return std::move(r->frame);
}
core::RgbdCalibration SimRgbdCamera::calibration() const {
  return SimWorld::rgbdCalibration(spec_);
}

}  // namespace heed::robot::sim
