#include "robot/sim/sim_world.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "robot/sim/person_script.h"
#include "robot/sim/primitive.h"
#include "robot/sim/scene_builder.h"
#include "robot/sim/scene_renderer.h"
#include "robot/sim/world_state.h"

namespace heed::robot::sim {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kMaxStep = 0.01;  // s, internal integration step
constexpr double kPersonRadius = 0.2;

uint64_t mix(uint64_t a, uint64_t b) {
  uint64_t x = a * 0x9E3779B97F4A7C15ULL ^ (b + 0x632BE59BD9B4E019ULL + (a << 6) + (a >> 2));
  x ^= x >> 31;
  x *= 0xBF58476D1CE4E5B9ULL;
  x ^= x >> 27;
  return x;
}

double distanceToRect(const Primitive& p, double x, double y) {
  const double dx = x - p.cx, dy = y - p.cy;
  const double lx = p.cs * dx + p.sn * dy, ly = -p.sn * dx + p.cs * dy;
  const double ex = std::max(0.0, std::abs(lx) - p.hx), ey = std::max(0.0, std::abs(ly) - p.hy);
  return std::hypot(ex, ey);
}
}  // namespace

SimWorld::SimWorld(Scenario scenario, uint64_t seed)
    : scenario_(std::move(scenario)),
      seed_(seed),
      sonar_poses_(defaultSonarRing()),
      state_(std::make_unique<WorldState>()),
      renderer_(std::make_unique<SceneRenderer>()) {}

SimWorld::~SimWorld() = default;

core::Result<std::shared_ptr<SimWorld>> SimWorld::load(const std::string& path,
                                                       const ScenarioParams& params,
                                                       uint64_t seed, PeopleDelay delay) {
  auto sc = loadScenario(path, params, seed);
  if (!sc) return sc.error();
  if (const double d = delay.in(*sc); d > 0) delayPeople(*sc, d);
  return create(*sc, seed);
}

core::Result<std::shared_ptr<SimWorld>> SimWorld::create(const Scenario& scenario, uint64_t seed) {
  std::shared_ptr<SimWorld> w(new SimWorld(scenario, seed != 0 ? seed : scenario.seed));
  if (auto st = w->init(); !st) return st.error();
  return w;
}

core::Status SimWorld::init() {
  WorldState& s = *state_;
  if (auto st = s.builder.build(scenario_, *renderer_); !st) return st;
  s.rng.seed(mix(seed_, 1));
  std::normal_distribution<double> g(0, 1);
  s.scale_v = 1 + scenario_.robot.odom_scale_error * g(s.rng);
  s.scale_w = 1 + scenario_.robot.odom_scale_error * g(s.rng);
  s.pose = s.odom = scenario_.robot.pose;
  s.ptu = s.ptu_target = scenario_.robot.ptu;
  s.ptu_speed = scenario_.robot.ptu_speed;
  for (const auto& p : scenario_.people) s.scripts.emplace_back(p);
  // Put everyone in place for t = 0.
  const Eigen::Vector3d cam =
      core::baseToOdom(s.pose) * core::cameraToBase(scenario_.camera.mount, s.ptu).translation();
  for (auto& sc : s.scripts) sc.advance(0, 1e-6, cam);
  return {};
}

double SimWorld::time() const {
  std::lock_guard lock(mutex_);
  return state_->time;
}

bool SimWorld::finished() const { return time() >= scenario_.duration - 1e-9; }

void SimWorld::step(double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) return;
  std::lock_guard lock(mutex_);
  const int n = std::max(1, static_cast<int>(std::ceil(dt / kMaxStep - 1e-9)));
  for (int i = 0; i < n; ++i) stepOnce(dt / n);
}

