#include "robot/agents/remote_agent.h"

#include <zmq.hpp>

#include <chrono>

namespace heed::robot {

namespace {
constexpr std::size_t kQueue = 256;             // messages waiting per direction
constexpr const char* kToName = "name:";        // frame 1 of a message to an agent by name
constexpr const char* kToService = "service:";  // … to every agent offering a service

bool startsWith(const std::string& s, const char* prefix, std::string& rest) {
  const std::string p(prefix);
  if (s.rfind(p, 0) != 0) return false;
  rest = s.substr(p.size());
  return !rest.empty();
}
}  // namespace

// Frames: [address][AgentMessage bytes]. The socket is used by the I/O thread alone; send()
// only queues.
class RemoteLink {
 public:
  static core::Result<std::unique_ptr<RemoteLink>> open(const std::string& endpoint, bool bind,
                                                        Facilitator& here) {
    std::unique_ptr<RemoteLink> l(new RemoteLink(here));
    try {
      l->sock_.set(zmq::sockopt::linger, 0);
      if (bind) {
        l->sock_.bind(endpoint);
        l->endpoint_ = l->sock_.get(zmq::sockopt::last_endpoint);
      } else {
        l->sock_.connect(endpoint);
        l->endpoint_ = endpoint;
      }
    } catch (const zmq::error_t& e) {
      return core::makeError("agent link " + endpoint + ": " + e.what());
    }
    l->thread_ = std::thread([p = l.get()] { p->run(); });
    return l;
  }
  ~RemoteLink() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  bool send(std::string address, std::string bytes) {
    std::lock_guard lk(mu_);
    if (out_.size() >= kQueue) {
      ++counters_.dropped;
      return false;
    }
    out_.emplace_back(std::move(address), std::move(bytes));
    return true;
  }
  const std::string& endpoint() const { return endpoint_; }
  RemoteLinkCounters counters() const {
    std::lock_guard lk(mu_);
    return counters_;
  }

 private:
  explicit RemoteLink(Facilitator& here) : sock_(ctx_, zmq::socket_type::pair), here_(here) {}

  void run() {
    while (!stop_) {
      zmq::pollitem_t item{sock_.handle(), 0, ZMQ_POLLIN, 0};
      zmq::poll(&item, 1, std::chrono::milliseconds(5));
      receiveAll();
      sendAll();
    }
  }
  void receiveAll() {
    zmq::message_t address, body;
    while (sock_.recv(address, zmq::recv_flags::dontwait)) {
      const bool two = address.more() && sock_.recv(body, zmq::recv_flags::dontwait);
      while (sock_.get(zmq::sockopt::rcvmore)) (void)sock_.recv(body, zmq::recv_flags::dontwait);
      deliver(two ? address.to_string() : std::string(), body.to_string_view());
    }
  }
  void deliver(const std::string& address, std::string_view bytes) {
    auto m = decodeAgentMessage(bytes);
    std::string to;
    enum { kDelivered, kUndelivered, kMalformed } outcome = kMalformed;
    if (m.ok() && startsWith(address, kToName, to))
      outcome = here_.sendTo(to, *m) ? kDelivered : kUndelivered;
    else if (m.ok() && startsWith(address, kToService, to))
      outcome = here_.sendToService(to, *m) > 0 ? kDelivered : kUndelivered;
    std::lock_guard lk(mu_);
    if (outcome == kDelivered)
      ++counters_.received;
    else if (outcome == kUndelivered)
      ++counters_.undelivered;
    else
      ++counters_.malformed;
  }
  void sendAll() {
    std::deque<std::pair<std::string, std::string>> batch;
    {
      std::lock_guard lk(mu_);
      batch.swap(out_);
    }
    std::uint64_t sent = 0, dropped = 0;
    for (auto& [address, bytes] : batch) {
      // No peer yet (or its queue is full): drop and count, never wait.
      const bool ok =
          sock_.send(zmq::buffer(address), zmq::send_flags::sndmore | zmq::send_flags::dontwait) &&
          sock_.send(zmq::buffer(bytes), zmq::send_flags::dontwait);
      ok ? ++sent : ++dropped;
    }
    std::lock_guard lk(mu_);
    counters_.sent += sent;
    counters_.dropped += dropped;
  }

  zmq::context_t ctx_{1};
  zmq::socket_t sock_;
  Facilitator& here_;
  std::string endpoint_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mu_;
  std::deque<std::pair<std::string, std::string>> out_;
  RemoteLinkCounters counters_;
};

// --- proxy -------------------------------------------------------------------------------

RemoteAgentProxy::RemoteAgentProxy(std::string name, std::vector<std::string> services)
    : Agent(std::move(name), std::move(services), 100.0, 256) {}

RemoteAgentProxy::~RemoteAgentProxy() = default;

core::Result<std::unique_ptr<RemoteAgentProxy>> RemoteAgentProxy::connect(
    std::string name, std::vector<std::string> services, const std::string& endpoint,
    Facilitator& here) {
  std::unique_ptr<RemoteAgentProxy> p(new RemoteAgentProxy(std::move(name), std::move(services)));
  auto link = RemoteLink::open(endpoint, false, here);
  if (!link) return link.error();
  p->link_ = std::move(*link);
  return p;
}

void RemoteAgentProxy::handle(const AgentMessage& m) {
  (void)link_->send(kToName + name(), encode(m));
}

RemoteLinkCounters RemoteAgentProxy::linkCounters() const { return link_->counters(); }

// --- host --------------------------------------------------------------------------------

namespace {
// Registered in the host process under one of the robot's services: forwards to it.
class Uplink final : public Agent {
 public:
  Uplink(const std::string& service, RemoteLink& link)
      : Agent("uplink." + service, {service}, 100.0, 256), service_(service), link_(link) {}

 private:
  void handle(const AgentMessage& m) override {
    (void)link_.send(kToService + service_, encode(m));
  }
  void tick(double) override {}
  std::string service_;
  RemoteLink& link_;
};
}  // namespace

RemoteAgentHost::~RemoteAgentHost() = default;

core::Result<std::unique_ptr<RemoteAgentHost>> RemoteAgentHost::bind(const std::string& endpoint,
                                                                     Facilitator& here) {
  std::unique_ptr<RemoteAgentHost> h(new RemoteAgentHost);
  auto link = RemoteLink::open(endpoint, true, here);
  if (!link) return link.error();
  h->link_ = std::move(*link);
  return h;
}

std::string RemoteAgentHost::endpoint() const { return link_->endpoint(); }

std::unique_ptr<Agent> RemoteAgentHost::uplink(const std::string& service) {
  return std::make_unique<Uplink>(service, *link_);
}

RemoteLinkCounters RemoteAgentHost::linkCounters() const { return link_->counters(); }

}  // namespace heed::robot
