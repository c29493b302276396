#include "net/detail/zmq_common.h"

#include <chrono>
#include <iostream>

namespace heed::net::detail {

std::string bindSpelling(const std::string& e) {
  if (e.size() > 2 && e.compare(e.size() - 2, 2, ":0") == 0) return e.substr(0, e.size() - 1) + "*";
  return e;
}

core::Result<std::set<std::string>> acceptedKeys(const ServerSecurity& s) {
  std::set<std::string> keys(s.authorized_keys.begin(), s.authorized_keys.end());
  if (!s.authorized_keys_file.empty()) {
    auto f = loadAuthorizedKeys(s.authorized_keys_file);
    if (!f) return f.error();
    keys.insert(f->begin(), f->end());
  }
  return keys;
}

ZapHandler::ZapHandler(zmq::context_t& ctx, std::set<std::string> keys, bool curve)
    : ctx_(ctx), keys_(std::move(keys)), curve_(curve) {
  thread_ = std::thread([this] { run(); });
  // The handler must be bound before any server socket authenticates a peer.
  while (!ready_) std::this_thread::yield();
}

ZapHandler::~ZapHandler() { join(); }

void ZapHandler::join() {
  if (thread_.joinable()) thread_.join();
}

void ZapHandler::run() {
  try {
    zmq::socket_t rep(ctx_, zmq::socket_type::rep);
    rep.set(zmq::sockopt::linger, 0);
    rep.bind("inproc://zeromq.zap.01");
    ready_ = true;
    while (true) {
      std::vector<zmq::message_t> req;
      do {
        zmq::message_t m;
        if (!rep.recv(m)) break;
        req.push_back(std::move(m));
      } while (req.back().more());
      if (req.size() < 6) continue;  // REP must answer; malformed requests cannot come from libzmq
      const std::string mechanism = req[5].to_string();
      const std::string address = req[3].to_string();
      bool ok = false;
      if (curve_ && mechanism == "CURVE" && req.size() >= 7 && req[6].size() == 32) {
        char z85[41];
        zmq_z85_encode(z85, static_cast<const std::uint8_t*>(req[6].data()), 32);
        ok = keys_.count(z85) > 0;
      } else if (!curve_ && mechanism == "NULL") {
        ok = address.rfind("127.", 0) == 0 || address == "::1";
      }
      (ok ? accepted_ : rejected_)++;
      const char* code = ok ? "200" : "400";
      rep.send(zmq::buffer(std::string("1.0")), zmq::send_flags::sndmore);
      rep.send(req[1], zmq::send_flags::sndmore);
      rep.send(zmq::buffer(std::string(code)), zmq::send_flags::sndmore);
      rep.send(zmq::buffer(std::string(ok ? "OK" : "client key not authorized")),
               zmq::send_flags::sndmore);
      rep.send(zmq::buffer(std::string(ok ? "client" : "")), zmq::send_flags::sndmore);
      rep.send(zmq::message_t(), zmq::send_flags::none);
    }
  } catch (const zmq::error_t&) {
    // ETERM: the owner shut the context down.
  }
  ready_ = true;
}

void applyServerSecurity(zmq::socket_t& s, const ServerSecurity& sec) {
  s.set(zmq::sockopt::zap_domain, "heed");
  if (!sec.curve) return;
  s.set(zmq::sockopt::curve_server, true);
  s.set(zmq::sockopt::curve_secretkey, sec.server.secret_key);
}

void applyClientSecurity(zmq::socket_t& s, const ClientSecurity& sec) {
  if (!sec.curve) return;
  s.set(zmq::sockopt::curve_serverkey, sec.server_public_key);
  s.set(zmq::sockopt::curve_publickey, sec.client.public_key);
  s.set(zmq::sockopt::curve_secretkey, sec.client.secret_key);
}

void ProblemLog::report(const std::string& kind, const std::string& message) {
  std::lock_guard lk(mu_);
  if (counts_[kind]++ == 0)
    std::cerr << who_ << ": " << message << " (further '" << kind
              << "' problems are counted, not logged)\n";
}

std::uint64_t ProblemLog::count(const std::string& kind) const {
  std::lock_guard lk(mu_);
  auto it = counts_.find(kind);
  return it == counts_.end() ? 0 : it->second;
}

std::uint64_t ProblemLog::total() const {
  std::lock_guard lk(mu_);
  std::uint64_t n = 0;
  for (const auto& [k, v] : counts_) n += v;
  return n;
}

double wallTime() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

}  // namespace heed::net::detail
