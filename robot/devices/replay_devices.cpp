#include "robot/devices/replay_devices.h"

#include <mutex>

#include "net/record/recording_reader.h"
#include "robot/sim/scenario.h"

namespace heed::robot {

namespace {

// What the last replayed frame said about the robot.
struct ReplayState {
  std::mutex mu;
  core::Pose2D pose;
  core::PtuAngles ptu;
  double stamp = 0;
};

core::Error readOnly(const std::string& what) {
  return core::makeError(what + ": a replay is read-only (the recorded robot cannot be moved)");
}

class ReplayPlatform final : public RobotPlatform {
 public:
  explicit ReplayPlatform(std::shared_ptr<ReplayState> s) : s_(std::move(s)) {}
  core::Status setVelocity(double v, double omega) override {
    if (v == 0 && omega == 0) return {};  // stopping is always fine
    return readOnly("replay platform");
  }
  core::Result<Odometry> odometry() const override {
    std::lock_guard lk(s_->mu);
    return Odometry{s_->stamp, s_->pose, 0, 0};
  }
  core::Result<SonarScan> sonars() const override {
    return core::makeError("replay platform: the recording has no sonar readings");
  }
  const std::vector<SonarPose>& sonarPoses() const override { return none_; }
  PlatformLimits limits() const override { return {}; }
  std::string name() const override { return "replay-platform"; }

 private:
  std::shared_ptr<ReplayState> s_;
  std::vector<SonarPose> none_;
};

class ReplayPtu final : public Ptu {
 public:
  explicit ReplayPtu(std::shared_ptr<ReplayState> s) : s_(std::move(s)) {}
  core::Status setTarget(const core::PtuAngles&) override { return readOnly("replay PTU"); }
  core::Status setSpeed(const PtuSpeed&) override { return {}; }
  core::Result<PtuState> state() const override {
    std::lock_guard lk(s_->mu);
    return PtuState{s_->stamp, s_->ptu, s_->ptu, false};
  }
  core::PtuLimits limits() const override { return {}; }
  PtuSpeed maxSpeed() const override { return {}; }
  std::string name() const override { return "replay-ptu"; }

 private:
  std::shared_ptr<ReplayState> s_;
};

}  // namespace

core::Result<RobotDevices> replayDevices(const std::string& path, const ReplayDeviceOptions& o) {
  auto reader = net::RecordingReader::open(path);
  if (!reader) return core::makeError("replay " + path + ": " + reader.message());
  if ((*reader)->sensorFrameCount() == 0)
    return core::makeError("replay " + path + ": no heed/sensor_frame messages to replay " +
                           "(was it recorded with sensor frames?)");
  RobotDevices d;
  d.mount = o.fallback_mount;
  const auto run = (*reader)->metadata("heed.run");
  if (auto it = run.find("scenario"); it != run.end()) {
    auto file = resolveScenario(it->second, o.resources_dir);
    if (file) {
      if (auto sc = sim::loadScenario(*file); sc.ok()) d.mount = sc->camera.mount;
    }
  }
  if (auto first = (*reader)->nextSensorFrame()) d.intrinsics = first->intrinsics();
  net::SensorFrameReplayOptions ro;
  ro.speed = o.speed;
  ro.loop = o.loop;
  auto replay = net::SensorFrameReplay::open(path, ro);
  if (!replay) return core::makeError("replay " + path + ": " + replay.message());
  std::shared_ptr<net::SensorFrameReplay> rp = std::move(*replay);
  auto state = std::make_shared<ReplayState>();
  d.platform = std::make_shared<ReplayPlatform>(state);
  d.ptu = std::make_shared<ReplayPtu>(state);
  d.camera = [rp, state]() -> core::Result<core::SensorFrame> {
    auto f = rp->next();
    if (!f) return core::makeError("replay: the recording has ended");
    std::lock_guard lk(state->mu);
    state->pose = f->odom_pose;
    state->ptu = f->ptu;
    state->stamp = f->stamp;
    return std::move(*f);
  };
  d.keep_alive = rp;
  d.camera_rate = 100;  // next() waits for each frame's recorded time itself
  if (!o.loop) d.ended = [rp] { return rp->delivered() >= rp->frameCount(); };
  d.read_only = true;
  d.description = "replay: " + path;
  return d;
}

}  // namespace heed::robot
