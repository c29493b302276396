// The scenario reader's framework: lines, includes, parameters, the keyword table and the
// typed access to key=value pairs every handler uses.
#include "robot/sim/scenario_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>

#include "core/common/path_exists.h"
#include "core/io/bounded_file.h"
#include "robot/sim/scenario_expr.h"

namespace heed::robot::sim::detail {
namespace {

namespace fs = std::filesystem;
using core::makeError;

bool parseSeed(const std::string& text, std::uint64_t& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty();
}

std::string joinKeys(const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : " ") + k;
  return s;
}

}  // namespace

core::Status ScenarioReader::handle(const Line& l) {
  static const std::map<std::string, Handler> kHandlers = {
      {"scenario", &ScenarioReader::onScenario},
      {"experiment", &ScenarioReader::onExperiment},
      {"description", &ScenarioReader::onDescription},
      {"seed", &ScenarioReader::onSeedOrDuration},
      {"duration", &ScenarioReader::onSeedOrDuration},
      {"param", &ScenarioReader::onParam},
      {"let", &ScenarioReader::onLet},
      {"sweep", &ScenarioReader::onSweep},
      {"camera", &ScenarioReader::onCamera},
      {"robot", &ScenarioReader::onRobot},
      {"light", &ScenarioReader::onLight},
      {"brightness", &ScenarioReader::onBrightness},
      {"floor", &ScenarioReader::onSurface},
      {"ceiling", &ScenarioReader::onSurface},
      {"room", &ScenarioReader::onRoomOrWall},
      {"wall", &ScenarioReader::onRoomOrWall},
      {"box", &ScenarioReader::onBox},
      {"door", &ScenarioReader::onBox},
      {"coatstand", &ScenarioReader::onBox},
      {"appearance", &ScenarioReader::onAppearance},
      {"person", &ScenarioReader::handlePerson},
      {"waypoint", &ScenarioReader::handleWaypoint},
  };
  if (l.keyword == "end") return {};
  const auto it = kHandlers.find(l.keyword);
  if (it == kHandlers.end()) return makeError(l.where() + "unknown keyword '" + l.keyword + "'");
  return (this->*(it->second))(l);
}

std::string ScenarioReader::restOf(const Line& l) {
  std::string s;
  for (const auto& w : l.positional) s += (s.empty() ? "" : " ") + w;
  return s;
}

core::Status ScenarioReader::readText(const std::string& text, const std::string& file, int depth) {
  std::istringstream in(text);
  std::string raw;
  int number = 0;
  while (std::getline(in, raw)) {
    auto line = splitLine(raw, file, ++number);
    if (!line) return line.error();
    if (line->keyword.empty()) continue;
    if (auto st = line->keyword == "include" ? include(*line, depth) : handle(*line); !st)
      return st;
  }
  return {};
}

// One line: comment cut, ${params} substituted, split into keyword, words and key=value.
core::Result<Line> ScenarioReader::splitLine(const std::string& raw_line, const std::string& file,
                                             int number) {
  std::string raw = raw_line;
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
    if (line.keyword.empty()) {
      line.keyword = w;
      continue;
    }
    const auto eq = w.find('=');
    if (eq == std::string::npos)
      line.positional.push_back(w);
    else
      line.kv.emplace_back(w.substr(0, eq), w.substr(eq + 1));
  }
  return line;
}

core::Status ScenarioReader::include(const Line& line, int depth) {
  if (line.positional.size() != 1) return makeError(line.where() + "include takes one file name");
  if (depth > 4) return makeError(line.where() + "includes nest too deeply");
  auto path = resolve(line.positional[0], {""});
  if (path.empty())
    return makeError(line.where() + "included file '" + line.positional[0] + "' not found");
  auto text = core::readBoundedFile(path, kMaxScenarioBytes, "included scenario file");
  if (!text) return makeError(line.where() + text.message());
  return readText(*text, fs::path(path).filename().string(), depth + 1);
}

