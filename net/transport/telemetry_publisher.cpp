#include "net/transport/telemetry_publisher.h"

#include <cstring>
#include <mutex>

#include "net/detail/zmq_common.h"

namespace heed::net {

core::Status TelemetryPublisherOptions::validate() const {
  if (send_hwm < 1) return core::makeError("send_hwm must be at least 1 message");
  if (endpoint.empty()) return core::makeError("the telemetry endpoint is empty");
  return security.validate(endpoint);
}

struct TelemetryPublisher::Impl {
  zmq::context_t ctx{1};
  std::unique_ptr<detail::ZapHandler> zap;
  std::unique_ptr<zmq::socket_t> pub;
  std::string endpoint;
  mutable std::mutex mu;
  std::map<std::string, TopicCounters, std::less<>> topics;
  std::map<std::string, std::uint64_t, std::less<>> sequence;
  std::string buf;

  ~Impl() {
    {
      std::lock_guard lk(mu);
      if (pub) pub->close();
    }
    ctx.shutdown();
    if (zap) zap->join();
  }
};

namespace {
// Appends a Header {sequence = 2, publish_time = 4} as field 1: protobuf merges repeated
// occurrences of an embedded message, so the receiver sees one Header with these set.
void appendHeaderPatch(std::string& out, std::uint64_t seq, double publish_time) {
  char body[32];
  std::size_t n = 0;
  body[n++] = 0x10;  // field 2, varint
  for (std::uint64_t v = seq;; v >>= 7) {
    if (v < 0x80) {
      body[n++] = static_cast<char>(v);
      break;
    }
    body[n++] = static_cast<char>((v & 0x7f) | 0x80);
  }
  body[n++] = 0x21;  // field 4, fixed64
  std::memcpy(body + n, &publish_time, 8);
  n += 8;
  out.push_back(0x0a);  // field 1, length-delimited
  out.push_back(static_cast<char>(n));
  out.append(body, n);
}
}  // namespace

TelemetryPublisher::TelemetryPublisher() : impl_(std::make_unique<Impl>()) {}
TelemetryPublisher::~TelemetryPublisher() = default;

core::Result<std::unique_ptr<TelemetryPublisher>> TelemetryPublisher::create(
    const TelemetryPublisherOptions& o) {
  if (auto st = o.validate(); !st) return core::makeError("telemetry publisher: " + st.message());
  auto keys = detail::acceptedKeys(o.security);
  if (!keys) return core::makeError("telemetry publisher: " + keys.message());
  std::unique_ptr<TelemetryPublisher> p(new TelemetryPublisher());
  auto& I = *p->impl_;
  try {
    I.zap = std::make_unique<detail::ZapHandler>(I.ctx, std::move(*keys), o.security.curve);
    I.pub = std::make_unique<zmq::socket_t>(I.ctx, zmq::socket_type::pub);
    I.pub->set(zmq::sockopt::linger, 0);
    I.pub->set(zmq::sockopt::sndhwm, o.send_hwm);
    detail::applyServerSecurity(*I.pub, o.security);
    I.pub->bind(detail::bindSpelling(o.endpoint));
    I.endpoint = I.pub->get(zmq::sockopt::last_endpoint);
  } catch (const zmq::error_t& e) {
    return core::makeError("telemetry publisher cannot bind " + o.endpoint + ": " + e.what());
  }
  return p;
}

std::string TelemetryPublisher::endpoint() const { return impl_->endpoint; }

bool TelemetryPublisher::publish(std::string_view topic, std::string_view payload) {
  auto& I = *impl_;
  std::lock_guard lk(I.mu);
  auto it = I.topics.find(topic);
  if (it == I.topics.end()) it = I.topics.emplace(std::string(topic), TopicCounters{}).first;
  auto& seq = I.sequence[std::string(topic)];
  I.buf.assign(payload);
  appendHeaderPatch(I.buf, ++seq, detail::wallTime());
  try {
    if (!I.pub) return false;
    if (!I.pub->send(zmq::buffer(topic), zmq::send_flags::sndmore | zmq::send_flags::dontwait) ||
        !I.pub->send(zmq::buffer(I.buf), zmq::send_flags::dontwait)) {
      ++it->second.dropped;
      return false;
    }
  } catch (const zmq::error_t&) {
    ++it->second.dropped;
    return false;
  }
  ++it->second.sent;
  it->second.bytes += topic.size() + I.buf.size();
  return true;
}

PublisherStats TelemetryPublisher::stats() const {
  PublisherStats s;
  {
    std::lock_guard lk(impl_->mu);
    for (const auto& [k, v] : impl_->topics) s.topics[k] = v;
  }
  if (impl_->zap) s.rejected_clients = impl_->zap->rejected();
  return s;
}

}  // namespace heed::net
