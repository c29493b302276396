// heed-eval replay FILE.mcap: re-runs perception on a recording's sensor frames and compares
// the tracks with the recorded ones, frame by frame (identical with the same settings: the
// frames are stored losslessly and the pipeline is deterministic).
//
// The perception options are rebuilt like heed-eval run builds them: from the scenario's
// camera (mount, calibration) and the likelihood overrides. They come from the recording's
// "heed.run" metadata when it has one (keys scenario, mu_o, sigma_o, theta_min), else from
// --scenario and the override flags; without a scenario the defaults are used (and tracks
// will differ if the camera mount differs).
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/common/cli.h"
#include "app/common/command_registry.h"
#include "app/common/json_output.h"
#include "app/common/resource_dir.h"
#include "app/common/stopwatch.h"
#include "app/eval/experiments/eval_common.h"
#include "core/pipeline/perception_pipeline.h"
#include "net/protocol.h"
#include "net/record/recording_reader.h"
#include "robot/sim/scenario.h"

namespace {

using namespace heed;

int fail(const std::string& m) {
  std::cerr << "heed-eval replay: " << m << "\n";
  return 2;
}

// What the reader skipped (damaged chunks with their offsets and claims), for a failure message.
std::string skipped(const net::RecordingReader& rd) {
  std::string s;
  for (const auto& w : rd.warnings()) s += "\n  skipped: " + w;
  return s;
}

bool number(const std::string& s, double& out) {
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0' && std::isfinite(out);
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
  if (reason.empty())
    ++c.identical;
  else if (c.first_diff < 0) {
    c.first_diff = index;
    c.first_reason = reason;
  }
}

struct ReplayCommand {
  std::string file, scenario;
  bool json = false;
  double mu_o = -1, sigma_o = -1, theta_min = -1, tolerance = 1e-9;
  long max_frames = -1;
  CLI::Option *mu_option = nullptr, *sigma_option = nullptr, *theta_option = nullptr;
};

// The perception options: the recording's own settings ("heed.run" metadata), then the
// command line; rebuilt like heed-eval run builds them from the scenario's camera.
core::Result<core::PerceptionOptions> replayOptions(ReplayCommand& c, net::RecordingReader& rd,
                                                    std::vector<std::string>& notes) {
  const auto meta = rd.metadata("heed.run");
  auto metaNumber = [&](const char* key, double& out, const CLI::Option* given) {
    double v;
    if (!given->count() && meta.count(key) && number(meta.at(key), v)) out = v;
  };
  if (c.scenario.empty() && meta.count("scenario")) c.scenario = meta.at("scenario");
  metaNumber("mu_o", c.mu_o, c.mu_option);
  metaNumber("sigma_o", c.sigma_o, c.sigma_option);
  metaNumber("theta_min", c.theta_min, c.theta_option);
  if (c.scenario.empty()) {
    notes.push_back(
        "no scenario given or recorded: default perception options (camera mount) used");
    core::PerceptionOptions defaults;
    defaults.interest_file = app::interestFile();
    return defaults;
  }
  auto path = app::eval::resolveScenario(c.scenario);
  if (!path) return path.error();
  auto sc = robot::sim::loadScenario(*path);
  if (!sc) return sc.error();
  app::eval::RunSettings settings;
  settings.mu_o = c.mu_o;
  settings.sigma_o = c.sigma_o;
  settings.theta_min = c.theta_min;
  return app::eval::perceptionOptionsFor(*sc, settings);
}

app::Json replayJson(const ReplayCommand& c, const Comparison& cmp, double ms,
                     net::RecordingReader& rd, const std::vector<std::string>& notes) {
  // What this project's reader sees, in the form the @mcap/core check compares against.
  app::Json channels = app::Json::object();
  for (const auto& ch : rd.channels())
    channels[ch.topic] = {{"schema", ch.schema}, {"count", ch.messages}};
  app::Json first = nullptr;
  if (cmp.first_diff >= 0) first = {{"frame", cmp.first_diff}, {"reason", cmp.first_reason}};
  return {{"file", c.file},
          {"scenario", c.scenario},
          {"frames_replayed", cmp.frames},
          {"frames_compared", cmp.compared},
          {"frames_identical", cmp.identical},
          {"identical", cmp.compared > 0 && cmp.identical == cmp.compared},
          {"track_count_or_id_mismatches", cmp.id_mismatch},
          {"state_mismatches", cmp.state_mismatch},
          {"recorded_tracks", cmp.recorded_tracks},
          {"replayed_tracks", cmp.replayed_tracks},
          {"max_position_difference_m", cmp.max_position},
          {"max_interest_difference", cmp.max_interest},
          {"max_attention_difference", cmp.max_attention},
          {"first_difference", std::move(first)},
          {"ms_per_frame", cmp.frames ? ms / cmp.frames : 0},
          {"channels", std::move(channels)},
          {"notes", notes},
          {"warnings", rd.warnings()}};
}

void printText(const ReplayCommand& c, const Comparison& cmp, double ms, net::RecordingReader& rd,
               const std::vector<std::string>& notes) {
  std::cout << "replay of " << c.file
            << (c.scenario.empty() ? "" : " (scenario " + c.scenario + ")") << "\n"
            << "  frames replayed      " << cmp.frames << "\n"
            << "  frames compared      " << cmp.compared << ", identical " << cmp.identical << "\n"
            << "  tracks               " << cmp.recorded_tracks << " recorded, "
            << cmp.replayed_tracks << " replayed\n"
            << "  count/id mismatches  " << cmp.id_mismatch << ", state mismatches "
            << cmp.state_mismatch << "\n"
            << "  max difference       " << cmp.max_position << " m position, " << cmp.max_interest
            << " interest, " << cmp.max_attention << " attention\n"
            << "  perception           " << (cmp.frames ? ms / cmp.frames : 0) << " ms per frame\n";
  if (cmp.first_diff >= 0)
    std::cout << "  first difference     frame " << cmp.first_diff << ": " << cmp.first_reason
              << "\n";
  for (const auto& n : notes) std::cout << "  note: " << n << "\n";
  for (const auto& w : rd.warnings()) std::cout << "  warning: " << w << "\n";
  std::cout << (cmp.compared > 0 && cmp.identical == cmp.compared ? "identical tracks\n"
                                                                  : "tracks differ\n");
}

int replayCommand(ReplayCommand& c) {
  auto reader = net::RecordingReader::open(c.file);
  if (!reader) return fail(reader.message());
  auto& rd = **reader;
  if (rd.sensorFrameCount() == 0)
    return fail(c.file + " has no readable " + net::topics::kSensorFrame +
                " messages: nothing to re-run" + skipped(rd));
  std::vector<std::string> notes;
  auto options = replayOptions(c, rd, notes);
  if (!options) return fail(options.message());
  auto pipeline = core::PerceptionPipeline::create(*options);
  if (!pipeline) return fail("perception: " + pipeline.message());
  auto recorded = rd.readPerception(false);
  if (!recorded) return fail(recorded.message());
  Comparison cmp;
  double ms = 0;
  rd.rewindSensorFrames(0);
  core::PerceptionResult now;
  while (auto frame = rd.nextSensorFrame()) {
    if (c.max_frames >= 0 && cmp.frames >= c.max_frames) break;
    app::Stopwatch sw;
    if (auto st = pipeline->process(*frame, now); !st)
      return fail("perception at t = " + std::to_string(frame->stamp) + " s: " + st.message());
    ms += sw.elapsedMs();
    if (cmp.frames < static_cast<long>(recorded->size()))
      compare(cmp.frames, (*recorded)[static_cast<std::size_t>(cmp.frames)], now, c.tolerance, cmp);
    ++cmp.frames;
  }
  if (cmp.frames == 0)
    return fail(c.file + ": none of its " + std::to_string(rd.sensorFrameCount()) + " " +
                net::topics::kSensorFrame + " messages could be read: nothing was re-run" +
                skipped(rd));
  if (recorded->size() != rd.sensorFrameCount())
    notes.push_back(std::to_string(recorded->size()) + " perception results recorded for " +
                    std::to_string(rd.sensorFrameCount()) + " sensor frames");
  if (c.json)
    app::printJson(std::cout, replayJson(c, cmp, ms, rd, notes));
  else
    printText(c, cmp, ms, rd, notes);
  return cmp.compared > 0 && cmp.identical == cmp.compared ? 0 : 1;
}

app::CommandAction defineReplay(CLI::App& cmd) {
  auto c = std::make_shared<ReplayCommand>();
  cmd.add_option("recording", c->file, "the recording (.mcap)")->required();
  cmd.add_option(
      "--scenario", c->scenario,
      "the scenario the recording was made with (camera mount and calibration), when the "
      "recording does not say it itself");
  c->mu_option =
      cmd.add_option("--mu-o", c->mu_o, "override the likelihood's μo (m²)")->default_str("");
  c->sigma_option =
      cmd.add_option("--sigma-o", c->sigma_o, "override the likelihood's σo (m²)")->default_str("");
  c->theta_option = cmd.add_option("--theta-min", c->theta_min, "override the candidates' θ_min")
                        ->default_str("");
  cmd.add_option("--frames", c->max_frames, "replay only the first N frames")
      ->check(CLI::Range(0L, 100000000L))
      ->default_str("all");
  cmd.add_option("--tolerance", c->tolerance, "position difference still called identical (m)")
      ->check(heed::app::inRange(0, 1e6));
  cmd.add_flag("--json", c->json, "print JSON instead of text");
  cmd.footer(
      "Re-runs perception on the recorded sensor frames and compares the tracks with the\n"
      "recorded ones (ids, states, positions, attention, interest).");
  return [c] { return replayCommand(*c); };
}

}  // namespace

HEED_COMMAND("replay", "re-run perception on a recording's sensor frames and compare the tracks",
             defineReplay);
