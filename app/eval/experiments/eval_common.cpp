#include "app/eval/experiments/eval_common.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

#include <time.h>

#include "core/pipeline/perception_pipeline.h"
#include "net/record/session_recorder.h"

namespace heed::app::eval {

namespace fs = std::filesystem;

namespace {
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}
}  // namespace
using core::makeError;
using robot::sim::ScenarioParams;

bool parseNumber(const std::string& text, double& out) {
  try {
    size_t n = 0;
    out = std::stod(text, &n);
    return n == text.size() && std::isfinite(out);
  } catch (...) {
    return false;
  }
}

core::Result<bool> parseSharedRunOption(const std::vector<std::string>& args, size_t& i,
                                        RunSettings& settings, bool& json) {
  const std::string& a = args[i];
  std::string v;
  auto value = [&] {
    if (i + 1 >= args.size()) return false;
    v = args[++i];
    return true;
  };
  double x = 0;
  auto whole = [&](double lo, double hi) {
    return value() && parseNumber(v, x) && x >= lo && x <= hi && x == std::floor(x);
  };
  if (a == "--json") {
    json = true;
  } else if (a == "--quick") {
    settings.quick = true;
  } else if (a == "--verbose") {
    settings.verbose = true;
  } else if (a == "--jobs") {
    if (!whole(1, 64)) return makeError("--jobs needs a whole number of threads in 1…64");
    settings.jobs = static_cast<int>(x);
  } else if (a == "--seed") {
    if (!whole(1, 1.8e19)) return makeError("--seed needs a positive whole number");
    settings.seed = static_cast<uint64_t>(x);
  } else if (a == "--seconds") {
    if (!value() || !parseNumber(v, x) || x <= 0)
      return makeError("--seconds needs a positive number of seconds");
    settings.seconds = x;
  } else if (a == "--set") {
    if (!value() || v.find('=') == std::string::npos || v.front() == '=')
      return makeError("--set needs NAME=VALUE, e.g. --set d=2.5");
    settings.set[v.substr(0, v.find('='))] = v.substr(v.find('=') + 1);
  } else {
    return false;
  }
  return true;
}

core::Result<std::vector<std::pair<std::string, robot::sim::Scenario>>> loadScenarios(
    const std::vector<std::string>& names, const robot::sim::ScenarioParams& set) {
  std::vector<std::pair<std::string, robot::sim::Scenario>> loaded;
  for (const auto& n : names) {
    auto path = resolveScenario(n);
    if (!path) return path.error();
    auto sc = robot::sim::loadScenario(*path, set);
    if (!sc) return sc.error();
    loaded.emplace_back(*path, std::move(*sc));
  }
  return loaded;
}

core::Result<std::string> resolveScenario(const std::string& arg) {
  std::error_code ec;
  if (fs::is_regular_file(arg, ec)) return arg;
  const fs::path dir = fs::path(HEED_RESOURCES_DIR) / "scenarios";
  for (const std::string& name : {arg, arg + ".scn"}) {
    const fs::path p = dir / name;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  std::string known;
  if (fs::is_directory(dir, ec))
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".scn") known += (known.empty() ? "" : ", ") + e.path().stem().string();
  return makeError("scenario '" + arg + "' is neither a file nor one of the shipped scenarios (" +
                   (known.empty() ? std::string("none found in ") + dir.string() : known) + ")");
}

std::vector<ScenarioParams> plannedRuns(const robot::sim::Scenario& scenario,
                                        const RunSettings& settings) {
  std::vector<ScenarioParams> out{settings.set};
  bool first = true;
  for (const auto& sweep : scenario.sweeps) {
    if (settings.set.count(sweep.param) || sweep.values.empty()) continue;
    std::vector<std::string> values = sweep.values;
    if (settings.quick) {
      if (first && values.size() > 1) values = {values.front(), values.back()};
      else values = {values.front()};
    }
    first = false;
    std::vector<ScenarioParams> next;
    for (const auto& base : out)
      for (const auto& v : values) {
        ScenarioParams p = base;
        p[sweep.param] = v;
        next.push_back(std::move(p));
      }
    out = std::move(next);
  }
  return out;
}

