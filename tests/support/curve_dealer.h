#pragma once
// A raw ZeroMQ DEALER speaking CURVE to a command server, for the bytes no CommandClient would
// send (malformed commands, extra frames, oversized messages).
#include <string>

#include <zmq.hpp>

#include "net/transport/security.h"

namespace heed::test {

inline zmq::socket_t curveDealer(zmq::context_t& ctx, const std::string& endpoint,
                                 const std::string& server_public_key, const net::CurveKeyPair& me,
                                 int receive_timeout_ms = -1) {
  zmq::socket_t d(ctx, zmq::socket_type::dealer);
  d.set(zmq::sockopt::linger, 0);
  d.set(zmq::sockopt::rcvtimeo, receive_timeout_ms);
  d.set(zmq::sockopt::curve_serverkey, server_public_key);
  d.set(zmq::sockopt::curve_publickey, me.public_key);
  d.set(zmq::sockopt::curve_secretkey, me.secret_key);
  d.connect(endpoint);
  return d;
}

}  // namespace heed::test
