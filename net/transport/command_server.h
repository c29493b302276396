#pragma once
// The robot's command endpoint: a ROUTER socket (ROUTER_MANDATORY) on its own thread that
// accepts commands from several consoles, runs them one at a time through the handler,
// answers every command (malformed ones with a Malformed error), answers heartbeats and
// pings itself, sends its own heartbeat to every live console, and tells every console who issued
// what (CommandNotice on telemetry). A retried command (same client and id) is answered from a
// cache, not run twice. Threading: the handler runs on the server's thread, so commands are
// serialised; stats() and clients() from any thread. Destruction: stop → context shutdown → join.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "net/command.h"
#include "net/transport/security.h"

namespace heed::net {

class TelemetryPublisher;

struct CommandServerOptions {
  std::string endpoint = "tcp://127.0.0.1:0";  // port 0 = ephemeral (see endpoint())
  std::string name = "robot";
  std::int64_t max_message_size = 16ll << 20;  // bytes; larger messages close that link
  double client_timeout = 3.0;                 // s without a heartbeat: the console is gone
  double heartbeat_interval = 0.5;             // s between the server's own heartbeats to consoles
  ServerSecurity security;
  core::Status validate() const;
};

struct CommandServerStats {
  std::uint64_t commands = 0;          // handled by the handler
  std::uint64_t heartbeats = 0;        // received from consoles
  std::uint64_t heartbeats_sent = 0;   // the server's own, to every live console
  std::uint64_t duplicates = 0;        // retries answered from the cache
  std::uint64_t malformed = 0;         // undecodable messages (answered with an error)
  std::uint64_t unroutable = 0;        // replies to clients that had gone
  std::uint64_t rejected_clients = 0;  // refused by the ZAP handler
};

using CommandHandler = std::function<Reply(const Command&)>;

class CommandServer {
 public:
  // `notices` (optional, must outlive the server) receives a CommandNotice per command.
  static core::Result<std::unique_ptr<CommandServer>> create(const CommandServerOptions& options,
                                                             CommandHandler handler,
                                                             TelemetryPublisher* notices = nullptr);
  ~CommandServer();
  CommandServer(const CommandServer&) = delete;
  CommandServer& operator=(const CommandServer&) = delete;

  std::string endpoint() const;
  CommandServerStats stats() const;
  std::vector<std::string> clients() const;  // consoles heard from within client_timeout

 private:
  CommandServer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heed::net
