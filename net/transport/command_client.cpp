#include "net/transport/command_client.h"

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "net/codec/command_codec.h"
#include "net/detail/zmq_common.h"

namespace heed::net {

core::Status CommandClientOptions::validate() const {
  if (endpoint.empty()) return core::makeError("the command endpoint to connect to is empty");
  if (timeout.count() <= 0) return core::makeError("timeout must be positive");
  if (retries < 1) return core::makeError("retries must be at least 1");
  if (heartbeat_interval.count() <= 0)
    return core::makeError("heartbeat_interval must be positive");
  if (heartbeat_liveness < 1) return core::makeError("heartbeat_liveness must be at least 1");
  if (max_message_size < 1024) return core::makeError("max_message_size must be at least 1 KiB");
  return security.validate(endpoint);
}

struct CommandClient::Impl {
  using Clock = std::chrono::steady_clock;
  CommandClientOptions o;
  zmq::context_t ctx{1};
  std::thread thread;
  std::mutex send_mu;  // one command in flight
  mutable std::mutex mu;
  std::condition_variable cv;
  std::atomic<bool> stopping{false};  // set under mu, so send() sees it before it waits
  std::once_flag shutdown_once;
  // The request in flight (guarded by mu).
  std::optional<std::string> outgoing;  // bytes to send, taken by the thread
  std::uint64_t pending_id = 0;
  std::optional<core::Result<Reply>> result;
  std::uint64_t next_id = 1;
  LinkStatus link;
  Clock::time_point last_heard{};
  bool offset_init = false;

  std::unique_ptr<zmq::socket_t> makeSocket() {
    auto s = std::make_unique<zmq::socket_t>(ctx, zmq::socket_type::dealer);
    s->set(zmq::sockopt::linger, 0);
    s->set(zmq::sockopt::maxmsgsize, o.max_message_size);
    s->set(zmq::sockopt::routing_id,
           o.name + "-" + std::to_string(reinterpret_cast<std::uintptr_t>(this) & 0xffff) + "-" +
               std::to_string(link.reconnects));
    detail::applyClientSecurity(*s, o.security);
    s->connect(o.endpoint);
    return s;
  }

  void onReply(const Reply& r, double t3) {
    std::lock_guard lk(mu);
    last_heard = Clock::now();
    if (r.heartbeat && r.heartbeat->echo_send_time == 0) {  // the server's own heartbeat
      ++link.server_heartbeats;
      return;
    }
    if (r.heartbeat) {
      const auto& h = *r.heartbeat;
      const double t0 = h.echo_send_time, t1 = h.echo_receive_time, t2 = h.send_time;
      link.rtt_ms = ((t3 - t0) - (t2 - t1)) * 1e3;
      const double offset = ((t1 - t0) + (t2 - t3)) / 2;
      link.clock_offset_s = offset_init ? 0.8 * link.clock_offset_s + 0.2 * offset : offset;
      offset_init = true;
      ++link.heartbeats_answered;
      return;
    }
    // id 0: the server could not read the command; it can only be the one in flight.
    if (pending_id && (r.id == pending_id || r.id == 0) && !result) {
      result = r;
      cv.notify_all();
    }
  }

