#pragma once
// Shared ZeroMQ plumbing of the endpoints (private to net/: includes zmq.hpp): the ZAP
// handler that admits only listed CURVE client keys, socket security setup, endpoint
// spelling, and "count every problem, log each kind once".
#include <atomic>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include <zmq.hpp>

#include "core/common/result.h"
#include "net/transport/security.h"

namespace heed::net::detail {

// "tcp://host:0" → "tcp://host:*" (ZeroMQ's spelling of an ephemeral port).
std::string bindSpelling(const std::string& endpoint);

// Collects the accepted keys (list + file). Error if the file cannot be read.
core::Result<std::set<std::string>> acceptedKeys(const ServerSecurity& s);

// Runs on its own thread inside `ctx`; stops when the context is shut down (join() after).
class ZapHandler {
 public:
  ZapHandler(zmq::context_t& ctx, std::set<std::string> keys, bool curve);
  ~ZapHandler();
  void join();
  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t rejected() const { return rejected_; }

 private:
  void run();
  zmq::context_t& ctx_;
  std::set<std::string> keys_;
  bool curve_;
  std::atomic<std::uint64_t> accepted_{0}, rejected_{0};
  std::atomic<bool> ready_{false};
  std::thread thread_;
};

void applyServerSecurity(zmq::socket_t& s, const ServerSecurity& sec);
void applyClientSecurity(zmq::socket_t& s, const ClientSecurity& sec);

// Counts problems by kind; the first of each kind goes to stderr, later ones are only counted.
class ProblemLog {
 public:
  explicit ProblemLog(std::string who) : who_(std::move(who)) {}
  void report(const std::string& kind, const std::string& message);
  std::uint64_t count(const std::string& kind) const;
  std::uint64_t total() const;

 private:
  std::string who_;
  mutable std::mutex mu_;
  std::map<std::string, std::uint64_t> counts_;
};

double wallTime();  // s since the Unix epoch

}  // namespace heed::net::detail
