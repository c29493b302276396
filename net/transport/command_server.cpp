#include "net/transport/command_server.h"

#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include "net/codec/command_codec.h"
#include "net/codec/telemetry_codec.h"
#include "net/detail/zmq_common.h"
#include "net/protocol.h"
#include "net/transport/telemetry_publisher.h"

namespace heed::net {

core::Status CommandServerOptions::validate() const {
  if (endpoint.empty()) return core::makeError("the command endpoint is empty");
  if (max_message_size < 1024) return core::makeError("max_message_size must be at least 1 KiB");
  if (!(client_timeout > 0)) return core::makeError("client_timeout must be positive (s)");
  if (!(heartbeat_interval > 0)) return core::makeError("heartbeat_interval must be positive (s)");
  return security.validate(endpoint);
}

struct CommandServer::Impl {
  CommandServerOptions o;
  CommandHandler handler;
  TelemetryPublisher* notices = nullptr;
  zmq::context_t ctx{1};
  std::unique_ptr<detail::ZapHandler> zap;
  std::thread thread;
  std::string endpoint;
  detail::ProblemLog problems{"command server"};
  mutable std::mutex mu;
  CommandServerStats stats;
  std::map<std::string, double> last_heard;   // client name → wall time
  std::map<std::string, std::string> routes;  // client name → its latest routing id (thread only)
  // Replies kept for retries: (client, id) → encoded reply, oldest evicted.
  std::map<std::pair<std::string, std::uint64_t>, std::string> cache;
  std::deque<std::pair<std::string, std::uint64_t>> cache_order;

  void send(zmq::socket_t& s, const zmq::message_t& identity, bool delimiter,
            const std::string& bytes) {
    try {
      s.send(zmq::buffer(identity.data(), identity.size()), zmq::send_flags::sndmore);
      if (delimiter) s.send(zmq::message_t(), zmq::send_flags::sndmore);
      s.send(zmq::buffer(bytes), zmq::send_flags::none);
    } catch (const zmq::error_t& e) {
      if (e.num() != EHOSTUNREACH) throw;
      std::lock_guard lk(mu);
      ++stats.unroutable;
    }
  }

  std::string handle(const Command& c) {
    const double t1 = detail::wallTime();
    if (const auto* hb = std::get_if<Heartbeat>(&c.body)) {
      {
        std::lock_guard lk(mu);
        ++stats.heartbeats;
        last_heard[c.client] = t1;
      }
      Reply r = Reply::success(c.id);
      r.heartbeat = Heartbeat{o.name, detail::wallTime(), hb->send_time, t1};
      return encodeReply(r);
    }
    {
      std::lock_guard lk(mu);
      last_heard[c.client] = t1;
      auto it = cache.find({c.client, c.id});
      if (it != cache.end()) {
        ++stats.duplicates;
        return it->second;
      }
    }
    Reply r;
    if (const auto* p = std::get_if<Ping>(&c.body)) {
      r = Reply::success(c.id);
      r.pong = Pong{p->send_time, t1, detail::wallTime()};
    } else if (!handler) {
      r = Reply::failure(c.id, ErrorCode::Unsupported, "this robot accepts no commands");
    } else {
      try {
        r = handler(c);
        r.id = c.id;
      } catch (const std::exception& e) {
        r = Reply::failure(c.id, ErrorCode::Internal, std::string("command failed: ") + e.what());
      }
    }
    std::string bytes = encodeReply(r);
    std::lock_guard lk(mu);
    ++stats.commands;
    cache[{c.client, c.id}] = bytes;
    cache_order.push_back({c.client, c.id});
    if (cache_order.size() > 256) {
      cache.erase(cache_order.front());
      cache_order.pop_front();
    }
    if (notices && !std::holds_alternative<Ping>(c.body))
      notices->publish(topics::kCommandNotice,
                       encodeCommandNotice({t1, c.client, c.id, describe(c.body),
                                            static_cast<int>(r.code), r.message}));
    return bytes;
  }

  // The server's own heartbeats (id 0, no echo times) to every console heard lately.
  void beat(zmq::socket_t& s) {
    std::vector<std::pair<std::string, std::string>> live;
    const double now = detail::wallTime();
    {
      std::lock_guard lk(mu);
      for (const auto& [name, route] : routes)
        if (auto it = last_heard.find(name);
            it != last_heard.end() && now - it->second <= o.client_timeout)
          live.emplace_back(name, route);
    }
    Reply r = Reply::success(0);
    r.heartbeat = Heartbeat{o.name, now, 0, 0};
    const std::string bytes = encodeReply(r);
    for (const auto& [name, route] : live) {
      send(s, zmq::message_t(route.data(), route.size()), false, bytes);
      std::lock_guard lk(mu);
      ++stats.heartbeats_sent;
    }
  }

