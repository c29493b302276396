#pragma once
// Link security for the ZeroMQ endpoints: CURVE key pairs (Z85 text), the file of client keys
// a server accepts, and the rule that plaintext is allowed only on loopback and only when
// asked for. Plain values and pure functions; thread-safe.
#include <string>
#include <vector>

#include "core/common/result.h"

namespace heed::net {

struct CurveKeyPair {
  std::string public_key;  // Z85, 40 characters
  std::string secret_key;  // Z85, 40 characters
  bool valid() const;
};

core::Result<CurveKeyPair> generateCurveKeyPair();
// Key files: "public <Z85>" and "secret <Z85>" lines (lines starting with '#' are comments). The
// secret file is written with mode 0600. A public-only file is written next to it as `path +
// ".pub"`.
core::Status saveKeyPair(const std::string& path, const CurveKeyPair& pair);
core::Result<CurveKeyPair> loadKeyPair(const std::string& path);
// One Z85 public key per line (optionally "public <key>", or followed by a name); lines
// starting with '#' are comments.
core::Result<std::vector<std::string>> loadAuthorizedKeys(const std::string& path);

// True for tcp://127.x.x.x, tcp://localhost, tcp://[::1], ipc:// and inproc:// endpoints.
bool isLoopbackEndpoint(const std::string& endpoint);

struct ServerSecurity {
  bool curve = true;
  CurveKeyPair server;                       // the robot's key pair
  std::vector<std::string> authorized_keys;  // client public keys (Z85) accepted
  std::string authorized_keys_file;          // read at start and added to the list
  bool allow_plaintext_on_loopback = false;  // curve = false needs this and a loopback endpoint
  core::Status validate(const std::string& endpoint) const;
};

struct ClientSecurity {
  bool curve = true;
  std::string server_public_key;  // Z85
  CurveKeyPair client;
  bool allow_plaintext_on_loopback = false;
  core::Status validate(const std::string& endpoint) const;
};

}  // namespace heed::net
