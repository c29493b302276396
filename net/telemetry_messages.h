#pragma once
// Net-side value types for telemetry that has no core type (robot state, events, logs,
// heartbeats, statistics, command notices). Plain values, safe to copy between threads.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/geometry/frames.h"

namespace heed::net {

// Header fields every telemetry message carries (heed.v1.Header).
struct MessageInfo {
  std::uint32_t protocol_version = 0;
  std::uint64_t sequence = 0;  // per topic, from 1; filled by the publisher
  double stamp = 0;            // s, time the data refers to
  double publish_time = 0;     // s, sender wall clock at send; filled by the publisher
  long frame = -1;             // perception frame counter, -1 if none
  std::string frame_id;
};

struct BehaviourState {
  std::string name;
  std::string state;  // "running", "idle", "failed", ...
};

struct RobotState {
  double stamp = 0;             // s
  core::Pose2D pose;            // odom
  double linear_velocity = 0;   // m/s
  double angular_velocity = 0;  // rad/s
  std::vector<double> sonar;    // m per sonar
  core::PtuAngles ptu;
  core::PtuLimits ptu_limits;
  std::string active_skill;
  std::vector<BehaviourState> behaviours;
  bool emergency_stop = false;
};

struct EventMessage {
  double stamp = 0;
  std::string source;  // "tracker", "skill", "server"
  std::string type;    // "PersonDetected", ...
  std::string text;
  int track_id = -1;
  std::map<std::string, std::string> data;
};

enum class LogLevel { Unknown = 0, Debug, Info, Warning, Error, Fatal };

struct LogMessage {
  double stamp = 0;
  LogLevel level = LogLevel::Info;
  std::string message;
  std::string name;  // component
  std::string file;
  unsigned line = 0;
};

// NTP-style heartbeat: t0 = send_time of the request, t1/t2 = receive/send of the answer.
struct Heartbeat {
  std::string sender;
  double send_time = 0;          // s, sender wall clock
  double echo_send_time = 0;     // s, the peer's send_time this answers, 0 if none
  double echo_receive_time = 0;  // s, when this side received the peer's, 0 if none
};

struct StreamStats {
  std::string topic;
  double rate = 0;       // Hz
  double bandwidth = 0;  // bytes/s
  std::uint64_t sent = 0;
  std::uint64_t dropped = 0;
  std::uint64_t sequence_gaps = 0;
  double latency_p50 = 0;  // ms
  double latency_p95 = 0;  // ms
};

struct Stats {
  double stamp = 0;
  std::vector<StreamStats> streams;
  double perception_rate = 0;  // Hz
  double perception_p50 = 0;   // ms
  double perception_p95 = 0;   // ms
  std::uint64_t recorder_dropped = 0;
  std::uint64_t malformed = 0;
};

// Who issued which command and how it ended; broadcast to every console.
struct CommandNotice {
  double stamp = 0;
  std::string client;
  std::uint64_t command_id = 0;
  std::string command;  // readable summary, e.g. "StartSkill LookForPerson"
  int code = 0;         // ErrorCode of the reply
  std::string message;
};

}  // namespace heed::net
