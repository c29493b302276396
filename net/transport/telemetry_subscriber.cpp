#include "net/transport/telemetry_subscriber.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include "net/codec/telemetry_codec.h"
#include "net/detail/zmq_common.h"
#include "net/protocol.h"

namespace heed::net {

core::Status TelemetrySubscriberOptions::validate() const {
  if (endpoint.empty()) return core::makeError("the telemetry endpoint to connect to is empty");
  if (receive_hwm < 1) return core::makeError("receive_hwm must be at least 1 message");
  if (max_message_size < 1024) return core::makeError("max_message_size must be at least 1 KiB");
  if (mailbox_capacity < 1) return core::makeError("mailbox_capacity must be at least 1");
  return security.validate(endpoint);
}

struct TelemetrySubscriber::Impl {
  TelemetrySubscriberOptions o;
  zmq::context_t ctx{1};
  std::thread thread;
  detail::ProblemLog problems{"telemetry subscriber"};
  mutable std::mutex mu;
  std::condition_variable cv;
  std::deque<TelemetryMessage> mailbox;
  std::map<std::string, SubscriberTopicStats> topics;
  std::map<std::string, std::uint64_t> last_seq;
  std::uint64_t mailbox_dropped = 0;
  std::uint64_t version_mismatches = 0;
  std::uint32_t publisher_protocol = 0;

  // libzmq does not reconnect a SUB that dropped a link over an oversized or malformed
  // message, which would stall telemetry for good: watch for disconnects and reconnect.
  void run(zmq::socket_t sub) {
    try {
      const std::string monitor =
          "inproc://heed-sub-monitor-" + std::to_string(reinterpret_cast<std::uintptr_t>(this));
      zmq_socket_monitor(sub.handle(), monitor.c_str(), ZMQ_EVENT_DISCONNECTED);
      zmq::socket_t mon(ctx, zmq::socket_type::pair);
      mon.set(zmq::sockopt::linger, 0);
      mon.connect(monitor);
      std::optional<std::chrono::steady_clock::time_point> reconnect_at;
      while (true) {
        zmq::pollitem_t items[] = {{sub.handle(), 0, ZMQ_POLLIN, 0},
                                   {mon.handle(), 0, ZMQ_POLLIN, 0}};
        zmq::poll(items, 2,
                  reconnect_at ? std::chrono::milliseconds(20) : std::chrono::milliseconds(-1));
        const auto now = std::chrono::steady_clock::now();
        if (items[1].revents & ZMQ_POLLIN) {
          zmq::message_t event, address;
          if (mon.recv(event) && event.more()) (void)mon.recv(address);
          problems.report("link-dropped", "the link to " + o.endpoint +
                                              " was dropped (oversized or malformed data, or the "
                                              "publisher went away); reconnecting");
          reconnect_at = now + std::chrono::milliseconds(100);
        }
        if (reconnect_at && now >= *reconnect_at) {
          try {
            sub.disconnect(o.endpoint);
          } catch (const zmq::error_t& e) {
            if (e.num() == ETERM) throw;
          }
          sub.connect(o.endpoint);
          reconnect_at.reset();
        }
        if (items[0].revents & ZMQ_POLLIN) receiveOne(sub);
      }
    } catch (const zmq::error_t&) {
      // ETERM: shutting down.
    } catch (const std::exception& e) {
      problems.report("thread", std::string("receive thread stopped: ") + e.what());
    }
  }

