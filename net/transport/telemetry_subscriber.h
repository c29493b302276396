#pragma once
// A console's telemetry SUB socket. Its own thread receives [topic][payload] messages, reads
// each Header (sequence → gaps, publish time → latency) and hands the message to a callback
// or a bounded mailbox (oldest dropped when full, counted). Malformed messages are counted
// and logged once per kind; a message above max_message_size makes ZeroMQ drop the link
// (ZMQ_MAXMSGSIZE), after which the subscriber reconnects by itself.
// Threading: receive() and stats() from any thread; the callback runs on the subscriber's
// thread. Destruction stops the thread (context shutdown → join), also while receiving.
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "net/telemetry_messages.h"
#include "net/transport/security.h"

namespace heed::net {

struct TelemetryMessage {
  std::string topic;
  std::string payload;      // the heed.v1 message (decode with net/codec)
  MessageInfo info;         // its Header
  double receive_time = 0;  // s, this machine's wall clock
};

struct TelemetrySubscriberOptions {
  std::string endpoint;             // the publisher's endpoint()
  std::vector<std::string> topics;  // prefixes; empty = everything
  int receive_hwm = 1000;
  std::int64_t max_message_size = 64ll << 20;               // bytes; larger messages close the link
  std::size_t mailbox_capacity = 256;                       // used when no callback is set
  std::function<void(const TelemetryMessage&)> on_message;  // optional
  ClientSecurity security;
  core::Status validate() const;
};

struct SubscriberTopicStats {
  std::uint64_t received = 0;
  std::uint64_t gaps = 0;  // messages missing by sequence number
  std::uint64_t bytes = 0;
  double last_latency_ms = 0;  // receive_time − publish_time of the last message
};

struct SubscriberStats {
  std::map<std::string, SubscriberTopicStats> topics;
  std::uint64_t malformed = 0;
  std::uint64_t mailbox_dropped = 0;
  std::uint64_t links_dropped = 0;  // disconnects (oversized data, publisher gone): reconnected
  // Messages whose Header carries another protocol version than this client's
  // (kProtocolVersion): still delivered, so that a client can show what it got, but their
  // bodies may not mean what this client reads. publisher_protocol is the last version seen
  // (0 until a message arrived): a client shows "robot speaks N, this console M".
  std::uint64_t version_mismatches = 0;
  std::uint32_t publisher_protocol = 0;
  bool versionMismatch() const { return version_mismatches > 0; }
};

class TelemetrySubscriber {
 public:
  static core::Result<std::unique_ptr<TelemetrySubscriber>> create(
      TelemetrySubscriberOptions options);
  ~TelemetrySubscriber();
  TelemetrySubscriber(const TelemetrySubscriber&) = delete;
  TelemetrySubscriber& operator=(const TelemetrySubscriber&) = delete;

  // Next message from the mailbox, waiting up to `timeout`; nullopt on timeout.
  std::optional<TelemetryMessage> receive(std::chrono::milliseconds timeout);
  SubscriberStats stats() const;

 private:
  TelemetrySubscriber();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heed::net
