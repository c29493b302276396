// heed-eval replay FILE.mcap: re-runs perception on a recording's sensor frames and compares
// the tracks with the recorded ones, frame by frame (identical with the same settings: the
// frames are stored losslessly and the pipeline is deterministic).
//
// The perception options are rebuilt like heed-eval run builds them: from the scenario's
// camera (mount, calibration) and the likelihood overrides. They come from the recording's
// "heed.run" metadata when it has one (keys scenario, mu_o, sigma_o, theta_min), else from
// --scenario and the override flags; without a scenario the defaults are used (and tracks
// will differ if the camera mount differs).
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

#include "app/common/command_registry.h"
#include "app/eval/experiments/eval_common.h"
#include "core/pipeline/perception_pipeline.h"
#include "net/protocol.h"
#include "net/record/recording_reader.h"
#include "robot/sim/scenario.h"

namespace {

using namespace heed;

constexpr const char* kUsage =
    "usage: heed-eval replay FILE.mcap [--json] [--scenario SCENARIO] [--mu-o M2] [--sigma-o M2]\n"
    "                        [--theta-min L] [--frames N] [--tolerance M]\n"
    "  re-runs perception on the recorded sensor frames and compares the tracks with the\n"
    "  recorded ones (ids, states, positions, attention, interest)\n"
    "  --scenario   the scenario the recording was made with (camera mount and calibration),\n"
    "               when the recording does not say it itself\n"
    "  --frames N   replay only the first N frames\n"
    "  --tolerance  position difference still called identical (m, default 1e-9)\n";

int fail(const std::string& m) {
  std::cerr << "heed-eval replay: " << m << "\n";
  return 2;
}

bool number(const std::string& s, double& out) {
  try {
    std::size_t n = 0;
    out = std::stod(s, &n);
    return n == s.size() && std::isfinite(out);
  } catch (...) {
    return false;
  }
}

std::string jsonString(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (static_cast<unsigned char>(c) < 0x20) { o += ' '; continue; }
    o += c;
  }
  return o + "\"";
}

struct Comparison {
  long frames = 0, compared = 0, identical = 0, id_mismatch = 0, state_mismatch = 0;
  long recorded_tracks = 0, replayed_tracks = 0;
  double max_position = 0, max_interest = 0, max_attention = 0;
  long first_diff = -1;
  std::string first_reason;
};

void compare(long index, const core::PerceptionResult& rec, const core::PerceptionResult& now,
             double tol, Comparison& c) {
  ++c.compared;
  c.recorded_tracks += static_cast<long>(rec.tracks.size());
  c.replayed_tracks += static_cast<long>(now.tracks.size());
  std::string reason;
  if (rec.tracks.size() != now.tracks.size()) {
    reason = std::to_string(rec.tracks.size()) + " tracks recorded, " +
             std::to_string(now.tracks.size()) + " replayed";
    ++c.id_mismatch;
  } else {
    for (std::size_t i = 0; i < rec.tracks.size(); ++i) {
      const auto& a = rec.tracks[i];
      const core::Track* b = nullptr;
      for (const auto& t : now.tracks)
        if (t.id == a.id) b = &t;
      if (!b) {
        reason = "track " + std::to_string(a.id) + " missing in the replay";
        ++c.id_mismatch;
        break;
      }
      const double dp = (a.x.head<2>() - b->x.head<2>()).norm();
      const double di = std::abs(a.interest - b->interest);
      const double da = std::abs(a.attention - b->attention);
      c.max_position = std::max(c.max_position, dp);
      c.max_interest = std::max(c.max_interest, di);
      c.max_attention = std::max(c.max_attention, da);
      if (a.state != b->state) {
        ++c.state_mismatch;
        if (reason.empty()) reason = "track " + std::to_string(a.id) + " changed state";
      } else if (reason.empty() && (dp > tol || di > 1e-9 || da > 1e-9)) {
        std::ostringstream s;
        s << "track " << a.id << " differs by " << dp << " m, interest by " << di;
        reason = s.str();
      }
    }
  }
  if (reason.empty()) ++c.identical;
  else if (c.first_diff < 0) {
    c.first_diff = index;
    c.first_reason = reason;
  }
}