core::PerceptionOptions perceptionOptionsFor(const robot::sim::Scenario& scenario,
                                             const RunSettings& settings) {
  core::PerceptionOptions o;
  o.mount = scenario.camera.mount;
  const core::StereoCalibration calib = robot::sim::SimWorld::stereoCalibration(scenario.camera);
  // Disparity search wide enough for someone 0.6 m from the camera.
  const double d_max = calib.left.fx * calib.baseline / 0.6;
  const int needed = static_cast<int>(std::ceil(d_max / 16.0)) * 16;
  o.stereo.num_disparities = std::max(o.stereo.num_disparities, std::min(needed, 256));
  // Table II scores the face detector on every frame, so the cascade must run on every frame
  // (a confirmed person is otherwise re-checked only every face_recheck_interval).
  if (scenario.experiment == "table2") o.face_recheck_interval = 0;
  auto& lk = o.candidates.likelihood;
  if (settings.mu_o > 0) lk.mu_o = settings.mu_o;
  if (settings.sigma_o > 0) lk.sigma_o = settings.sigma_o;
  if (settings.theta_min > 0) o.candidates.theta_min = settings.theta_min;
  return o;
}

core::Result<RunOutcome> simulateRun(const std::string& path, const ScenarioParams& params,
                                     const RunSettings& settings, const RunHooks& hooks, int stride,
                                     double quick_seconds, net::SessionRecorder* recorder,
                                     const core::PerceptionOptions* options) {
  auto world_r = robot::sim::SimWorld::load(path, params, settings.seed);
  if (!world_r) return world_r.error();
  robot::sim::SimWorld& world = **world_r;
  const auto& sc = world.scenario();
  auto pipe_r = core::PerceptionPipeline::create(options ? *options : perceptionOptionsFor(sc, settings));
  if (!pipe_r) return makeError("perception: " + pipe_r.message());
  core::PerceptionPipeline& pipeline = *pipe_r;

  double end = sc.duration;
  if (settings.seconds > 0) end = std::min(end, settings.seconds);
  if (settings.quick) end = std::min(end, quick_seconds);
  const double dt = std::max(1, stride) / sc.camera.rate;

  if (!recorder && settings.recorder && settings.record_taken && !settings.record_taken->exchange(true))
    recorder = settings.recorder.get();

  RunOutcome out;
  core::PerceptionResult result;
  long index = 0;
  while (world.time() < end - 1e-9) {
    if (hooks.before) hooks.before(world, world.truth());
    auto rendered = world.render();
    if (!rendered) return makeError("render at t = " + fixed(world.time(), 2) + " s: " + rendered.message());
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = threadCpuMs();
    if (auto st = pipeline.process(rendered->frame, result); !st)
      return makeError("perception at t = " + fixed(world.time(), 2) + " s: " + st.message());
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const double cpu_ms = threadCpuMs() - cpu0;
    if (recorder) {
      // An offline run may wait for the recorder rather than drop frames.
      for (int i = 0; i < 2000 && !recorder->writeSensorFrame(rendered->frame); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      for (int i = 0; i < 2000 && !recorder->writePerception(result); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ++out.frames;
    bool go_on = true;
    if (hooks.after) {
      FrameContext ctx{rendered->truth, rendered->frame, result, world, index, ms, cpu_ms};
      go_on = hooks.after(ctx);
    }
    ++index;
    if (!go_on) break;
    world.step(dt);
  }
  out.sim_seconds = world.time();
  return out;
}

core::PtuAngles fixateAngles(const robot::sim::Scenario& scenario, const robot::sim::PersonTruth& p) {
  const auto& m = scenario.camera.mount;
  const Eigen::Vector2d rel = p.pos_base - Eigen::Vector2d(m.forward_offset, m.lateral_offset);
  const double d = std::max(0.3, rel.norm());
  core::PtuAngles a;
  a.pan = std::atan2(rel.y(), rel.x());
  const double cam_z = m.height + m.camera_up;
  const core::PinholeIntrinsics k = robot::sim::SimWorld::stereoCalibration(scenario.camera).left;
  const double half_v = std::atan(0.5 * k.height / k.fy);
  const double top = std::atan2(p.height - cam_z, d), bottom = std::atan2(0.5 - cam_z, d);
  const double head = std::atan2(p.height + 0.15 - cam_z, d) - half_v;
  a.tilt = std::max(0.5 * (top + bottom), head);
  const core::PtuLimits lim;
  a.pan = std::clamp(a.pan, lim.pan_min, lim.pan_max);
  a.tilt = std::clamp(a.tilt, lim.tilt_min + 1e-3, lim.tilt_max - 1e-3);
  return a;
}

int nearestWithin(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& pts, double gate) {
  int best = -1;
  double best_d = gate;
  for (size_t i = 0; i < pts.size(); ++i) {
    const double d = (pts[i] - p).norm();
    if (d <= best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::vector<std::string> runParallel(int jobs, const std::vector<std::function<void()>>& tasks) {
  std::vector<std::string> errors(tasks.size());
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < tasks.size(); i = next++) {
      try {
        tasks[i]();
      } catch (const std::exception& e) {
        errors[i] = e.what();
      } catch (...) {
        errors[i] = "unknown exception";
      }
    }
  };
  const int n = std::clamp(jobs, 1, std::max(1, static_cast<int>(tasks.size())));
  std::vector<std::thread> threads;
  for (int i = 1; i < n; ++i) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  return errors;
}

double paramNumber(const ScenarioParams& p, const std::string& key) {
  auto it = p.find(key);
  if (it == p.end()) return std::nan("");
  try {
    return std::stod(it->second);
  } catch (...) {
    return std::nan("");
  }
}

std::string paramText(const ScenarioParams& p, const std::string& key) {
  auto it = p.find(key);
  return it == p.end() ? std::string() : it->second;
}

// --- printing ---------------------------------------------------------------------------

std::string fixed(double v, int precision) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", precision, v);
  return buf;
}

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  if (v == std::floor(v) && std::fabs(v) < 1e15) std::snprintf(buf, sizeof buf, "%.0f", v);
  else std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      out += b;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

namespace {
// Display width of a UTF-8 string (code points).
size_t displayWidth(const std::string& s) {
  size_t n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++n;
  return n;
}
std::string pad(const std::string& s, size_t w, bool right) {
  const size_t n = displayWidth(s);
  if (n >= w) return s;
  return right ? std::string(w - n, ' ') + s : s + std::string(w - n, ' ');
}
std::string cellText(const Value& v) { return v.is_number ? fixed(v.number, v.precision) : v.text; }
}  // namespace

std::string formatReportText(const ExperimentReport& r) {
  std::ostringstream o;
  o << "== " << r.scenario << " — " << r.title << " ==\n";
  if (r.status != "ok") {
    o << "  " << r.status << ": " << r.message << "\n\n";
    return o.str();
  }
  if (!r.protocol.empty()) o << "  protocol: " << r.protocol << "\n";
  for (const auto& t : r.tables) {
    o << "\n  " << t.title << "\n";
    std::vector<size_t> w(t.columns.size());
    for (size_t c = 0; c < t.columns.size(); ++c) w[c] = displayWidth(t.columns[c]);
    for (const auto& row : t.rows)
      for (size_t c = 0; c < row.size() && c < w.size(); ++c) w[c] = std::max(w[c], displayWidth(cellText(row[c])));
    o << "  ";
    for (size_t c = 0; c < t.columns.size(); ++c) o << (c ? "  " : "") << pad(t.columns[c], w[c], c > 0);
    o << "\n  ";
    for (size_t c = 0; c < t.columns.size(); ++c) o << (c ? "  " : "") << std::string(w[c], '-');
    o << "\n";
    for (const auto& row : t.rows) {
      o << "  ";
      for (size_t c = 0; c < row.size() && c < w.size(); ++c)
        o << (c ? "  " : "") << pad(cellText(row[c]), w[c], c > 0 && row[c].is_number);
      o << "\n";
    }
    for (const auto& n : t.notes) o << "  " << n << "\n";
  }
  if (!r.goals.empty()) {
    o << "\n  goals (SPEC §11):\n";
    size_t w = 0;
    for (const auto& g : r.goals) w = std::max(w, displayWidth(g.what));
    int met = 0;
    for (const auto& g : r.goals) {
      met += g.met;
      o << "    " << pad(g.what, w, false) << "  " << pad(fixed(g.measured, 1) + " " + g.unit, 10, true)
        << "  goal " << pad(g.goal, 10, false) << "  " << (g.met ? "met" : "NOT MET") << "\n";
    }
    o << "    " << met << "/" << r.goals.size() << " goals met\n";
  }
  o << "  (" << r.runs << " runs, " << r.frames << " frames, " << fixed(r.wall_seconds, 1) << " s)\n\n";
  return o.str();
}

std::string formatReportsJson(const std::vector<ExperimentReport>& reports, double total_seconds) {
  std::ostringstream o;
  o << "{\n  \"wall_seconds\": " << jsonNumber(total_seconds) << ",\n  \"experiments\": [";
  for (size_t i = 0; i < reports.size(); ++i) {
    const auto& r = reports[i];
    o << (i ? "," : "") << "\n    {\n";
    o << "      \"scenario\": " << jsonString(r.scenario) << ",\n";
    o << "      \"experiment\": " << jsonString(r.experiment) << ",\n";
    o << "      \"title\": " << jsonString(r.title) << ",\n";
    o << "      \"status\": " << jsonString(r.status) << ",\n";
    o << "      \"message\": " << jsonString(r.message) << ",\n";
    o << "      \"protocol\": " << jsonString(r.protocol) << ",\n";
    o << "      \"runs\": " << r.runs << ", \"frames\": " << r.frames
      << ", \"wall_seconds\": " << jsonNumber(r.wall_seconds) << ",\n";
    o << "      \"tables\": {";
    for (size_t t = 0; t < r.tables.size(); ++t) {
      const auto& tb = r.tables[t];
      o << (t ? "," : "") << "\n        " << jsonString(tb.name) << ": {\"title\": " << jsonString(tb.title)
        << ", \"columns\": [";
      for (size_t c = 0; c < tb.columns.size(); ++c) o << (c ? ", " : "") << jsonString(tb.columns[c]);
      o << "], \"rows\": [";
      for (size_t k = 0; k < tb.rows.size(); ++k) {
        o << (k ? ", " : "") << "[";
        for (size_t c = 0; c < tb.rows[k].size(); ++c) {
          const Value& v = tb.rows[k][c];
          o << (c ? ", " : "") << (v.is_number ? jsonNumber(v.number) : jsonString(v.text));
        }
        o << "]";
      }
      o << "], \"notes\": [";
      for (size_t c = 0; c < tb.notes.size(); ++c) o << (c ? ", " : "") << jsonString(tb.notes[c]);
      o << "]}";
    }
    o << (r.tables.empty() ? "" : "\n      ") << "},\n      \"goals\": [";
    for (size_t g = 0; g < r.goals.size(); ++g) {
      const auto& gc = r.goals[g];
      o << (g ? "," : "") << "\n        {\"what\": " << jsonString(gc.what)
        << ", \"measured\": " << jsonNumber(gc.measured) << ", \"unit\": " << jsonString(gc.unit)
        << ", \"goal\": " << jsonString(gc.goal) << ", \"met\": " << (gc.met ? "true" : "false") << "}";
    }
    o << (r.goals.empty() ? "" : "\n      ") << "]\n    }";
  }
  o << "\n  ]\n}\n";
  return o.str();
}

// --- statistics -------------------------------------------------------------------------

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return std::nan("");
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double auroc(const std::vector<double>& scores, const std::vector<bool>& labels) {
  std::vector<std::pair<double, bool>> v;
  for (size_t i = 0; i < scores.size() && i < labels.size(); ++i) v.emplace_back(scores[i], labels[i]);
  std::sort(v.begin(), v.end(), [](auto& a, auto& b) { return a.first < b.first; });
  double pos = 0, neg = 0, rank_sum = 0;
  for (size_t i = 0; i < v.size();) {
    size_t j = i;
    while (j < v.size() && v[j].first == v[i].first) ++j;
    const double avg_rank = 0.5 * (static_cast<double>(i + 1) + static_cast<double>(j));  // 1-based
    for (size_t k = i; k < j; ++k)
      if (v[k].second) rank_sum += avg_rank;
    i = j;
  }
  for (const auto& e : v) (e.second ? pos : neg) += 1;
  if (pos == 0 || neg == 0) return std::nan("");
  return (rank_sum - pos * (pos + 1) / 2) / (pos * neg);
}

}  // namespace heed::app::eval