  void run(zmq::socket_t s) {
    try {
      auto next_beat = std::chrono::steady_clock::now();
      const auto interval = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(o.heartbeat_interval));
      while (true) {
        if (std::chrono::steady_clock::now() >= next_beat) {
          beat(s);
          next_beat = std::chrono::steady_clock::now() + interval;
        }
        zmq::pollitem_t item{s.handle(), 0, ZMQ_POLLIN, 0};
        zmq::poll(&item, 1, std::chrono::duration_cast<std::chrono::milliseconds>(interval));
        if (!(item.revents & ZMQ_POLLIN)) continue;
        std::vector<zmq::message_t> frames;
        do {
          zmq::message_t m;
          if (!s.recv(m)) break;
          frames.push_back(std::move(m));
        } while (frames.back().more());
        if (frames.size() < 2) continue;
        // DEALER sends [identity][payload]; REQ-style peers add an empty delimiter.
        const bool delimiter = frames.size() == 3 && frames[1].size() == 0;
        if (frames.size() > 3 || (frames.size() == 3 && !delimiter)) {
          problems.report(
              "frames", "a command with " + std::to_string(frames.size()) + " frames was refused");
          {
            std::lock_guard lk(mu);
            ++stats.malformed;
          }
          send(s, frames[0], false,
               encodeReply(Reply::failure(0, ErrorCode::Malformed,
                                          "a command is one frame: a heed.v1.Command")));
          continue;
        }
        const auto& payload = frames.back();
        auto c = decodeCommand(
            std::string_view(static_cast<const char*>(payload.data()), payload.size()));
        if (!c) {
          problems.report("malformed", "malformed command refused: " + c.message());
          {
            std::lock_guard lk(mu);
            ++stats.malformed;
          }
          const bool version = c.message().find("protocol version") != std::string::npos;
          send(s, frames[0], delimiter,
               encodeReply(Reply::failure(
                   0, version ? ErrorCode::VersionMismatch : ErrorCode::Malformed, c.message())));
          continue;
        }
        routes[c->client] = frames[0].to_string();
        send(s, frames[0], delimiter, handle(*c));
      }
    } catch (const zmq::error_t&) {
      // ETERM: shutting down.
    } catch (const std::exception& e) {
      problems.report("thread", std::string("command thread stopped: ") + e.what());
    }
  }

  ~Impl() {
    ctx.shutdown();
    if (thread.joinable()) thread.join();
    if (zap) zap->join();
  }
};

CommandServer::CommandServer() : impl_(std::make_unique<Impl>()) {}
CommandServer::~CommandServer() = default;

core::Result<std::unique_ptr<CommandServer>> CommandServer::create(const CommandServerOptions& o,
                                                                   CommandHandler handler,
                                                                   TelemetryPublisher* notices) {
  if (auto st = o.validate(); !st) return core::makeError("command server: " + st.message());
  auto keys = detail::acceptedKeys(o.security);
  if (!keys) return core::makeError("command server: " + keys.message());
  std::unique_ptr<CommandServer> p(new CommandServer());
  auto& I = *p->impl_;
  I.o = o;
  I.handler = std::move(handler);
  I.notices = notices;
  try {
    I.zap = std::make_unique<detail::ZapHandler>(I.ctx, std::move(*keys), o.security.curve);
    zmq::socket_t s(I.ctx, zmq::socket_type::router);
    s.set(zmq::sockopt::linger, 0);
    s.set(zmq::sockopt::router_mandatory, true);
    s.set(zmq::sockopt::maxmsgsize, o.max_message_size);
    detail::applyServerSecurity(s, o.security);
    s.bind(detail::bindSpelling(o.endpoint));
    I.endpoint = s.get(zmq::sockopt::last_endpoint);
    I.thread = std::thread([&I, sock = std::move(s)]() mutable { I.run(std::move(sock)); });
  } catch (const zmq::error_t& e) {
    return core::makeError("command server cannot bind " + o.endpoint + ": " + e.what());
  }
  return p;
}

std::string CommandServer::endpoint() const { return impl_->endpoint; }

CommandServerStats CommandServer::stats() const {
  std::lock_guard lk(impl_->mu);
  CommandServerStats s = impl_->stats;
  if (impl_->zap) s.rejected_clients = impl_->zap->rejected();
  return s;
}

std::vector<std::string> CommandServer::clients() const {
  const double now = detail::wallTime();
  std::lock_guard lk(impl_->mu);
  std::vector<std::string> out;
  for (const auto& [name, t] : impl_->last_heard)
    if (now - t <= impl_->o.client_timeout) out.push_back(name);
  return out;
}

}  // namespace heed::net
