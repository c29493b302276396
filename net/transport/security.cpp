#include "net/transport/security.h"

#include <sys/stat.h>

#include <cctype>
#include <fstream>
#include <sstream>

#include <zmq.h>

namespace heed::net {

namespace {
bool isZ85Key(const std::string& k) {
  if (k.size() != 40) return false;
  unsigned char bin[32];
  return zmq_z85_decode(bin, k.c_str()) != nullptr;
}
std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}
core::Status plaintextRule(bool allow, const std::string& endpoint) {
  if (!allow)
    return core::makeError(
        "CURVE is off but plaintext was not asked for "
        "(allow_plaintext_on_loopback); refusing an unencrypted link");
  if (!isLoopbackEndpoint(endpoint))
    return core::makeError("plaintext is only allowed on loopback, not on " + endpoint);
  return {};
}
}  // namespace

bool CurveKeyPair::valid() const { return isZ85Key(public_key) && isZ85Key(secret_key); }

core::Result<CurveKeyPair> generateCurveKeyPair() {
  if (!zmq_has("curve")) return core::makeError("this libzmq was built without CURVE support");
  char pub[41], sec[41];
  if (zmq_curve_keypair(pub, sec) != 0)
    return core::makeError(std::string("CURVE key generation failed: ") +
                           zmq_strerror(zmq_errno()));
  return CurveKeyPair{pub, sec};
}

core::Status saveKeyPair(const std::string& path, const CurveKeyPair& pair) {
  if (!pair.valid()) return core::makeError("not a valid CURVE key pair");
  {
    std::ofstream f(path, std::ios::trunc);
    if (!f) return core::makeError("cannot write " + path);
    ::chmod(path.c_str(), 0600);
    f << "# heed CURVE key pair: keep this file secret\npublic " << pair.public_key << "\nsecret "
      << pair.secret_key << "\n";
    if (!f) return core::makeError("cannot write " + path);
  }
  std::ofstream p(path + ".pub", std::ios::trunc);
  if (!p) return core::makeError("cannot write " + path + ".pub");
  p << "# heed CURVE public key: add this line to a robot's authorized keys file\n"
    << pair.public_key << "\n";
  return {};
}

core::Result<CurveKeyPair> loadKeyPair(const std::string& path) {
  std::ifstream f(path);
  if (!f) return core::makeError("cannot read key file " + path);
  CurveKeyPair k;
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    line = trim(line);  // Z85 keys may contain '#': only whole lines are comments
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string what, key;
    s >> what >> key;
    if (what == "public")
      k.public_key = key;
    else if (what == "secret")
      k.secret_key = key;
    else
      return core::makeError(path + ":" + std::to_string(n) +
                             ": expected 'public KEY' or 'secret KEY'");
  }
  if (!isZ85Key(k.public_key))
    return core::makeError(path + ": no valid public key (40 Z85 characters)");
  if (!isZ85Key(k.secret_key))
    return core::makeError(path + ": no valid secret key (40 Z85 characters)");
  return k;
}

core::Result<std::vector<std::string>> loadAuthorizedKeys(const std::string& path) {
  std::ifstream f(path);
  if (!f) return core::makeError("cannot read authorized keys file " + path);
  std::vector<std::string> keys;
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    line = trim(line);  // Z85 keys may contain '#': only whole lines are comments
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string key;
    s >> key;
    if (key == "public") s >> key;
    if (!isZ85Key(key))
      return core::makeError(path + ":" + std::to_string(n) + ": '" + key +
                             "' is not a CURVE public key (40 Z85 characters)");
    keys.push_back(key);
  }
  return keys;
}

bool isLoopbackEndpoint(const std::string& e) {
  if (e.rfind("ipc://", 0) == 0 || e.rfind("inproc://", 0) == 0) return true;
  if (e.rfind("tcp://", 0) != 0) return false;
  const std::string host = e.substr(6);
  return host.rfind("127.", 0) == 0 || host.rfind("localhost:", 0) == 0 ||
         host.rfind("[::1]:", 0) == 0;
}

core::Status ServerSecurity::validate(const std::string& endpoint) const {
  if (!curve) return plaintextRule(allow_plaintext_on_loopback, endpoint);
  if (!zmq_has("curve")) return core::makeError("this libzmq was built without CURVE support");
  if (!server.valid()) return core::makeError("the server needs a valid CURVE key pair");
  for (const auto& k : authorized_keys)
    if (!isZ85Key(k))
      return core::makeError("authorized key '" + k + "' is not a CURVE public key");
  if (authorized_keys.empty() && authorized_keys_file.empty())
    return core::makeError("no authorized client keys: every client would be refused");
  return {};
}

core::Status ClientSecurity::validate(const std::string& endpoint) const {
  if (!curve) return plaintextRule(allow_plaintext_on_loopback, endpoint);
  if (!isZ85Key(server_public_key))
    return core::makeError("the server's public key is missing or not 40 Z85 characters");
  if (!client.valid()) return core::makeError("the client needs a valid CURVE key pair");
  return {};
}

}  // namespace heed::net
