// The parameters RobotServer offers to SetParameter: stream rates, agent rates and the
// watchdog. Each setter is thread-safe and takes effect from the next period on.
#include <cctype>

#include "robot/server/robot_server_impl.h"

namespace heed::robot {

namespace {
std::string snake(const std::string& name) {  // "LookForPerson" → "look_for_person"
  std::string out;
  for (char c : name) {
    if (std::isupper(static_cast<unsigned char>(c)) && !out.empty()) out += '_';
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}
}  // namespace

// The face-check schedule PDetector & Tracker owns: each key edits one field of it.
void RobotServer::Impl::addFaceScheduleParameters() {
  using T = ParameterRegistry::Type;
  using O = core::FaceCheckScheduleOptions;
  struct Field {
    const char* key;
    T type;
    double min, max;
    const char* unit;
    double O::*number;
    int O::*integer;
    const char* help;
  };
  const Field fields[] = {
      {"perception.face_schedule.recheck_interval", T::Double, 0, 10, "s", &O::recheck_interval,
       nullptr,
       "a confirmed person's face is looked for again this often (0: every candidate, every "
       "frame)"},
      {"perception.face_schedule.tentative_interval", T::Double, 0, 10, "s", &O::tentative_interval,
       nullptr, "a tentative track's face is looked for this often at first"},
      {"perception.face_schedule.tentative_max_interval", T::Double, 0, 30, "s",
       &O::tentative_max_interval, nullptr,
       "the tentative interval doubles after each miss, up to this"},
      {"perception.face_schedule.max_per_frame", T::Int, 0, 50, "", nullptr, &O::max_per_frame,
       "cascade runs per frame at most (0: no limit)"},
      {"perception.face_schedule.max_per_second", T::Double, 0, 200, "Hz", &O::max_per_second,
       nullptr, "cascade runs per second on average at most (0: no limit)"},
      {"perception.face_schedule.away_speed", T::Double, 0, 5, "m/s", &O::away_speed, nullptr,
       "a person walking away faster than this shows the back of their head: not checked (0: "
       "off)"}};
  PDetectorTracker* det = pdetector.get();
  for (const auto& f : fields) {
    const Field field = f;
    params.add({f.key, f.type, f.min, f.max, f.unit, f.help,
                [det, field] {
                  const O o = det->faceSchedule();
                  return field.number ? o.*field.number : static_cast<double>(o.*field.integer);
                },
                [det, field](double v) {
                  O o = det->faceSchedule();
                  if (field.number)
                    o.*field.number = v;
                  else
                    o.*field.integer = static_cast<int>(v);
                  return det->setFaceSchedule(o);
                }});
  }
}

void RobotServer::Impl::buildParameters() {
  using T = ParameterRegistry::Type;
  struct Stream {
    const char* key;
    double StreamRates::*field;
    const char* help;
  };
  const Stream streams_list[] = {
      {"stream.perception_hz", &StreamRates::perception,
       "tracks, candidates, interest with traces"},
      {"stream.maps_hz", &StreamRates::maps, "plan-view maps (the largest stream)"},
      {"stream.image_hz", &StreamRates::image, "camera image (JPEG)"},
      {"stream.faces_hz", &StreamRates::faces, "face crops"},
      {"stream.state_hz", &StreamRates::state, "robot state"},
      {"stream.stats_hz", &StreamRates::stats, "statistics"}};
  for (const auto& s : streams_list) {
    auto field = s.field;
    params.add({s.key, T::Double, 0, 100, "Hz", s.help,
                [this, field] { return streams->rates().*field; },
                [this, field](double v) {
                  StreamRates r = streams->rates();
                  r.*field = v;
                  streams->setRates(r);
                  return core::Status{};
                }});
  }
  for (Agent* a : agents) {
    if (a == monitor.get()) continue;
    params.add({"agent." + snake(a->name()) + ".rate_hz", T::Double, 0.5, 100, "Hz",
                "how often " + a->name() + " runs", [a] { return a->rate(); },
                [a](double v) { return a->setRate(v); }});
  }
  addFaceScheduleParameters();
  {
    PDetectorTracker* det = pdetector.get();
    params.add({"perception.background.register", ParameterRegistry::Type::Bool, 0, 1, "",
                "background source: 1 registers the background anew from the next frame on "
                "(people in view then become part of it); reads 1 while registering",
                [det] { return det->backgroundRegistering() ? 1.0 : 0.0; },
                [det](double v) -> core::Status {
                  if (v < 0.5)
                    return core::makeError(
                        "a registration cannot be cut short: it ends by itself "
                        "after perception.background registration_frames");
                  return det->reregisterBackground();
                }});
  }
  params.add({"safety.watchdog_timeout_s", T::Double, 0.05, 10, "s",
              "the platform stops when perception or control is silent this long",
              [this] { return gate->watchdogTimeout(); },
              [this](double v) {
                gate->setWatchdogTimeout(v);
                return core::Status{};
              }});
}

}  // namespace heed::robot
