// Reader of the .scn scenario format (resources/scenarios/README.md).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <array>
#include <set>
#include <sstream>

#include "core/io/bounded_file.h"
#include "robot/sim/scenario.h"
#include "robot/sim/scenario_expr.h"

namespace heed::robot::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr std::uint64_t kMaxScenarioBytes = 4u << 20;  // scenarios are kilobytes
constexpr long kMaxSweepRuns = 100000;  // far above the runs of any evaluation
using core::makeError;

struct Line {
  std::string file;
  int number = 0;
  std::string keyword;
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> kv;
  std::string where() const { return file + ":" + std::to_string(number) + ": "; }
};

std::string joinKeys(const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : " ") + k;
  return s;
}

bool segmentsIntersect(Eigen::Vector2d p, Eigen::Vector2d q, Eigen::Vector2d a, Eigen::Vector2d b) {
  auto cross = [](Eigen::Vector2d u, Eigen::Vector2d v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(q - p, a - p), d2 = cross(q - p, b - p);
  const double d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// Does segment p→q cross the rectangle (centre c, half sizes h, yaw)?
bool segmentHitsRect(Eigen::Vector2d p, Eigen::Vector2d q, Eigen::Vector2d c, Eigen::Vector2d h,
                     double yaw) {
  const double cs = std::cos(yaw), sn = std::sin(yaw);
  auto toLocal = [&](Eigen::Vector2d w) {
    Eigen::Vector2d d = w - c;
    return Eigen::Vector2d(cs * d.x() + sn * d.y(), -sn * d.x() + cs * d.y());
  };
  Eigen::Vector2d a = toLocal(p), b = toLocal(q);
  auto inside = [&](Eigen::Vector2d v) { return std::abs(v.x()) < h.x() && std::abs(v.y()) < h.y(); };
  if (inside(a) || inside(b)) return true;
  const Eigen::Vector2d corners[4] = {{-h.x(), -h.y()}, {h.x(), -h.y()}, {h.x(), h.y()}, {-h.x(), h.y()}};
  for (int i = 0; i < 4; ++i)
    if (segmentsIntersect(a, b, corners[i], corners[(i + 1) % 4])) return true;
  return false;
}

class ScenarioReader {
 public:
  ScenarioReader(std::string base_dir, const ScenarioParams& overrides)
      : base_dir_(std::move(base_dir)), overrides_(overrides) {
    reseed();
  }

  core::Status readText(const std::string& text, const std::string& file, int depth) {
    std::istringstream in(text);
    std::string raw;
    int number = 0;
    while (std::getline(in, raw)) {
      ++number;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      // '#' at the start or after a blank starts a comment; colours are written key=#rrggbb.
      std::string s;
      for (size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] == '#' && (i == 0 || std::isspace(static_cast<unsigned char>(raw[i - 1])))) break;
        s += raw[i];
      }
      auto substituted = substitute(s, file, number);
      if (!substituted) return substituted.error();
      Line line;
      line.file = file;
      line.number = number;
      std::istringstream words(*substituted);
      std::string w;
      while (words >> w) {
        if (line.keyword.empty()) { line.keyword = w; continue; }
        const auto eq = w.find('=');
        if (eq == std::string::npos) line.positional.push_back(w);
        else line.kv.emplace_back(w.substr(0, eq), w.substr(eq + 1));
      }
      if (line.keyword.empty()) continue;
      if (line.keyword == "include") {
        if (line.positional.size() != 1) return makeError(line.where() + "include takes one file name");
        if (depth > 4) return makeError(line.where() + "includes nest too deeply");
        auto path = resolve(line.positional[0], {""});
        if (path.empty())
          return makeError(line.where() + "included file '" + line.positional[0] + "' not found");
        auto text = core::readBoundedFile(path, kMaxScenarioBytes, "included scenario file");
        if (!text) return makeError(line.where() + text.message());
        if (auto st = readText(*text, fs::path(path).filename().string(), depth + 1); !st) return st;
        continue;
      }
      if (auto st = handle(line); !st) return st;
    }
    return {};
  }

  core::Result<Scenario> finish(const std::string& file) {
    sc_.file = file;
    sc_.params = params_;
    if (auto it = overrides_.find("seed"); it != overrides_.end()) {
      try { sc_.seed = std::stoull(it->second); }
      catch (...) { return makeError(file + ": seed override '" + it->second + "' is not a number"); }
    }
    for (const auto& [k, v] : overrides_)
      if (k != "seed" && !params_.count(k))
        return makeError(file + ": parameter '" + k + "' is not declared by the scenario (it declares: " +
                         declaredParams() + ")");
    if (sc_.name.empty()) return makeError(file + ": missing 'scenario NAME' line");
    for (const auto& p : sc_.people) {
      if (p.path.empty())
        return makeError(file + ":" + std::to_string(p.line) + ": person '" + p.name +
                         "' has no waypoints (give at least one 'waypoint' line after it)");
      if (auto st = checkPath(p, file); !st) return st.error();
    }
    if (auto st = sc_.camera.validate(); !st) return makeError(file + ": camera: " + st.message());
    if (auto st = sc_.robot.limits.validate(); !st) return makeError(file + ": robot: " + st.message());
    if (auto st = checkSweepRuns(file); !st) return st.error();
    return sc_;
  }

  // Sweeps multiply: a few lines can ask for more runs than any evaluation makes (and than
  // expandSweeps could hold). Refused before anything is expanded.
  core::Status checkSweepRuns(const std::string& file) const {
    double runs = 1;
    for (const auto& sw : sc_.sweeps) runs *= static_cast<double>(sw.values.size());
    if (runs > kMaxSweepRuns) {
      char n[32];
      std::snprintf(n, sizeof n, "%.4g", runs);
      return makeError(file + ": the sweeps ask for " + n + " runs; at most " +
                       std::to_string(kMaxSweepRuns) + " are allowed");
    }
    return {};
  }

 private:
  // rand() depends on the scenario seed (or the "seed" override) and the other overrides, so
  // run k of a sweep differs from run k+1 but repeats exactly.
  void reseed() {
    uint64_t s = sc_.seed;
    if (auto it = overrides_.find("seed"); it != overrides_.end()) {
      try { s = std::stoull(it->second); } catch (...) { s = 1; }
    }
    for (const auto& [a, b] : overrides_)
      if (a != "seed") s = (s * 1000003ULL) ^ std::hash<std::string>{}(a + "=" + b);
    rng_.seed(s);
  }

  std::string declaredParams() const {
    std::string s;
    for (const auto& [k, v] : params_) s += (s.empty() ? "" : " ") + k;
    return s.empty() ? "none" : s;
  }

  core::Result<std::string> substitute(const std::string& s, const std::string& file, int number) {
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
      if (s[i] == '$' && i + 1 < s.size() && s[i + 1] == '{') {
        const auto end = s.find('}', i);
        if (end == std::string::npos)
          return makeError(file + ":" + std::to_string(number) + ": '${' without '}'");
        const std::string name = s.substr(i + 2, end - i - 2);
        auto it = params_.find(name);
        if (it == params_.end())
          return makeError(file + ":" + std::to_string(number) + ": unknown param '" + name +
                           "' in ${...} (declare it with 'param " + name + " VALUE' first)");
        out += it->second;
        i = end;
      } else {
        out += s[i];
      }
    }
    return out;
  }

  std::string resolve(const std::string& name, const std::vector<std::string>& subdirs) const {
    fs::path p(name);
    if (p.is_absolute()) return fs::exists(p) ? p.string() : std::string();
    for (const auto& sub : subdirs) {
      fs::path c = fs::path(base_dir_) / sub / name;
      if (fs::exists(c)) return c.lexically_normal().string();
    }
    return {};
  }

  // --- key access --------------------------------------------------------------------
  core::Status checkKeys(const Line& l, const std::vector<std::string>& known, size_t max_positional) {
    for (const auto& [k, v] : l.kv)
      if (std::find(known.begin(), known.end(), k) == known.end())
        return makeError(l.where() + "unknown key '" + k + "' for '" + l.keyword + "' (known: " +
                         joinKeys(known) + ")");
    if (l.positional.size() > max_positional)
      return makeError(l.where() + "unexpected word '" + l.positional[max_positional] + "' for '" +
                       l.keyword + "' (values are written key=value)");
    return {};
  }
  static const std::string* find(const Line& l, const std::string& key) {
    for (const auto& [k, v] : l.kv)
      if (k == key) return &v;
    return nullptr;
  }
  core::Status num(const Line& l, const std::string& key, double& out, bool required = false,
                   double scale = 1.0) {
    const std::string* v = find(l, key);
    if (!v) {
      if (required) return makeError(l.where() + "'" + l.keyword + "' needs " + key + "=");
      return {};
    }
    auto r = evalExpression(*v, params_, rng_);
    if (!r) return makeError(l.where() + key + ": " + r.message());
    out = *r * scale;
    return {};
  }
  core::Status flag(const Line& l, const std::string& key, bool& out) {
    const std::string* v = find(l, key);
    if (!v) return {};
    if (*v == "yes" || *v == "true" || *v == "1" || *v == "on") out = true;
    else if (*v == "no" || *v == "false" || *v == "0" || *v == "off") out = false;
    else return makeError(l.where() + key + ": '" + *v + "' is not yes/no");
    return {};
  }
  core::Status colour(const Line& l, const std::string& key, Eigen::Vector3f& out) {
    const std::string* v = find(l, key);
    if (!v) return {};
    static const std::map<std::string, uint32_t> kNames = {
        {"white", 0xf0f0f0}, {"black", 0x181818}, {"grey", 0x808080}, {"gray", 0x808080},
        {"red", 0xb02020},   {"green", 0x2a8a3a}, {"blue", 0x2040a8},  {"yellow", 0xd8c030},
        {"orange", 0xe07020}, {"brown", 0x6a4525}, {"beige", 0xd0c0a0}, {"navy", 0x1a2550},
        {"purple", 0x6a2a8a}, {"pink", 0xe090b0},  {"cyan", 0x30a0b0},  {"darkgreen", 0x1f4a2a},
        {"blond", 0xb89a60},  {"darkbrown", 0x3a2515}};
    uint32_t rgb = 0;
    if (v->size() == 7 && (*v)[0] == '#') {
      try { rgb = static_cast<uint32_t>(std::stoul(v->substr(1), nullptr, 16)); }
      catch (...) { return makeError(l.where() + key + ": bad colour '" + *v + "'"); }
    } else if (auto it = kNames.find(*v); it != kNames.end()) {
      rgb = it->second;
    } else {
      return makeError(l.where() + key + ": unknown colour '" + *v + "' (use #rrggbb or a name)");
    }
    out = Eigen::Vector3f(((rgb >> 16) & 255) / 255.f, ((rgb >> 8) & 255) / 255.f, (rgb & 255) / 255.f);
    return {};
  }
  core::Status texture(const Line& l, const std::string& key, std::string& out,
                       const std::vector<std::string>& dirs) {
    const std::string* v = find(l, key);
    if (!v) return {};
    if (*v == "none") { out.clear(); return {}; }
    out = resolve(*v, dirs);
    if (out.empty()) {
      std::string looked;
      for (const auto& d : dirs) looked += (looked.empty() ? "" : ", ") + (d.empty() ? std::string(".") : d);
      return makeError(l.where() + key + ": file '" + *v + "' not found (looked next to the scenario in: " +
                       looked + ")");
    }
    return {};
  }
  core::Status material(const Line& l, const std::string& prefix, Material& m) {
    if (auto st = colour(l, prefix.empty() ? "color" : prefix, m.color); !st) return st;
    if (auto st = colour(l, prefix + (prefix.empty() ? "color2" : "2"), m.color2); !st) return st;
    if (auto st = texture(l, prefix + (prefix.empty() ? "texture" : "_texture"), m.texture,
                          {"", "../textures", "textures"}); !st)
      return st;
    if (!m.texture.empty()) m.pattern = Pattern::Texture;
    if (auto st = num(l, prefix.empty() ? "scale" : prefix + "_scale", m.texture_scale); !st) return st;
    if (m.texture_scale <= 0) return makeError(l.where() + "texture scale must be > 0");
    if (const std::string* p = find(l, prefix.empty() ? "pattern" : prefix + "_pattern")) {
      if (*p == "plain") m.pattern = Pattern::Plain;
      else if (*p == "stripes") m.pattern = Pattern::Stripes;
      else if (*p == "checks") m.pattern = Pattern::Checks;
      else return makeError(l.where() + "pattern '" + *p + "' is not plain, stripes or checks");
    }
    return {};
  }
  static std::vector<std::string> materialKeys(const std::string& prefix) {
    if (prefix.empty()) return {"color", "color2", "texture", "scale", "pattern"};
    return {prefix, prefix + "2", prefix + "_texture", prefix + "_scale", prefix + "_pattern"};
  }
  static std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  }
  core::Result<std::string> name(const Line& l) {
    if (l.positional.empty()) return makeError(l.where() + "'" + l.keyword + "' needs a name");
    return l.positional[0];
  }

  core::Status handle(const Line& l);
  core::Status handlePerson(const Line& l);
  core::Status handleWaypoint(const Line& l);
  core::Status checkPath(const PersonSpec& p, const std::string& file) const;

  std::string base_dir_;
  ScenarioParams overrides_;
  ScenarioParams params_;
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> appearances_;
  std::set<std::string> lets_;
  std::mt19937_64 rng_{1};
  Scenario sc_;
};

