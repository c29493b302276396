#include "robot/devices/camera_devices.h"

#include <memory>
#include <mutex>

#include "robot/devices/rgbd_folder_camera.h"
#include "robot/devices/uvc_stereo_camera.h"

namespace heed::robot {

namespace {

core::Error noDriver(const std::string& what) {
  return core::makeError(what +
                         ": no driver — heed runs this robot's camera only (the base and the PTU "
                         "are not connected)");
}

class StandingPlatform final : public RobotPlatform {
 public:
  core::Status setVelocity(double v, double omega) override {
    if (v == 0 && omega == 0) return {};
    return noDriver("platform");
  }
  core::Result<Odometry> odometry() const override { return Odometry{}; }
  core::Result<SonarScan> sonars() const override {
    return core::makeError("platform: no sonars connected");
  }
  const std::vector<SonarPose>& sonarPoses() const override { return none_; }
  PlatformLimits limits() const override { return {}; }
  std::string name() const override { return "standing-platform"; }

 private:
  std::vector<SonarPose> none_;
};

class FixedPtu final : public Ptu {
 public:
  explicit FixedPtu(core::PtuAngles a) : a_(a) {}
  core::Status setTarget(const core::PtuAngles&) override { return noDriver("PTU"); }
  core::Status setSpeed(const PtuSpeed&) override { return {}; }
  core::Result<PtuState> state() const override { return PtuState{0, a_, a_, false}; }
  core::PtuLimits limits() const override { return {}; }
  PtuSpeed maxSpeed() const override { return {}; }
  std::string name() const override { return "fixed-ptu"; }

 private:
  core::PtuAngles a_;
};

// The devices around one camera; `grab` gives its frames, stamped.
template <class Camera>
RobotDevices around(std::shared_ptr<Camera> cam, const CameraDeviceOptions& o,
                    core::PinholeIntrinsics k) {
  RobotDevices d;
  d.platform = std::make_shared<StandingPlatform>();
  d.ptu = std::make_shared<FixedPtu>(o.ptu);
  d.mount = o.mount;
  d.intrinsics = k;
  d.camera_rate = o.rate;
  d.description = cam->name() + " (base and PTU not driven)";
  const core::PtuAngles ptu = o.ptu;
  auto mu = std::make_shared<std::mutex>();
  d.camera = [cam, ptu, mu]() -> core::Result<core::SensorFrame> {
    std::lock_guard lk(*mu);
    auto f = cam->grab();
    if (!f) return f.error();
    f->ptu = ptu;
    f->odom_pose = {};
    return f;
  };
  d.keep_alive = cam;
  return d;
}

}  // namespace

core::Result<RobotDevices> uvcStereoDevices(const std::string& device,
                                            const std::string& calibration_file,
                                            const CameraDeviceOptions& o) {
  auto cam = UvcStereoCamera::open(device, calibration_file, o.mount);
  if (!cam) return cam.error();
  std::shared_ptr<UvcStereoCamera> c = std::move(*cam);
  return around(c, o, c->calibration().left);
}

core::Result<RobotDevices> rgbdFolderDevices(const std::string& dir, const std::string& camera_file,
                                             const CameraDeviceOptions& o) {
  auto cam = RgbdFolderCamera::open(dir, camera_file, o.mount, o.rate, o.loop);
  if (!cam) return cam.error();
  std::shared_ptr<RgbdFolderCamera> c = std::move(*cam);
  RobotDevices d = around(c, o, c->calibration().intrinsics);
  if (!o.loop) d.ended = [c] { return c->ended(); };
  return d;
}

}  // namespace heed::robot