  // One [topic][payload] message: checked, counted, handed to the callback or the mailbox.
  void receiveOne(zmq::socket_t& sub) {
    zmq::message_t topic, payload;
    if (!sub.recv(topic, zmq::recv_flags::dontwait)) return;
    if (!topic.more()) {
      problems.report("single-frame", "a message without a payload frame was ignored");
      return;
    }
    if (!sub.recv(payload)) return;
    bool extra = false;
    while (payload.more()) {  // drain frames beyond [topic][payload]
      zmq::message_t junk;
      if (!sub.recv(junk)) break;
      extra = true;
      if (!junk.more()) break;
    }
    if (extra) {
      problems.report("extra-frames", "a message with more than two frames was ignored");
      return;
    }
    TelemetryMessage m;
    m.receive_time = detail::wallTime();
    m.topic = topic.to_string();
    m.payload = payload.to_string();
    auto info = peekHeader(m.payload);
    if (!info) {
      problems.report("malformed", "malformed message on '" + m.topic + "': " + info.message());
      return;
    }
    m.info = std::move(*info);
    count(m);
    if (o.on_message) {
      try {
        o.on_message(m);
      } catch (const std::exception& e) {
        problems.report("callback", std::string("the message callback threw: ") + e.what());
      }
      return;
    }
    std::lock_guard lk(mu);
    if (mailbox.size() >= o.mailbox_capacity) {
      mailbox.pop_front();
      ++mailbox_dropped;
    }
    mailbox.push_back(std::move(m));
    cv.notify_one();
  }

  // Per-topic counts, sequence gaps, latency and the publisher's protocol version.
  void count(const TelemetryMessage& m) {
    std::lock_guard lk(mu);
    auto& t = topics[m.topic];
    ++t.received;
    t.bytes += m.payload.size();
    t.last_latency_ms = (m.receive_time - m.info.publish_time) * 1e3;
    auto& last = last_seq[m.topic];
    if (last && m.info.sequence > last + 1) t.gaps += m.info.sequence - last - 1;
    last = m.info.sequence;
    publisher_protocol = m.info.protocol_version;
    if (m.info.protocol_version != kProtocolVersion) ++version_mismatches;
  }

  ~Impl() {
    ctx.shutdown();
    if (thread.joinable()) thread.join();
  }
};

TelemetrySubscriber::TelemetrySubscriber() : impl_(std::make_unique<Impl>()) {}
TelemetrySubscriber::~TelemetrySubscriber() = default;

core::Result<std::unique_ptr<TelemetrySubscriber>> TelemetrySubscriber::create(
    TelemetrySubscriberOptions o) {
  if (auto st = o.validate(); !st) return core::makeError("telemetry subscriber: " + st.message());
  std::unique_ptr<TelemetrySubscriber> s(new TelemetrySubscriber());
  auto& I = *s->impl_;
  I.o = std::move(o);
  try {
    zmq::socket_t sub(I.ctx, zmq::socket_type::sub);
    sub.set(zmq::sockopt::linger, 0);
    sub.set(zmq::sockopt::rcvhwm, I.o.receive_hwm);
    sub.set(zmq::sockopt::maxmsgsize, I.o.max_message_size);
    detail::applyClientSecurity(sub, I.o.security);
    if (I.o.topics.empty()) sub.set(zmq::sockopt::subscribe, "");
    for (const auto& t : I.o.topics) sub.set(zmq::sockopt::subscribe, t);
    sub.connect(I.o.endpoint);
    I.thread = std::thread([&I, sock = std::move(sub)]() mutable { I.run(std::move(sock)); });
  } catch (const zmq::error_t& e) {
    return core::makeError("telemetry subscriber cannot connect to " + I.o.endpoint + ": " +
                           e.what());
  }
  return s;
}

std::optional<TelemetryMessage> TelemetrySubscriber::receive(std::chrono::milliseconds timeout) {
  std::unique_lock lk(impl_->mu);
  if (!impl_->cv.wait_for(lk, timeout, [&] { return !impl_->mailbox.empty(); }))
    return std::nullopt;
  TelemetryMessage m = std::move(impl_->mailbox.front());
  impl_->mailbox.pop_front();
  return m;
}

SubscriberStats TelemetrySubscriber::stats() const {
  SubscriberStats s;
  std::lock_guard lk(impl_->mu);
  s.topics = impl_->topics;
  s.links_dropped = impl_->problems.count("link-dropped");
  s.malformed = impl_->problems.total() - s.links_dropped;
  s.mailbox_dropped = impl_->mailbox_dropped;
  s.version_mismatches = impl_->version_mismatches;
  s.publisher_protocol = impl_->publisher_protocol;
  return s;
}

}  // namespace heed::net