void SimWorld::stepOnce(double dt) {
  WorldState& s = *state_;
  const auto& L = scenario_.robot.limits;
  // Differential drive: accelerate towards the command within the limits.
  const double accel = s.hard_brake ? L.emergency_decel : L.max_accel;
  const double alpha = s.hard_brake ? L.emergency_alpha : L.max_alpha;
  s.v += std::clamp(s.cmd_v - s.v, -accel * dt, accel * dt);
  s.w += std::clamp(s.cmd_w - s.w, -alpha * dt, alpha * dt);
  auto integrate = [dt](core::Pose2D& p, double v, double w) {
    const double th = p.theta + 0.5 * w * dt;
    p.x += v * dt * std::cos(th);
    p.y += v * dt * std::sin(th);
    p.theta = std::remainder(p.theta + w * dt, 2 * kPi);
  };
  integrate(s.pose, s.v, s.w);
  // Odometry: a fixed scale error per run plus a random walk growing with the motion.
  std::normal_distribution<double> g(0, 1);
  const double nv = scenario_.robot.odom_noise * std::sqrt(std::abs(s.v) * dt) * g(s.rng) / dt;
  const double nw = scenario_.robot.odom_noise * std::sqrt(std::abs(s.w) * dt) * g(s.rng) / dt;
  s.odom_v = s.v * s.scale_v + (s.v != 0 ? nv : 0);
  s.odom_w = s.w * s.scale_w + (s.w != 0 ? nw : 0);
  integrate(s.odom, s.odom_v, s.odom_w);
  // PTU: speed-limited motion towards the target.
  s.ptu.pan +=
      std::clamp(s.ptu_target.pan - s.ptu.pan, -s.ptu_speed.pan * dt, s.ptu_speed.pan * dt);
  s.ptu.tilt +=
      std::clamp(s.ptu_target.tilt - s.ptu.tilt, -s.ptu_speed.tilt * dt, s.ptu_speed.tilt * dt);
  s.time += dt;
  const Eigen::Vector3d cam =
      core::baseToOdom(s.pose) * core::cameraToBase(scenario_.camera.mount, s.ptu).translation();
  for (auto& sc : s.scripts) sc.advance(s.time, dt, cam);
  // Collisions of the footprint with scenery reaching below 0.5 m and with people.
  bool hit = false;
  std::string what;
  const double r = L.radius;
  const auto& scenery = s.builder.scenery();
  for (size_t i = 0; i < scenery.size() && !hit; ++i) {
    const Primitive& p = scenery[i];
    if (p.shape == Shape::Plane || p.cz - p.hz > 0.5) continue;
    const double d = p.shape == Shape::Box
                         ? distanceToRect(p, s.pose.x, s.pose.y)
                         : std::hypot(s.pose.x - p.cx, s.pose.y - p.cy) - std::max(p.hx, p.hy);
    if (d < r) {
      hit = true;
      what = s.builder.sceneryName(i);
    }
  }
  for (size_t i = 0; i < s.scripts.size() && !hit; ++i)
    if (s.scripts[i].state().present &&
        (s.scripts[i].state().pos - Eigen::Vector2d(s.pose.x, s.pose.y)).norm() <
            r + kPersonRadius) {
      hit = true;
      what = "person '" + scenario_.people[i].name + "'";
    }
  if (hit && !s.colliding) {
    ++s.collisions;
    if (s.collision_log.size() < 100) s.collision_log.push_back({s.time, what});
  }
  s.colliding = hit;
}

WorldTruth SimWorld::truth() const {
  std::lock_guard lock(mutex_);
  return truthLocked();
}

WorldTruth SimWorld::truthLocked() const {
  const WorldState& s = *state_;
  WorldTruth t;
  t.stamp = s.time;
  t.robot_pose = s.pose;
  t.odom_pose = s.odom;
  t.robot_v = s.v;
  t.robot_omega = s.w;
  t.ptu = s.ptu;
  t.colliding = s.colliding;
  t.collisions_total = s.collisions;
  t.collisions = s.collision_log;
  const Eigen::Isometry3d cam =
      core::baseToOdom(s.pose) * core::cameraToBase(scenario_.camera.mount, s.ptu);
  const Eigen::Vector2d rv(s.v * std::cos(s.pose.theta), s.v * std::sin(s.pose.theta));
  for (size_t i = 0; i < s.scripts.size(); ++i) {
    const PersonState& ps = s.scripts[i].state();
    const PersonSpec& spec = scenario_.people[i];
    PersonTruth p;
    p.id = static_cast<int>(i);
    p.name = spec.name;
    p.pos_odom = ps.pos;
    p.vel_odom = ps.vel;
    p.pos_base = core::odomToBase2D(s.pose, ps.pos);
    const double c = std::cos(s.pose.theta), sn = std::sin(s.pose.theta);
    const Eigen::Vector2d dv = ps.vel - rv;
    p.vel_base = Eigen::Vector2d(c * dv.x() + sn * dv.y(), -sn * dv.x() + c * dv.y()) -
                 s.w * Eigen::Vector2d(-p.pos_base.y(), p.pos_base.x());
    p.distance = p.pos_base.norm();
    p.angle = std::atan2(p.pos_base.y(), p.pos_base.x());
    p.height = spec.height;
    p.body_yaw = ps.body_yaw;
    p.head_yaw = ps.head_yaw;
    const Eigen::Vector2d to_cam = cam.translation().head<2>() - ps.pos;
    p.looking_at_robot =
        ps.present && std::abs(std::remainder(std::atan2(to_cam.y(), to_cam.x()) - ps.head_yaw,
                                              2 * kPi)) < 15 * kPi / 180;
    p.wants_to_interact = ps.interact;
    p.walking = ps.walking;
    p.present = ps.present;
    t.people.push_back(p);
  }
  return t;
}

