#pragma once
// Commands a console sends to the robot and the replies (heed.v1.Command / Reply) as plain
// values. Every command carries an id, every reply the same id, a code and a readable message.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/geometry/camera_model.h"
#include "net/telemetry_messages.h"

namespace heed::net {

struct StartSkill {
  std::string name;
  std::map<std::string, std::string> parameters;
};
struct StopSkill {
  std::string name;  // empty = the active skill
};
struct EmergencyStop {
  bool engage = true;
};
struct SetFuzzySystem {
  std::string system;
  std::string fll;
};
struct SetTerm {
  std::string system, variable, term;
  std::vector<double> parameters;
  std::string formula = {};  // non-empty: the term becomes a Function of this formula
};
struct SetParameter {
  std::string key, value;
};
struct GetConfig {};
struct StartRecording {
  std::string path;
};
struct StopRecording {};
struct Ping {
  double send_time = 0;  // s, client wall clock
};

using CommandBody =
    std::variant<StartSkill, StopSkill, EmergencyStop, SetFuzzySystem, SetTerm, SetParameter,
                 GetConfig, StartRecording, StopRecording, Ping, Heartbeat>;

struct Command {
  std::uint64_t id = 0;
  std::string client;
  CommandBody body;
};

// A readable one-line form, e.g. "StartSkill LookForPerson" (used in CommandNotice and logs).
std::string describe(const CommandBody& body);

enum class ErrorCode {
  Ok = 0,
  Unknown = 1,
  InvalidArgument = 2,
  NotFound = 3,
  Busy = 4,
  Malformed = 5,
  TooLarge = 6,
  VersionMismatch = 7,
  Unsupported = 8,
  Internal = 9,
  Timeout = 100,  // client side only: no answer after the retries
};
const char* toString(ErrorCode code);

struct FuzzySystemText {
  std::string name, fll;
  std::uint64_t version = 0;
};

struct ParameterInfo {
  std::string key, type;  // type: "double", "int", "bool"
  double min = 0, max = 0;
  std::string unit, help, value;
};

struct SonarPoseInfo {
  double x = 0, y = 0, z = 0, angle = 0;  // m, rad (base_link)
};

struct SkillInfo {
  std::string name;
  std::vector<ParameterInfo> parameters;  // value = default
};

struct Config {
  std::vector<FuzzySystemText> systems = {};
  std::map<std::string, std::string> parameters = {};
  core::PinholeIntrinsics camera = {};
  std::vector<ParameterInfo> parameter_info = {};
  std::vector<SonarPoseInfo> sonar_poses = {};
  std::vector<SkillInfo> skills = {};
  std::string robot = {};
};

struct Pong {
  double echo_send_time = 0;  // t0
  double receive_time = 0;    // t1, server clock
  double send_time = 0;       // t2, server clock
};

struct Reply {
  std::uint64_t id = 0;
  ErrorCode code = ErrorCode::Ok;
  std::string message;
  std::optional<Config> config;        // GetConfig
  std::optional<Pong> pong;            // Ping
  std::optional<Heartbeat> heartbeat;  // Heartbeat
  std::uint64_t system_version = 0;    // SetTerm / SetFuzzySystem: the system's version after it
  bool ok() const { return code == ErrorCode::Ok; }
  static Reply success(std::uint64_t id) { return Reply{id, ErrorCode::Ok, {}, {}, {}, {}, 0}; }
  static Reply failure(std::uint64_t id, ErrorCode c, std::string msg) {
    return Reply{id, c, std::move(msg), {}, {}, {}, 0};
  }
};

}  // namespace heed::net