core::Result<Scenario> ScenarioReader::finish(const std::string& file) {
  sc_.file = file;
  sc_.params = params_;
  if (auto it = overrides_.find("seed"); it != overrides_.end()) {
    if (!parseSeed(it->second, sc_.seed))
      return makeError(file + ": seed override '" + it->second + "' is not a whole number ≥ 0");
  }
  for (const auto& [k, v] : overrides_)
    if (k != "seed" && !params_.count(k))
      return makeError(file + ": parameter '" + k +
                       "' is not declared by the scenario (it declares: " + declaredParams() + ")");
  if (sc_.name.empty()) return makeError(file + ": missing 'scenario NAME' line");
  for (const auto& p : sc_.people) {
    if (p.path.empty())
      return makeError(file + ":" + std::to_string(p.line) + ": person '" + p.name +
                       "' has no waypoints (give at least one 'waypoint' line after it)");
    if (auto st = checkPath(p, file); !st) return st.error();
  }
  if (auto st = sc_.camera.validate(); !st) return makeError(file + ": camera: " + st.message());
  if (auto st = sc_.robot.limits.validate(); !st)
    return makeError(file + ": robot: " + st.message());
  if (auto st = checkSweepRuns(file); !st) return st.error();
  return sc_;
}

// Sweeps multiply: a few lines can ask for more runs than any evaluation makes (and than
// expandSweeps could hold). Refused before anything is expanded.
core::Status ScenarioReader::checkSweepRuns(const std::string& file) const {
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

// rand() depends on the scenario seed (or the "seed" override) and the other overrides, so
// run k of a sweep differs from run k+1 but repeats exactly.
void ScenarioReader::reseed() {
  uint64_t s = sc_.seed;
  if (auto it = overrides_.find("seed"); it != overrides_.end()) {
    if (!parseSeed(it->second, s)) s = 1;  // finish() reports the bad override
  }
  for (const auto& [a, b] : overrides_)
    if (a != "seed") s = (s * 1000003ULL) ^ std::hash<std::string>{}(a + "=" + b);
  rng_.seed(s);
}

std::string ScenarioReader::declaredParams() const {
  std::string s;
  for (const auto& [k, v] : params_) s += (s.empty() ? "" : " ") + k;
  return s.empty() ? "none" : s;
}

core::Result<std::string> ScenarioReader::substitute(const std::string& s, const std::string& file,
                                                     int number) {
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

std::string ScenarioReader::resolve(const std::string& name,
                                    const std::vector<std::string>& subdirs) const {
  fs::path p(name);
  if (p.is_absolute()) return core::pathExists(p) ? p.string() : std::string();
  for (const auto& sub : subdirs) {
    fs::path c = fs::path(base_dir_) / sub / name;
    if (core::pathExists(c)) return c.lexically_normal().string();
  }
  return {};
}

// --- key access --------------------------------------------------------------------
core::Status ScenarioReader::checkKeys(const Line& l, const std::vector<std::string>& known,
                                       size_t max_positional) {
  for (const auto& [k, v] : l.kv)
    if (std::find(known.begin(), known.end(), k) == known.end())
      return makeError(l.where() + "unknown key '" + k + "' for '" + l.keyword +
                       "' (known: " + joinKeys(known) + ")");
  if (l.positional.size() > max_positional)
    return makeError(l.where() + "unexpected word '" + l.positional[max_positional] + "' for '" +
                     l.keyword + "' (values are written key=value)");
  return {};
}

const std::string* ScenarioReader::find(const Line& l, const std::string& key) {
  for (const auto& [k, v] : l.kv)
    if (k == key) return &v;
  return nullptr;
}

core::Status ScenarioReader::num(const Line& l, const std::string& key, double& out, bool required,
                                 double scale) {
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

core::Status ScenarioReader::flag(const Line& l, const std::string& key, bool& out) {
  const std::string* v = find(l, key);
  if (!v) return {};
  if (*v == "yes" || *v == "true" || *v == "1" || *v == "on")
    out = true;
  else if (*v == "no" || *v == "false" || *v == "0" || *v == "off")
    out = false;
  else
    return makeError(l.where() + key + ": '" + *v + "' is not yes/no");
  return {};
}

core::Status ScenarioReader::colour(const Line& l, const std::string& key, Eigen::Vector3f& out) {
  const std::string* v = find(l, key);
  if (!v) return {};
  static const std::map<std::string, uint32_t> kNames = {
      {"white", 0xf0f0f0},  {"black", 0x181818},    {"grey", 0x808080},  {"gray", 0x808080},
      {"red", 0xb02020},    {"green", 0x2a8a3a},    {"blue", 0x2040a8},  {"yellow", 0xd8c030},
      {"orange", 0xe07020}, {"brown", 0x6a4525},    {"beige", 0xd0c0a0}, {"navy", 0x1a2550},
      {"purple", 0x6a2a8a}, {"pink", 0xe090b0},     {"cyan", 0x30a0b0},  {"darkgreen", 0x1f4a2a},
      {"blond", 0xb89a60},  {"darkbrown", 0x3a2515}};
  uint32_t rgb = 0;
  if (v->size() == 7 && (*v)[0] == '#') {
    const char* end = v->data() + v->size();
    const auto [ptr, ec] = std::from_chars(v->data() + 1, end, rgb, 16);
    if (ec != std::errc() || ptr != end)
      return makeError(l.where() + key + ": bad colour '" + *v + "'");
  } else if (auto it = kNames.find(*v); it != kNames.end()) {
    rgb = it->second;
  } else {
    return makeError(l.where() + key + ": unknown colour '" + *v + "' (use #rrggbb or a name)");
  }
  out =
      Eigen::Vector3f(((rgb >> 16) & 255) / 255.f, ((rgb >> 8) & 255) / 255.f, (rgb & 255) / 255.f);
  return {};
}

core::Status ScenarioReader::texture(const Line& l, const std::string& key, std::string& out,
                                     const std::vector<std::string>& dirs) {
  const std::string* v = find(l, key);
  if (!v) return {};
  if (*v == "none") {
    out.clear();
    return {};
  }
  out = resolve(*v, dirs);
  if (out.empty()) {
    std::string looked;
    for (const auto& d : dirs)
      looked += (looked.empty() ? "" : ", ") + (d.empty() ? std::string(".") : d);
    return makeError(l.where() + key + ": file '" + *v +
                     "' not found (looked next to the scenario in: " + looked + ")");
  }
  return {};
}

core::Status ScenarioReader::material(const Line& l, const std::string& prefix, Material& m) {
  if (auto st = colour(l, prefix.empty() ? "color" : prefix, m.color); !st) return st;
  if (auto st = colour(l, prefix + (prefix.empty() ? "color2" : "2"), m.color2); !st) return st;
  if (auto st = texture(l, prefix + (prefix.empty() ? "texture" : "_texture"), m.texture,
                        {"", "../textures", "textures"});
      !st)
    return st;
  if (!m.texture.empty()) m.pattern = Pattern::Texture;
  if (auto st = num(l, prefix.empty() ? "scale" : prefix + "_scale", m.texture_scale); !st)
    return st;
  if (m.texture_scale <= 0) return makeError(l.where() + "texture scale must be > 0");
  if (const std::string* p = find(l, prefix.empty() ? "pattern" : prefix + "_pattern")) {
    if (*p == "plain")
      m.pattern = Pattern::Plain;
    else if (*p == "stripes")
      m.pattern = Pattern::Stripes;
    else if (*p == "checks")
      m.pattern = Pattern::Checks;
    else
      return makeError(l.where() + "pattern '" + *p + "' is not plain, stripes or checks");
  }
  return {};
}

std::vector<std::string> ScenarioReader::materialKeys(const std::string& prefix) {
  if (prefix.empty()) return {"color", "color2", "texture", "scale", "pattern"};
  return {prefix, prefix + "2", prefix + "_texture", prefix + "_scale", prefix + "_pattern"};
}

std::vector<std::string> ScenarioReader::plus(std::vector<std::string> a,
                                              const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

core::Result<std::string> ScenarioReader::name(const Line& l) {
  if (l.positional.empty()) return makeError(l.where() + "'" + l.keyword + "' needs a name");
  return l.positional[0];
}

}  // namespace heed::robot::sim::detail
