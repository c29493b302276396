#pragma once
// What agents say to each other (multi-agent paper §2): a typed message with named numbers
// and texts, so that it can cross a process boundary (encode / decode), plus, inside one
// process, a shared read-only perception result (never serialised: a remote agent receives the
// perception telemetry instead). Plain value; safe to copy between threads.
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "core/common/result.h"
#include "core/pipeline/perception_result.h"

namespace heed::robot {

// Message types and the fields each one carries.
namespace msg {
inline constexpr const char* kPerception = "Perception";  // perception (shared pointer)
inline constexpr const char* kActivate = "Activate";      // numbers: the behaviour's parameters
inline constexpr const char* kDeactivate = "Deactivate";  // –
inline constexpr const char* kFixate = "Fixate";          // x, y, z: point in odom (m)
inline constexpr const char* kApproach = "Approach";      // x, y: target in odom (m); keep (m)
inline constexpr const char* kHeading = "Heading";        // pan: direction to face (rad, base_link)
inline constexpr const char* kEvent = "Event";            // texts: type, text; numbers: track_id
}  // namespace msg

struct AgentMessage {
  std::string type;
  std::string sender;
  double stamp = 0;  // s, the sender's clock
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> texts;
  std::shared_ptr<const core::PerceptionResult> perception;  // in-process only

  double number(const std::string& key, double fallback) const;
  std::string text(const std::string& key, const std::string& fallback = {}) const;
};

// A self-delimiting byte form of everything but `perception`.
std::string encode(const AgentMessage& m);
core::Result<AgentMessage> decodeAgentMessage(std::string_view bytes);

}  // namespace heed::robot