int replayCommand(const std::vector<std::string>& args) {
  std::string file, scenario;
  bool json = false;
  double mu_o = -1, sigma_o = -1, theta_min = -1, tol = 1e-9, max_frames = -1;
  bool mu_given = false, sigma_given = false, theta_given = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](double& out) {
      return i + 1 < args.size() && number(args[++i], out);
    };
    if (a == "--json") json = true;
    else if (a == "--help" || a == "-h") { std::cout << kUsage; return 0; }
    else if (a == "--scenario") {
      if (i + 1 >= args.size()) return fail("--scenario needs a name or file");
      scenario = args[++i];
    } else if (a == "--mu-o") { if (!value(mu_o)) return fail("--mu-o needs a number"); mu_given = true; }
    else if (a == "--sigma-o") { if (!value(sigma_o)) return fail("--sigma-o needs a number"); sigma_given = true; }
    else if (a == "--theta-min") { if (!value(theta_min)) return fail("--theta-min needs a number"); theta_given = true; }
    else if (a == "--frames") { if (!value(max_frames)) return fail("--frames needs a number"); }
    else if (a == "--tolerance") { if (!value(tol)) return fail("--tolerance needs a number (m)"); }
    else if (!a.empty() && a[0] == '-') return fail("unknown option " + a + "\n" + kUsage);
    else if (file.empty()) file = a;
    else return fail("one recording at a time\n" + std::string(kUsage));
  }
  if (file.empty()) return fail(std::string("no recording given\n") + kUsage);

  auto reader = net::RecordingReader::open(file);
  if (!reader) return fail(reader.message());
  auto& rd = **reader;
  if (rd.sensorFrameCount() == 0)
    return fail(file + " has no " + net::topics::kSensorFrame + " messages: nothing to re-run");
  // Settings: the recording's own, then the command line.
  const auto meta = rd.metadata("heed.run");
  auto metaNumber = [&](const char* key, double& out, bool given) {
    double v;
    if (!given && meta.count(key) && number(meta.at(key), v)) out = v;
  };
  if (scenario.empty() && meta.count("scenario")) scenario = meta.at("scenario");
  metaNumber("mu_o", mu_o, mu_given);
  metaNumber("sigma_o", sigma_o, sigma_given);
  metaNumber("theta_min", theta_min, theta_given);
  std::vector<std::string> notes;
  core::PerceptionOptions options;
  if (!scenario.empty()) {
    auto path = app::eval::resolveScenario(scenario);
    if (!path) return fail(path.message());
    auto sc = robot::sim::loadScenario(*path);
    if (!sc) return fail(sc.message());
    app::eval::RunSettings settings;
    settings.mu_o = mu_o;
    settings.sigma_o = sigma_o;
    settings.theta_min = theta_min;
    options = app::eval::perceptionOptionsFor(*sc, settings);
  } else {
    notes.push_back("no scenario given or recorded: default perception options (camera mount) used");
  }
  auto pipeline = core::PerceptionPipeline::create(options);
  if (!pipeline) return fail("perception: " + pipeline.message());
  auto recorded = rd.readPerception(false);
  if (!recorded) return fail(recorded.message());

  Comparison c;
  double ms = 0;
  rd.rewindSensorFrames(0);
  core::PerceptionResult now;
  while (auto frame = rd.nextSensorFrame()) {
    if (max_frames >= 0 && c.frames >= max_frames) break;
    const auto t0 = std::chrono::steady_clock::now();
    if (auto st = pipeline->process(*frame, now); !st)
      return fail("perception at t = " + std::to_string(frame->stamp) + " s: " + st.message());
    ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (c.frames < static_cast<long>(recorded->size()))
      compare(c.frames, (*recorded)[static_cast<std::size_t>(c.frames)], now, tol, c);
    ++c.frames;
  }
  if (recorded->size() != rd.sensorFrameCount())
    notes.push_back(std::to_string(recorded->size()) + " perception results recorded for " +
                    std::to_string(rd.sensorFrameCount()) + " sensor frames");
  const bool same = c.compared > 0 && c.identical == c.compared;
  const auto warnings = rd.warnings();
  if (json) {
    std::ostringstream o;
    o << "{\n  \"file\": " << jsonString(file) << ",\n  \"scenario\": " << jsonString(scenario)
      << ",\n  \"frames_replayed\": " << c.frames << ",\n  \"frames_compared\": " << c.compared
      << ",\n  \"frames_identical\": " << c.identical << ",\n  \"identical\": " << (same ? "true" : "false")
      << ",\n  \"track_count_or_id_mismatches\": " << c.id_mismatch
      << ",\n  \"state_mismatches\": " << c.state_mismatch
      << ",\n  \"recorded_tracks\": " << c.recorded_tracks << ",\n  \"replayed_tracks\": " << c.replayed_tracks
      << ",\n  \"max_position_difference_m\": " << c.max_position
      << ",\n  \"max_interest_difference\": " << c.max_interest
      << ",\n  \"max_attention_difference\": " << c.max_attention
      << ",\n  \"first_difference\": " << (c.first_diff < 0 ? std::string("null")
                                              : "{\"frame\": " + std::to_string(c.first_diff) +
                                                    ", \"reason\": " + jsonString(c.first_reason) + "}")
      << ",\n  \"ms_per_frame\": " << (c.frames ? ms / c.frames : 0) << ",\n  \"channels\": {";
    // What this project's reader sees, in the form the @mcap/core check compares against.
    const auto channels = rd.channels();
    for (std::size_t i = 0; i < channels.size(); ++i)
      o << (i ? ", " : "") << jsonString(channels[i].topic) << ": {\"schema\": "
        << jsonString(channels[i].schema) << ", \"count\": " << channels[i].messages << "}";
    o << "},\n  \"notes\": [";
    for (std::size_t i = 0; i < notes.size(); ++i) o << (i ? ", " : "") << jsonString(notes[i]);
    o << "],\n  \"warnings\": [";
    for (std::size_t i = 0; i < warnings.size(); ++i) o << (i ? ", " : "") << jsonString(warnings[i]);
    o << "]\n}\n";
    std::cout << o.str();
  } else {
    std::cout << "replay of " << file << (scenario.empty() ? "" : " (scenario " + scenario + ")") << "\n"
              << "  frames replayed      " << c.frames << "\n"
              << "  frames compared      " << c.compared << ", identical " << c.identical << "\n"
              << "  tracks               " << c.recorded_tracks << " recorded, " << c.replayed_tracks
              << " replayed\n"
              << "  count/id mismatches  " << c.id_mismatch << ", state mismatches " << c.state_mismatch << "\n"
              << "  max difference       " << c.max_position << " m position, " << c.max_interest
              << " interest, " << c.max_attention << " attention\n"
              << "  perception           " << (c.frames ? ms / c.frames : 0) << " ms per frame\n";
    if (c.first_diff >= 0)
      std::cout << "  first difference     frame " << c.first_diff << ": " << c.first_reason << "\n";
    for (const auto& n : notes) std::cout << "  note: " << n << "\n";
    for (const auto& w : warnings) std::cout << "  warning: " << w << "\n";
    std::cout << (same ? "identical tracks\n" : "tracks differ\n");
  }
  return same ? 0 : 1;
}

}  // namespace

HEED_COMMAND("replay", "re-run perception on a recording's sensor frames and compare the tracks",
             replayCommand);
