// The scene keywords of the .scn format (resources/scenarios/README.md): the scenario's name,
// parameters and sweeps, camera, robot, light, surfaces, walls, boxes and appearances.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "robot/sim/scenario_expr.h"
#include "robot/sim/scenario_reader.h"

namespace heed::robot::sim::detail {

using core::makeError;

core::Status ScenarioReader::onScenario(const Line& l) {
  if (l.positional.size() != 1) return makeError(l.where() + "scenario takes one name");
  sc_.name = l.positional[0];
  return {};
}

core::Status ScenarioReader::onExperiment(const Line& l) {
  sc_.experiment = restOf(l);
  return {};
}

core::Status ScenarioReader::onDescription(const Line& l) {
  sc_.description += (sc_.description.empty() ? "" : " ") + restOf(l);
  for (const auto& [a, b] : l.kv) sc_.description += " " + a + "=" + b;
  return {};
}

core::Status ScenarioReader::onSeedOrDuration(const Line& l) {
  const std::string& k = l.keyword;
  if (l.positional.size() != 1) return makeError(l.where() + k + " takes one value");
  auto r = evalExpression(l.positional[0], params_, rng_);
  if (!r) return makeError(l.where() + r.message());
  if (k == "duration") {
    if (*r <= 0) return makeError(l.where() + "duration must be > 0 s");
    sc_.duration = *r;
  } else {
    // A seed is a whole number the cast can hold (a negative or huge one is undefined).
    if (!(*r >= 0 && *r < 1.8e19) || *r != std::floor(*r))
      return makeError(l.where() + "seed must be a whole number ≥ 0");
    sc_.seed = static_cast<uint64_t>(*r);
  }
  reseed();
  return {};
}

core::Status ScenarioReader::onParam(const Line& l) {
  if (l.positional.size() != 2 || !l.kv.empty())
    return makeError(l.where() + "param takes a name and a default value: param d 2.0");
  auto it = overrides_.find(l.positional[0]);
  params_[l.positional[0]] = it != overrides_.end() ? it->second : l.positional[1];
  return {};
}

core::Status ScenarioReader::onLet(const Line& l) {
  // Evaluated once, here (a rand() in it is drawn once per run); not overridable.
  if (l.positional.size() != 2 || !l.kv.empty())
    return makeError(l.where() + "let takes a name and an expression: let angle rand(-60,60)");
  if (overrides_.count(l.positional[0]))
    return makeError(l.where() + "'" + l.positional[0] +
                     "' is computed by 'let' and cannot be overridden");
  auto r = evalExpression(l.positional[1], params_, rng_);
  if (!r) return makeError(l.where() + l.positional[0] + ": " + r.message());
  char buf[64];
  if (*r == std::floor(*r) && std::abs(*r) < 1e15)
    std::snprintf(buf, sizeof buf, "%.0f", *r);
  else
    std::snprintf(buf, sizeof buf, "%.17g", *r);
  params_[l.positional[0]] = buf;
  lets_.insert(l.positional[0]);
  return {};
}

core::Status ScenarioReader::onSweep(const Line& l) {
  if (l.positional.size() < 2) return makeError(l.where() + "sweep takes a param and its values");
  if (!params_.count(l.positional[0]) || lets_.count(l.positional[0]))
    return makeError(l.where() + "sweep of undeclared param '" + l.positional[0] +
                     "' (declare it with 'param')");
  sc_.sweeps.push_back({l.positional[0], {l.positional.begin() + 1, l.positional.end()}});
  return {};
}

core::Status ScenarioReader::onCamera(const Line& l) {
  if (auto st = checkKeys(
          l,
          {"mode", "width", "height", "hfov", "baseline", "noise", "depth_noise", "depth_max",
           "depth_float", "rate", "mount_height", "mount_forward", "camera_forward", "camera_up"},
          0);
      !st)
    return st;
  auto& c = sc_.camera;
  if (const std::string* m = find(l, "mode")) {
    if (*m != "stereo" && *m != "rgbd") return makeError(l.where() + "mode must be stereo or rgbd");
    c.rgbd = *m == "rgbd";
  }
  double w = c.width, h = c.height;
  for (auto st :
       {num(l, "width", w), num(l, "height", h), num(l, "hfov", c.hfov, false, kDeg),
        num(l, "baseline", c.baseline), num(l, "noise", c.noise),
        num(l, "depth_noise", c.depth_noise), num(l, "depth_max", c.depth_max),
        flag(l, "depth_float", c.depth_float), num(l, "rate", c.rate),
        num(l, "mount_height", c.mount.height), num(l, "mount_forward", c.mount.forward_offset),
        num(l, "camera_forward", c.mount.camera_forward), num(l, "camera_up", c.mount.camera_up)})
    if (!st) return st;
  if (!(w >= 0 && w <= 1e6 && h >= 0 && h <= 1e6)) {  // before the cast: beyond int is undefined
    char size[64];
    std::snprintf(size, sizeof size, "%.6gx%.6g", w, h);
    return makeError(l.where() + "image size " + size + " is out of range");
  }
  c.width = static_cast<int>(w);
  c.height = static_cast<int>(h);
  if (auto st = c.validate(); !st) return makeError(l.where() + st.message());
  return {};
}

core::Status ScenarioReader::onRobot(const Line& l) {
  if (auto st = checkKeys(l,
                          {"x", "y", "theta", "max_v", "max_omega", "max_accel", "max_alpha",
                           "radius", "odom_scale_error", "odom_noise", "pan", "tilt", "pan_speed",
                           "tilt_speed", "sonar_noise", "sonar_max"},
                          0);
      !st)
    return st;
  auto& r = sc_.robot;
  for (auto st :
       {num(l, "x", r.pose.x), num(l, "y", r.pose.y), num(l, "theta", r.pose.theta, false, kDeg),
        num(l, "max_v", r.limits.max_v), num(l, "max_omega", r.limits.max_omega),
        num(l, "max_accel", r.limits.max_accel), num(l, "max_alpha", r.limits.max_alpha),
        num(l, "radius", r.limits.radius), num(l, "odom_scale_error", r.odom_scale_error),
        num(l, "odom_noise", r.odom_noise), num(l, "pan", r.ptu.pan, false, kDeg),
        num(l, "tilt", r.ptu.tilt, false, kDeg), num(l, "pan_speed", r.ptu_speed.pan, false, kDeg),
        num(l, "tilt_speed", r.ptu_speed.tilt, false, kDeg), num(l, "sonar_noise", r.sonar_noise),
        num(l, "sonar_max", r.sonar_max)})
    if (!st) return st;
  if (auto st = core::PtuLimits{}.check(r.ptu); !st) return makeError(l.where() + st.message());
  return {};
}

core::Status ScenarioReader::onLight(const Line& l) {
  if (auto st = checkKeys(l, {"ambient", "directional", "azimuth", "elevation"}, 0); !st) return st;
  auto& g = sc_.light;
  for (auto st :
       {num(l, "ambient", g.ambient), num(l, "directional", g.directional),
        num(l, "azimuth", g.azimuth, false, kDeg), num(l, "elevation", g.elevation, false, kDeg)})
    if (!st) return st;
  return {};
}

core::Status ScenarioReader::onBrightness(const Line& l) {
  if (auto st = checkKeys(l, {"time", "factor", "ramp"}, 0); !st) return st;
  LightChange c;
  for (auto st :
       {num(l, "time", c.time, true), num(l, "factor", c.factor, true), num(l, "ramp", c.ramp)})
    if (!st) return st;
  if (c.factor <= 0 || c.ramp < 0)
    return makeError(l.where() + "brightness needs factor > 0 and ramp ≥ 0");
  sc_.light.changes.push_back(c);
  return {};
}

core::Status ScenarioReader::onSurface(const Line& l) {
  const std::string& k = l.keyword;
  if (auto st = checkKeys(l, plus(materialKeys(""), {"height"}), 0); !st) return st;
  Material& m = k == "floor" ? sc_.floor : sc_.ceiling;
  if (auto st = material(l, "", m); !st) return st;
  if (k == "ceiling") return num(l, "height", sc_.ceiling_height);
  return {};
}

core::Status ScenarioReader::onRoomOrWall(const Line& l) {
  const std::string& k = l.keyword;
  std::vector<std::string> keys =
      plus(materialKeys(""), {"x0", "y0", "x1", "y1", "height", "thickness"});
  if (auto st = checkKeys(l, keys, k == "wall" ? 1 : 0); !st) return st;
  WallSpec w;
  w.line = l.number;
  for (auto st :
       {num(l, "x0", w.a.x(), true), num(l, "y0", w.a.y(), true), num(l, "x1", w.b.x(), true),
        num(l, "y1", w.b.y(), true), num(l, "height", w.height), num(l, "thickness", w.thickness)})
    if (!st) return st;
  if (auto st = material(l, "", w.material); !st) return st;
  if (k == "wall") {
    auto n = name(l);
    if (!n) return n.error();
    w.name = *n;
    if ((w.a - w.b).norm() < 1e-3)
      return makeError(l.where() + "wall '" + w.name + "' has zero length");
    sc_.walls.push_back(w);
    return {};
  }
  const double x0 = std::min(w.a.x(), w.b.x()), x1 = std::max(w.a.x(), w.b.x());
  const double y0 = std::min(w.a.y(), w.b.y()), y1 = std::max(w.a.y(), w.b.y());
  if (x1 - x0 < 0.5 || y1 - y0 < 0.5) return makeError(l.where() + "room is smaller than 0.5 m");
  const double t = w.thickness / 2;
  const std::pair<const char*, std::array<double, 4>> sides[4] = {
      {"room-south", {x0 - t, y0, x1 + t, y0}},
      {"room-north", {x0 - t, y1, x1 + t, y1}},
      {"room-west", {x0, y0, x0, y1}},
      {"room-east", {x1, y0, x1, y1}}};
  for (const auto& [nm, c] : sides) {
    WallSpec s = w;
    s.name = nm;
    s.a = {c[0], c[1]};
    s.b = {c[2], c[3]};
    sc_.walls.push_back(s);
  }
  return {};
}

core::Status ScenarioReader::onBox(const Line& l) {
  const std::string& k = l.keyword;
  std::vector<std::string> keys = plus(materialKeys(""), {"x", "y", "yaw"});
  if (k == "box") keys = plus(keys, {"sx", "sy", "sz", "z0"});
  if (k == "door") keys = plus(keys, {"width", "height"});
  if (k == "coatstand") keys = plus(keys, {"height"});
  if (auto st = checkKeys(l, keys, 1); !st) return st;
  auto n = name(l);
  if (!n) return n.error();
  BoxSpec b;
  b.name = *n;
  b.kind = k;
  b.line = l.number;
  if (k == "door") {
    b.size = {0.05, 0.9, 2.05};
    b.material.color = {0.55f, 0.38f, 0.22f};
  }
  if (k == "coatstand") {
    b.size = {0.5, 0.5, 1.8};
    b.material.color = {0.3f, 0.2f, 0.12f};
  }
  for (auto st : {num(l, "x", b.center.x(), true), num(l, "y", b.center.y(), true),
                  num(l, "yaw", b.yaw, false, kDeg), num(l, "sx", b.size.x()),
                  num(l, "sy", b.size.y()), num(l, "sz", b.size.z()), num(l, "z0", b.z0),
                  num(l, "width", b.size.y()), num(l, "height", b.size.z())})
    if (!st) return st;
  if (auto st = material(l, "", b.material); !st) return st;
  if (b.size.minCoeff() <= 0) return makeError(l.where() + "'" + b.name + "' needs positive sizes");
  sc_.boxes.push_back(b);
  return {};
}

core::Status ScenarioReader::onAppearance(const Line& l) {
  auto n = name(l);
  if (!n) return n.error();
  if (l.positional.size() > 1)
    return makeError(l.where() + "unexpected word '" + l.positional[1] + "'");
  appearances_[*n] = l.kv;
  return {};
}

}  // namespace heed::robot::sim::detail