core::Status SimWorld::commandVelocity(double v, double omega) {
  if (!std::isfinite(v) || !std::isfinite(omega))
    return core::makeError("velocity command must be finite");
  const auto& L = scenario_.robot.limits;
  std::lock_guard lock(mutex_);
  state_->cmd_v = std::clamp(v, -L.max_v, L.max_v);
  state_->cmd_w = std::clamp(omega, -L.max_omega, L.max_omega);
  state_->hard_brake = false;
  return {};
}

core::Status SimWorld::emergencyStop() {
  std::lock_guard lock(mutex_);
  state_->cmd_v = state_->cmd_w = 0;
  state_->hard_brake = true;
  return {};
}

Odometry SimWorld::odometry() const {
  std::lock_guard lock(mutex_);
  return {state_->time, state_->odom, state_->odom_v, state_->odom_w};
}

SonarScan SimWorld::sonars() const {
  std::vector<Primitive> prims;
  core::Pose2D pose;
  double t = 0;
  {
    std::lock_guard lock(mutex_);
    for (const auto& p : state_->builder.scenery())
      if (p.shape != Shape::Plane) prims.push_back(p);
    for (size_t i = 0; i < state_->scripts.size(); ++i)
      state_->builder.addPerson(static_cast<int>(i), scenario_.people[i],
                                state_->scripts[i].state(), prims);
    pose = state_->pose;
    t = state_->time;
  }
  SonarScan scan;
  scan.stamp = t;
  scan.max_range = scenario_.robot.sonar_max;
  std::mt19937_64 rng(mix(seed_, static_cast<uint64_t>(std::llround(t * 1000)) + 7));
  std::normal_distribution<double> g(0, 1);
  const int kRays = 7;
  for (const auto& sp : sonar_poses_) {
    const Eigen::Vector2d o = core::baseToOdom2D(pose, {sp.x, sp.y});
    double best = scan.max_range;
    for (int k = 0; k < kRays; ++k) {
      const double a = pose.theta + sp.angle + scan.beam_width * (k / (kRays - 1.0) - 0.5);
      const float of[3] = {static_cast<float>(o.x()), static_cast<float>(o.y()),
                           static_cast<float>(sp.z)};
      const float d[3] = {static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0.f};
      const float inv_d[3] = {1.f / d[0], 1.f / d[1], 1.f / d[2]};
      Hit h;
      for (const auto& p : prims)
        if (intersect(p, of, d, inv_d, 0.01f, static_cast<float>(best), h)) best = h.t;
    }
    double r = best + scenario_.robot.sonar_noise * g(rng);
    scan.ranges.push_back(std::clamp(r, 0.02, scan.max_range));
  }
  return scan;
}

core::Status SimWorld::setPtuTarget(const core::PtuAngles& target) {
  if (auto st = core::PtuLimits{}.check(target); !st) return st;
  std::lock_guard lock(mutex_);
  state_->ptu_target = target;
  return {};
}

core::Status SimWorld::setPtuSpeed(const PtuSpeed& speed) {
  if (!(speed.pan > 0) || !(speed.tilt > 0)) return core::makeError("PTU speed must be > 0");
  std::lock_guard lock(mutex_);
  state_->ptu_speed.pan = std::min(speed.pan, scenario_.robot.ptu_speed.pan);
  state_->ptu_speed.tilt = std::min(speed.tilt, scenario_.robot.ptu_speed.tilt);
  return {};
}

PtuState SimWorld::ptuState() const {
  std::lock_guard lock(mutex_);
  const auto& s = *state_;
  const bool moving = std::abs(s.ptu.pan - s.ptu_target.pan) > 1e-6 ||
                      std::abs(s.ptu.tilt - s.ptu_target.tilt) > 1e-6;
  return {s.time, s.ptu, s.ptu_target, moving};
}

std::optional<FrameTruth> SimWorld::frameTruth(double stamp) const {
  std::lock_guard lock(render_mutex_);
  for (auto it = frame_truths_.rbegin(); it != frame_truths_.rend(); ++it)
    if (it->world.stamp == stamp) return *it;
  return std::nullopt;
}

}  // namespace heed::robot::sim