  void run() {
    try {
      auto sock = makeSocket();
      auto next_beat = Clock::now();
      std::optional<std::string> inflight;
      Clock::time_point deadline{};
      int tries = 0;
      while (!stopping) {
        const auto now = Clock::now();
        {
          std::lock_guard lk(mu);
          link.up = last_heard.time_since_epoch().count() != 0 &&
                    now - last_heard < o.heartbeat_interval * o.heartbeat_liveness;
          if (outgoing) {
            inflight = std::move(outgoing);
            outgoing.reset();
            tries = 0;
            deadline = now;  // send now
          }
          if (!pending_id) inflight.reset();
        }
        if (inflight && now >= deadline) {
          if (tries == o.retries) {
            std::lock_guard lk(mu);
            result = core::Result<Reply>(core::makeError("no reply from " + o.endpoint + " after " +
                                                         std::to_string(o.retries) + " tries of " +
                                                         std::to_string(o.timeout.count()) +
                                                         " ms (robot down or link broken?)"));
            inflight.reset();
            cv.notify_all();
          } else {
            if (tries > 0) {  // Lazy Pirate: a fresh socket, then resend the same id
              std::lock_guard lk(mu);
              ++link.timeouts;
              ++link.reconnects;
            }
            if (tries > 0) sock = makeSocket();
            sock->send(zmq::buffer(*inflight), zmq::send_flags::dontwait);
            ++tries;
            {
              std::lock_guard lk(mu);
              ++link.commands_sent;
            }
            deadline = now + o.timeout;
          }
        }
        if (now >= next_beat) {
          Heartbeat hb{o.name, detail::wallTime(), 0, 0};
          sock->send(zmq::buffer(encodeCommand({0, o.name, hb})), zmq::send_flags::dontwait);
          next_beat = now + o.heartbeat_interval;
          std::lock_guard lk(mu);
          ++link.heartbeats_sent;
        }
        zmq::pollitem_t item{sock->handle(), 0, ZMQ_POLLIN, 0};
        zmq::poll(&item, 1, std::chrono::milliseconds(5));
        while (item.revents & ZMQ_POLLIN) {
          zmq::message_t m;
          if (!sock->recv(m, zmq::recv_flags::dontwait)) break;
          const double t3 = detail::wallTime();
          while (m.more()) {  // a reply is one frame; ignore anything else
            zmq::message_t junk;
            if (!sock->recv(junk, zmq::recv_flags::dontwait) || !junk.more()) break;
          }
          auto r = decodeReply(std::string_view(static_cast<const char*>(m.data()), m.size()));
          if (r) onReply(*r, t3);
        }
      }
    } catch (const zmq::error_t&) {
      // ETERM: shutting down.
    }
    failPending();
  }

  void failPending() {
    std::lock_guard lk(mu);
    if (pending_id && !result) {
      result = core::Result<Reply>(core::makeError("the command link was shut down"));
      cv.notify_all();
    }
  }

  void shutdown() {
    std::call_once(shutdown_once, [this] {
      {
        std::lock_guard lk(mu);
        stopping = true;
      }
      ctx.shutdown();
      if (thread.joinable()) thread.join();
      // A send() that registered its command after the thread's last look still gets an answer.
      failPending();
    });
  }

  ~Impl() {
    shutdown();
    // A send() woken by the shutdown still holds send_mu until it has returned.
    std::lock_guard wait_for_senders(send_mu);
  }
};

CommandClient::CommandClient() : impl_(std::make_unique<Impl>()) {}
CommandClient::~CommandClient() = default;

core::Result<std::unique_ptr<CommandClient>> CommandClient::create(const CommandClientOptions& o) {
  if (auto st = o.validate(); !st) return core::makeError("command client: " + st.message());
  std::unique_ptr<CommandClient> c(new CommandClient());
  c->impl_->o = o;
  try {
    // Fail early on an endpoint ZeroMQ cannot parse.
    zmq::socket_t probe(c->impl_->ctx, zmq::socket_type::dealer);
    probe.set(zmq::sockopt::linger, 0);
    probe.connect(o.endpoint);
  } catch (const zmq::error_t& e) {
    return core::makeError("command client cannot connect to " + o.endpoint + ": " + e.what());
  }
  c->impl_->thread = std::thread([p = c->impl_.get()] { p->run(); });
  return c;
}

core::Result<Reply> CommandClient::send(CommandBody body) {
  auto& I = *impl_;
  std::lock_guard one(I.send_mu);
  std::unique_lock lk(I.mu);
  if (I.stopping) return core::makeError("the command link is shut down");
  Command c{I.next_id++, I.o.name, std::move(body)};
  std::string bytes = encodeCommand(c);
  if (static_cast<std::int64_t>(bytes.size()) > I.o.max_message_size)
    return core::makeError(describe(c.body).substr(0, 40) + ": command of " +
                           std::to_string(bytes.size()) + " bytes exceeds the " +
                           std::to_string(I.o.max_message_size) + "-byte limit; not sent");
  I.pending_id = c.id;
  I.result.reset();
  I.outgoing = std::move(bytes);
  I.cv.wait(lk, [&] { return I.result.has_value(); });
  core::Result<Reply> r = std::move(*I.result);
  I.result.reset();
  I.pending_id = 0;
  return r;
}

void CommandClient::shutdown() { impl_->shutdown(); }

LinkStatus CommandClient::link() const {
  std::lock_guard lk(impl_->mu);
  return impl_->link;
}

}  // namespace heed::net
