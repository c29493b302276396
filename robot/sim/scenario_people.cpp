// The people of a scenario: 'person' (with appearances merged in), its 'waypoint's, and the
// check that no path goes through a wall or a box.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "robot/sim/plane_geometry.h"
#include "robot/sim/scenario_expr.h"
#include "robot/sim/scenario_reader.h"

namespace heed::robot::sim::detail {

using core::makeError;

namespace {
// Sets key = value on the line: replaces the key's value, or appends the pair.
template <typename KeyValue>
void setKey(Line& l, const KeyValue& kv) {
  auto same = std::find_if(l.kv.begin(), l.kv.end(), [&](auto& e) { return e.first == kv.first; });
  if (same != l.kv.end())
    same->second = kv.second;
  else
    l.kv.push_back(kv);
}
}  // namespace

core::Status ScenarioReader::handlePerson(const Line& line) {
  Line l = line;
  // An appearance's keys come first; the person's own keys override them.
  // appearance=a+b merges several (later ones win).
  if (const std::string* a = find(line, "appearance")) {
    l.kv.clear();
    std::stringstream names(*a);
    std::string one;
    while (std::getline(names, one, '+')) {
      auto it = appearances_.find(one);
      if (it == appearances_.end())
        return makeError(l.where() + "unknown appearance '" + one +
                         "' (define it with 'appearance NAME ...' first)");
      for (const auto& kv : it->second) setKey(l, kv);
    }
    for (const auto& kv : line.kv)
      if (kv.first != "appearance") setKey(l, kv);
  }
  std::vector<std::string> keys = {"height",   "width",  "face", "flip",     "tint",
                                   "hair",     "shoes",  "x",    "y",        "start_time",
                                   "end_time", "facing", "loop", "interact", "look"};
  keys = plus(plus(keys, materialKeys("shirt")), materialKeys("pants"));
  if (auto st = checkKeys(l, keys, 1); !st) return st;
  auto n = name(l);
  if (!n) return n.error();
  for (const auto& p : sc_.people)
    if (p.name == *n) return makeError(l.where() + "person '" + *n + "' is defined twice");
  PersonSpec p;
  p.name = *n;
  p.line = l.number;
  p.shirt.color = {0.2f, 0.3f, 0.6f};
  p.pants.color = {0.15f, 0.15f, 0.2f};
  for (auto st :
       {num(l, "height", p.height), num(l, "width", p.width), num(l, "x", p.start.x(), true),
        num(l, "y", p.start.y(), true), num(l, "start_time", p.start_time),
        num(l, "end_time", p.end_time), num(l, "facing", p.start_facing, false, kDeg),
        flag(l, "flip", p.face_flip), flag(l, "loop", p.loop), flag(l, "interact", p.interact),
        flag(l, "look", p.look_at_robot), colour(l, "tint", p.face_tint), colour(l, "hair", p.hair),
        colour(l, "shoes", p.shoes), material(l, "shirt", p.shirt), material(l, "pants", p.pants),
        texture(l, "face", p.face, {"", "../faces", "faces"})})
    if (!st) return st;
  if (!(p.end_time > p.start_time))
    return makeError(l.where() + "person '" + p.name + "': end_time must come after start_time");
  if (p.height < 1.4 || p.height > 2.1)
    return makeError(l.where() + "person '" + p.name + "' height " + std::to_string(p.height) +
                     " m is outside 1.4 … 2.1 m");
  if (p.width < 0.7 || p.width > 1.4)
    return makeError(l.where() + "width (build factor) must be in 0.7 … 1.4");
  if (p.face.empty())
    return makeError(l.where() + "person '" + p.name +
                     "' needs face=PHOTO (e.g. face=astronaut_face.png)");
  sc_.people.push_back(p);
  return {};
}

core::Status ScenarioReader::handleWaypoint(const Line& l) {
  if (sc_.people.empty()) return makeError(l.where() + "waypoint before any 'person' line");
  if (auto st = checkKeys(l, {"x", "y", "speed", "pause", "face", "look", "interact"}, 0); !st)
    return st;
  Waypoint w;
  w.line = l.number;
  for (auto st : {num(l, "x", w.pos.x(), true), num(l, "y", w.pos.y(), true),
                  num(l, "speed", w.speed), num(l, "pause", w.pause)})
    if (!st) return st;
  if (w.speed <= 0 || w.speed > 3) return makeError(l.where() + "speed must be in (0, 3] m/s");
  if (w.pause < 0) return makeError(l.where() + "pause must be ≥ 0 s");
  PersonSpec& p = sc_.people.back();
  const Waypoint* prev = p.path.empty() ? nullptr : &p.path.back();
  w.look_at_robot = prev ? prev->look_at_robot : p.look_at_robot;
  if (const std::string* f = find(l, "face")) {
    if (*f == "path")
      w.facing = Facing::Path;
    else if (*f == "robot")
      w.facing = Facing::Robot;
    else if (*f == "away")
      w.facing = Facing::Away;
    else {
      w.facing = Facing::Angle;
      auto r = evalExpression(*f, params_, rng_);
      if (!r)
        return makeError(l.where() + "face: must be path, robot, away or an angle in degrees (" +
                         r.message() + ")");
      w.facing_angle = *r * kDeg;
    }
  }
  if (auto st = flag(l, "look", w.look_at_robot); !st) return st;
  if (const std::string* i = find(l, "interact")) {
    bool b = false;
    if (auto st = flag(l, "interact", b); !st) return st;
    (void)i;
    w.interact = b ? 1 : 0;
  }
  p.path.push_back(w);
  return {};
}

core::Status ScenarioReader::checkPath(const PersonSpec& p, const std::string& file) const {
  std::vector<std::pair<Eigen::Vector2d, int>> pts{{p.start, p.line}};
  for (const auto& w : p.path) pts.emplace_back(w.pos, w.line);
  if (p.loop && p.path.size() > 1) pts.emplace_back(p.path.front().pos, p.path.front().line);
  auto fmt = [](Eigen::Vector2d v) {
    char b[64];
    std::snprintf(b, sizeof b, "(%.2f, %.2f)", v.x(), v.y());
    return std::string(b);
  };
  for (size_t i = 1; i < pts.size(); ++i) {
    const auto a = pts[i - 1].first, b = pts[i].first;
    for (const auto& w : sc_.walls) {
      const Eigen::Vector2d d = w.b - w.a;
      const Eigen::Vector2d c = (w.a + w.b) / 2;
      if (segmentHitsRect(a, b, c, {d.norm() / 2, w.thickness / 2}, std::atan2(d.y(), d.x())))
        return makeError(file + ":" + std::to_string(pts[i].second) + ": path of person '" +
                         p.name + "' from " + fmt(a) + " to " + fmt(b) + " goes through wall '" +
                         w.name + "' (line " + std::to_string(w.line) + ")");
    }
    for (const auto& o : sc_.boxes) {
      if (o.kind == "door" || o.z0 > 1.0) continue;
      if (segmentHitsRect(a, b, o.center, o.size.head<2>() / 2, o.yaw))
        return makeError(file + ":" + std::to_string(pts[i].second) + ": path of person '" +
                         p.name + "' from " + fmt(a) + " to " + fmt(b) + " goes through " + o.kind +
                         " '" + o.name + "' (line " + std::to_string(o.line) + ")");
    }
  }
  return {};
}

}  // namespace heed::robot::sim::detail

namespace heed::robot::sim {

double PeopleDelay::in(const Scenario& scenario) const {
  const double frames =
      camera_frames > 0 && scenario.camera.rate > 0 ? camera_frames / scenario.camera.rate : 0.0;
  return std::max(0.0, seconds) + frames;
}

void delayPeople(Scenario& scenario, double seconds) {
  for (auto& p : scenario.people) {
    p.start_time += seconds;
    p.end_time += seconds;
  }
  scenario.duration += seconds;
}

}  // namespace heed::robot::sim
