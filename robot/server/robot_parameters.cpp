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

void RobotServer::Impl::buildParameters() {
  using T = ParameterRegistry::Type;
  struct Stream {
    const char* key;
    double StreamRates::*field;
    const char* help;
  };
  const Stream streams_list[] = {
      {"stream.perception_hz", &StreamRates::perception, "tracks, candidates, interest with traces"},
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
  params.add({"safety.watchdog_timeout_s", T::Double, 0.05, 10, "s",
              "the platform stops when perception or control is silent this long",
              [this] { return gate->watchdogTimeout(); },
              [this](double v) {
                gate->setWatchdogTimeout(v);
                return core::Status{};
              }});
}

}  // namespace heed::robot
