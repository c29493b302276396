#pragma once
// The robot's telemetry PUB socket: [topic][payload] multipart messages to every console.
// The send high-water mark bounds memory per subscriber; a slow or dead console loses
// messages (it sees sequence gaps) and never slows the robot. publish() stamps each heed.v1
// message's Header with a per-topic sequence number and the publish time.
// Threading: publish() and stats() are thread-safe and never block.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "core/common/result.h"
#include "net/transport/security.h"

namespace heed::net {

struct TelemetryPublisherOptions {
  std::string endpoint = "tcp://127.0.0.1:0";  // port 0 = an ephemeral port (see endpoint())
  int send_hwm = 100;                          // messages queued per subscriber, then dropped
  ServerSecurity security;
  core::Status validate() const;
};

struct TopicCounters {
  std::uint64_t sent = 0;
  std::uint64_t bytes = 0;
  std::uint64_t dropped = 0;  // publish() could not hand the message to ZeroMQ
};

struct PublisherStats {
  std::map<std::string, TopicCounters> topics;
  std::uint64_t rejected_clients = 0;  // refused by the ZAP handler (unknown CURVE key)
};

class TelemetryPublisher {
 public:
  static core::Result<std::unique_ptr<TelemetryPublisher>> create(
      const TelemetryPublisherOptions& options);
  ~TelemetryPublisher();
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  std::string endpoint() const;  // the bound endpoint, e.g. "tcp://127.0.0.1:41234"
  // `payload` must be a heed.v1 message whose field 1 is a Header (all telemetry messages);
  // its sequence and publish_time are set here. false = dropped (counted).
  bool publish(std::string_view topic, std::string_view payload);
  PublisherStats stats() const;

 private:
  TelemetryPublisher();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heed::net