core::Status ScenarioReader::handle(const Line& l) {
  const std::string& k = l.keyword;
  auto rest = [&] {
    std::string s;
    for (const auto& w : l.positional) s += (s.empty() ? "" : " ") + w;
    return s;
  };
  if (k == "scenario") {
    if (l.positional.size() != 1) return makeError(l.where() + "scenario takes one name");
    sc_.name = l.positional[0];
    return {};
  }
  if (k == "experiment") { sc_.experiment = rest(); return {}; }
  if (k == "description") {
    sc_.description += (sc_.description.empty() ? "" : " ") + rest();
    for (const auto& [a, b] : l.kv) sc_.description += " " + a + "=" + b;
    return {};
  }
  if (k == "seed" || k == "duration") {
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
  if (k == "param") {
    if (l.positional.size() != 2 || !l.kv.empty())
      return makeError(l.where() + "param takes a name and a default value: param d 2.0");
    auto it = overrides_.find(l.positional[0]);
    params_[l.positional[0]] = it != overrides_.end() ? it->second : l.positional[1];
    return {};
  }
  if (k == "let") {
    // Evaluated once, here (a rand() in it is drawn once per run); not overridable.
    if (l.positional.size() != 2 || !l.kv.empty())
      return makeError(l.where() + "let takes a name and an expression: let angle rand(-60,60)");
    if (overrides_.count(l.positional[0]))
      return makeError(l.where() + "'" + l.positional[0] + "' is computed by 'let' and cannot be overridden");
    auto r = evalExpression(l.positional[1], params_, rng_);
    if (!r) return makeError(l.where() + l.positional[0] + ": " + r.message());
    char buf[64];
    if (*r == std::floor(*r) && std::abs(*r) < 1e15) std::snprintf(buf, sizeof buf, "%.0f", *r);
    else std::snprintf(buf, sizeof buf, "%.17g", *r);
    params_[l.positional[0]] = buf;
    lets_.insert(l.positional[0]);
    return {};
  }
  if (k == "sweep") {
    if (l.positional.size() < 2) return makeError(l.where() + "sweep takes a param and its values");
    if (!params_.count(l.positional[0]) || lets_.count(l.positional[0]))
      return makeError(l.where() + "sweep of undeclared param '" + l.positional[0] + "' (declare it with 'param')");
    sc_.sweeps.push_back({l.positional[0], {l.positional.begin() + 1, l.positional.end()}});
    return {};
  }
  if (k == "camera") {
    if (auto st = checkKeys(l, {"mode", "width", "height", "hfov", "baseline", "noise", "depth_noise",
                                "depth_max", "depth_float", "rate", "mount_height", "mount_forward",
                                "camera_forward", "camera_up"}, 0); !st)
      return st;
    auto& c = sc_.camera;
    if (const std::string* m = find(l, "mode")) {
      if (*m != "stereo" && *m != "rgbd") return makeError(l.where() + "mode must be stereo or rgbd");
      c.rgbd = *m == "rgbd";
    }
    double w = c.width, h = c.height;
    for (auto st : {num(l, "width", w), num(l, "height", h), num(l, "hfov", c.hfov, false, kDeg),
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
  if (k == "robot") {
    if (auto st = checkKeys(l, {"x", "y", "theta", "max_v", "max_omega", "max_accel", "max_alpha",
                                "radius", "odom_scale_error", "odom_noise", "pan", "tilt",
                                "pan_speed", "tilt_speed", "sonar_noise", "sonar_max"}, 0); !st)
      return st;
    auto& r = sc_.robot;
    for (auto st : {num(l, "x", r.pose.x), num(l, "y", r.pose.y), num(l, "theta", r.pose.theta, false, kDeg),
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
  if (k == "light") {
    if (auto st = checkKeys(l, {"ambient", "directional", "azimuth", "elevation"}, 0); !st) return st;
    auto& g = sc_.light;
    for (auto st : {num(l, "ambient", g.ambient), num(l, "directional", g.directional),
                    num(l, "azimuth", g.azimuth, false, kDeg), num(l, "elevation", g.elevation, false, kDeg)})
      if (!st) return st;
    return {};
  }
  if (k == "brightness") {
    if (auto st = checkKeys(l, {"time", "factor", "ramp"}, 0); !st) return st;
    LightChange c;
    for (auto st : {num(l, "time", c.time, true), num(l, "factor", c.factor, true), num(l, "ramp", c.ramp)})
      if (!st) return st;
    if (c.factor <= 0 || c.ramp < 0) return makeError(l.where() + "brightness needs factor > 0 and ramp ≥ 0");
    sc_.light.changes.push_back(c);
    return {};
  }
  if (k == "floor" || k == "ceiling") {
    if (auto st = checkKeys(l, plus(materialKeys(""), {"height"}), 0); !st) return st;
    Material& m = k == "floor" ? sc_.floor : sc_.ceiling;
    if (auto st = material(l, "", m); !st) return st;
    if (k == "ceiling") return num(l, "height", sc_.ceiling_height);
    return {};
  }
  if (k == "room" || k == "wall") {
    std::vector<std::string> keys = plus(materialKeys(""), {"x0", "y0", "x1", "y1", "height", "thickness"});
    if (auto st = checkKeys(l, keys, k == "wall" ? 1 : 0); !st) return st;
    WallSpec w;
    w.line = l.number;
    for (auto st : {num(l, "x0", w.a.x(), true), num(l, "y0", w.a.y(), true), num(l, "x1", w.b.x(), true),
                    num(l, "y1", w.b.y(), true), num(l, "height", w.height), num(l, "thickness", w.thickness)})
      if (!st) return st;
    if (auto st = material(l, "", w.material); !st) return st;
    if (k == "wall") {
      auto n = name(l);
      if (!n) return n.error();
      w.name = *n;
      if ((w.a - w.b).norm() < 1e-3) return makeError(l.where() + "wall '" + w.name + "' has zero length");
      sc_.walls.push_back(w);
      return {};
    }
    const double x0 = std::min(w.a.x(), w.b.x()), x1 = std::max(w.a.x(), w.b.x());
    const double y0 = std::min(w.a.y(), w.b.y()), y1 = std::max(w.a.y(), w.b.y());
    if (x1 - x0 < 0.5 || y1 - y0 < 0.5) return makeError(l.where() + "room is smaller than 0.5 m");
    const double t = w.thickness / 2;
    const std::pair<const char*, std::array<double, 4>> sides[4] = {
        {"room-south", {x0 - t, y0, x1 + t, y0}}, {"room-north", {x0 - t, y1, x1 + t, y1}},
        {"room-west", {x0, y0, x0, y1}}, {"room-east", {x1, y0, x1, y1}}};
    for (const auto& [nm, c] : sides) {
      WallSpec s = w;
      s.name = nm;
      s.a = {c[0], c[1]};
      s.b = {c[2], c[3]};
      sc_.walls.push_back(s);
    }
    return {};
  }
  if (k == "box" || k == "door" || k == "coatstand") {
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
    if (k == "door") { b.size = {0.05, 0.9, 2.05}; b.material.color = {0.55f, 0.38f, 0.22f}; }
    if (k == "coatstand") { b.size = {0.5, 0.5, 1.8}; b.material.color = {0.3f, 0.2f, 0.12f}; }
    for (auto st : {num(l, "x", b.center.x(), true), num(l, "y", b.center.y(), true),
                    num(l, "yaw", b.yaw, false, kDeg), num(l, "sx", b.size.x()), num(l, "sy", b.size.y()),
                    num(l, "sz", b.size.z()), num(l, "z0", b.z0), num(l, "width", b.size.y()),
                    num(l, "height", b.size.z())})
      if (!st) return st;
    if (auto st = material(l, "", b.material); !st) return st;
    if (b.size.minCoeff() <= 0) return makeError(l.where() + "'" + b.name + "' needs positive sizes");
    sc_.boxes.push_back(b);
    return {};
  }
  if (k == "appearance") {
    auto n = name(l);
    if (!n) return n.error();
    if (l.positional.size() > 1) return makeError(l.where() + "unexpected word '" + l.positional[1] + "'");
    appearances_[*n] = l.kv;
    return {};
  }
  if (k == "person") return handlePerson(l);
  if (k == "waypoint") return handleWaypoint(l);
  if (k == "end") return {};
  return makeError(l.where() + "unknown keyword '" + k + "'");
}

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
        return makeError(l.where() + "unknown appearance '" + one + "' (define it with 'appearance NAME ...' first)");
      for (const auto& kv : it->second) {
        auto same = std::find_if(l.kv.begin(), l.kv.end(), [&](auto& e) { return e.first == kv.first; });
        if (same != l.kv.end()) same->second = kv.second;
        else l.kv.push_back(kv);
      }
    }
    for (const auto& kv : line.kv) {
      if (kv.first == "appearance") continue;
      auto same = std::find_if(l.kv.begin(), l.kv.end(), [&](auto& e) { return e.first == kv.first; });
      if (same != l.kv.end()) same->second = kv.second;
      else l.kv.push_back(kv);
    }
  }
  std::vector<std::string> keys = {"height", "width", "face", "flip", "tint", "hair", "shoes", "x", "y",
                                   "start_time", "end_time", "facing", "loop", "interact", "look"};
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
  for (auto st : {num(l, "height", p.height), num(l, "width", p.width), num(l, "x", p.start.x(), true),
                  num(l, "y", p.start.y(), true), num(l, "start_time", p.start_time), num(l, "end_time", p.end_time),
                  num(l, "facing", p.start_facing, false, kDeg), flag(l, "flip", p.face_flip),
                  flag(l, "loop", p.loop), flag(l, "interact", p.interact), flag(l, "look", p.look_at_robot),
                  colour(l, "tint", p.face_tint), colour(l, "hair", p.hair), colour(l, "shoes", p.shoes),
                  material(l, "shirt", p.shirt), material(l, "pants", p.pants),
                  texture(l, "face", p.face, {"", "../faces", "faces"})})
    if (!st) return st;
  if (!(p.end_time > p.start_time))
    return makeError(l.where() + "person '" + p.name + "': end_time must come after start_time");
  if (p.height < 1.4 || p.height > 2.1)
    return makeError(l.where() + "person '" + p.name + "' height " + std::to_string(p.height) +
                     " m is outside 1.4 … 2.1 m");
  if (p.width < 0.7 || p.width > 1.4) return makeError(l.where() + "width (build factor) must be in 0.7 … 1.4");
  if (p.face.empty())
    return makeError(l.where() + "person '" + p.name + "' needs face=PHOTO (e.g. face=astronaut_face.png)");
  sc_.people.push_back(p);
  return {};
}

core::Status ScenarioReader::handleWaypoint(const Line& l) {
  if (sc_.people.empty()) return makeError(l.where() + "waypoint before any 'person' line");
  if (auto st = checkKeys(l, {"x", "y", "speed", "pause", "face", "look", "interact"}, 0); !st) return st;
  Waypoint w;
  w.line = l.number;
  for (auto st : {num(l, "x", w.pos.x(), true), num(l, "y", w.pos.y(), true), num(l, "speed", w.speed),
                  num(l, "pause", w.pause)})
    if (!st) return st;
  if (w.speed <= 0 || w.speed > 3) return makeError(l.where() + "speed must be in (0, 3] m/s");
  if (w.pause < 0) return makeError(l.where() + "pause must be ≥ 0 s");
  PersonSpec& p = sc_.people.back();
  const Waypoint* prev = p.path.empty() ? nullptr : &p.path.back();
  w.look_at_robot = prev ? prev->look_at_robot : p.look_at_robot;
  if (const std::string* f = find(l, "face")) {
    if (*f == "path") w.facing = Facing::Path;
    else if (*f == "robot") w.facing = Facing::Robot;
    else if (*f == "away") w.facing = Facing::Away;
    else {
      w.facing = Facing::Angle;
      auto r = evalExpression(*f, params_, rng_);
      if (!r) return makeError(l.where() + "face: must be path, robot, away or an angle in degrees (" + r.message() + ")");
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
        return makeError(file + ":" + std::to_string(pts[i].second) + ": path of person '" + p.name +
                         "' from " + fmt(a) + " to " + fmt(b) + " goes through wall '" + w.name +
                         "' (line " + std::to_string(w.line) + ")");
    }
    for (const auto& o : sc_.boxes) {
      if (o.kind == "door" || o.z0 > 1.0) continue;
      if (segmentHitsRect(a, b, o.center, o.size.head<2>() / 2, o.yaw))
        return makeError(file + ":" + std::to_string(pts[i].second) + ": path of person '" + p.name +
                         "' from " + fmt(a) + " to " + fmt(b) + " goes through " + o.kind + " '" + o.name +
                         "' (line " + std::to_string(o.line) + ")");
    }
  }
  return {};
}

}  // namespace

core::Status CameraSpec::validate() const {
  if (width < 16 || height < 16 || width > 4096 || height > 4096)
    return makeError("image size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range");
  if (!(hfov > 10 * kDeg && hfov < 170 * kDeg)) return makeError("hfov must be between 10 and 170 degrees");
  if (!(baseline > 0 && baseline < 2)) return makeError("baseline must be in (0, 2) m");
  if (!(noise >= 0 && noise < 64)) return makeError("noise must be in [0, 64) grey levels");
  if (!(depth_noise >= 0) || !(depth_max > 0.5)) return makeError("depth_noise ≥ 0 and depth_max > 0.5 m needed");
  if (!(rate > 0 && rate <= 200)) return makeError("rate must be in (0, 200] Hz");
  return mount.validate();
}

core::Result<Scenario> parseScenario(const std::string& text, const std::string& file,
                                     const std::string& base_dir, const ScenarioParams& overrides) {
  ScenarioReader reader(base_dir, overrides);
  if (auto st = reader.readText(text, file, 0); !st) return st.error();
  return reader.finish(file);
}

core::Result<Scenario> loadScenario(const std::string& path, const ScenarioParams& overrides) {
  auto text = core::readBoundedFile(path, kMaxScenarioBytes, "scenario file");
  if (!text) return text.error();
  const fs::path p(path);
  return parseScenario(*text, p.filename().string(), p.parent_path().string(), overrides);
}

std::vector<ScenarioParams> expandSweeps(const Scenario& scenario) {
  std::vector<ScenarioParams> out{{}};
  for (const auto& s : scenario.sweeps) {
    std::vector<ScenarioParams> next;
    for (const auto& base : out)
      for (const auto& v : s.values) {
        ScenarioParams p = base;
        p[s.param] = v;
        next.push_back(p);
      }
    out = std::move(next);
  }
  return out;
}

}  // namespace heed::robot::sim
