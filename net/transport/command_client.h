#pragma once
// A console's command link: a DEALER socket on its own thread with the Lazy Pirate pattern
// (timeout, retry over a fresh socket, give up with an error), heartbeats to the robot and
// back, and a link estimate: up/down, round-trip time and the clock offset between the two
// machines (NTP style from the heartbeat times) so end-to-end latency can be shown.
// Threading: send(), link() and shutdown() from any thread (send() calls are serialised).
// shutdown() ends the link while a send() waits (that send returns "shut down"); destroy the
// client only once no thread is inside one of its calls — shutdown() first, then destroy.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "core/common/result.h"
#include "net/command.h"
#include "net/link_status.h"
#include "net/transport/security.h"

namespace heed::net {

struct CommandClientOptions {
  std::string endpoint;                     // the server's endpoint()
  std::string name = "console";             // shown to other consoles
  std::chrono::milliseconds timeout{1000};  // per try
  int retries = 3;                          // tries before giving up
  std::chrono::milliseconds heartbeat_interval{500};
  int heartbeat_liveness = 3;                  // missed heartbeats → link down
  std::int64_t max_message_size = 16ll << 20;  // bytes, both ways
  ClientSecurity security;
  core::Status validate() const;
};

class CommandClient {
 public:
  static core::Result<std::unique_ptr<CommandClient>> create(const CommandClientOptions& options);
  ~CommandClient();
  CommandClient(const CommandClient&) = delete;
  CommandClient& operator=(const CommandClient&) = delete;

  // Sends a command and waits for its reply (the reply may itself carry an error code).
  // An Error means no reply at all: too large, timed out after the retries, or shut down.
  core::Result<Reply> send(CommandBody body);
  LinkStatus link() const;
  // Stops the link thread; a send() waiting now, and every later one, returns an Error that
  // says the link was shut down. Idempotent; the destructor calls it.
  void shutdown();

 private:
  CommandClient();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heed::net
