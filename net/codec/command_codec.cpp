#include "net/codec/command_codec.h"

#include <sstream>

#include "heed/v1/commands.pb.h"
#include "net/detail/pb_common.h"
#include "net/protocol.h"

namespace heed::net {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

void toPb(const Heartbeat& h, heed::v1::Heartbeat* m) {
  detail::fillHeader(m->mutable_header(), h.send_time, -1, nullptr);
  m->set_sender(h.sender);
  m->set_send_time(h.send_time);
  m->set_echo_send_time(h.echo_send_time);
  m->set_echo_receive_time(h.echo_receive_time);
}
Heartbeat fromPb(const heed::v1::Heartbeat& m) {
  return {m.sender(), m.send_time(), m.echo_send_time(), m.echo_receive_time()};
}

}  // namespace

std::string describe(const CommandBody& body) {
  return std::visit(
      Overloaded{
          [](const StartSkill& c) { return "StartSkill " + c.name; },
          [](const StopSkill& c) {
            std::string s = "StopSkill";
            if (!c.name.empty()) s.append(" ").append(c.name);
            return s;
          },
          [](const EmergencyStop& c) {
            return std::string(c.engage ? "EmergencyStop engage" : "EmergencyStop release");
          },
          [](const SetFuzzySystem& c) {
            return "SetFuzzySystem " + c.system + " (" + std::to_string(c.fll.size()) + " bytes)";
          },
          [](const SetTerm& c) {
            std::ostringstream s;
            s << "SetTerm " << c.system << "." << c.variable << "." << c.term;
            for (double p : c.parameters) s << " " << p;
            if (!c.formula.empty()) s << " Function " << c.formula;
            return s.str();
          },
          [](const SetParameter& c) { return "SetParameter " + c.key + " = " + c.value; },
          [](const GetConfig&) { return std::string("GetConfig"); },
          [](const StartRecording& c) { return "StartRecording " + c.path; },
          [](const StopRecording&) { return std::string("StopRecording"); },
          [](const Ping&) { return std::string("Ping"); },
          [](const Heartbeat&) { return std::string("Heartbeat"); },
      },
      body);
}

const char* toString(ErrorCode code) {
  switch (code) {
    case ErrorCode::Ok:
      return "ok";
    case ErrorCode::Unknown:
      return "unknown error";
    case ErrorCode::InvalidArgument:
      return "invalid argument";
    case ErrorCode::NotFound:
      return "not found";
    case ErrorCode::Busy:
      return "busy";
    case ErrorCode::Malformed:
      return "malformed";
    case ErrorCode::TooLarge:
      return "too large";
    case ErrorCode::VersionMismatch:
      return "protocol version mismatch";
    case ErrorCode::Unsupported:
      return "unsupported";
    case ErrorCode::Internal:
      return "internal error";
    case ErrorCode::Timeout:
      return "timeout";
  }
  return "?";
}

std::string encodeCommand(const Command& c) {
  heed::v1::Command m;
  m.set_protocol_version(kProtocolVersion);
  m.set_id(c.id);
  m.set_client(c.client);
  std::visit(Overloaded{
                 [&](const StartSkill& b) {
                   auto* p = m.mutable_start_skill();
                   p->set_name(b.name);
                   for (const auto& [k, v] : b.parameters) (*p->mutable_parameters())[k] = v;
                 },
                 [&](const StopSkill& b) { m.mutable_stop_skill()->set_name(b.name); },
                 [&](const EmergencyStop& b) { m.mutable_emergency_stop()->set_engage(b.engage); },
                 [&](const SetFuzzySystem& b) {
                   m.mutable_set_fuzzy_system()->set_system(b.system);
                   m.mutable_set_fuzzy_system()->set_fll(b.fll);
                 },
                 [&](const SetTerm& b) {
                   auto* p = m.mutable_set_term();
                   p->set_system(b.system);
                   p->set_variable(b.variable);
                   p->set_term(b.term);
                   p->mutable_parameters()->Add(b.parameters.begin(), b.parameters.end());
                   p->set_formula(b.formula);
                 },
                 [&](const SetParameter& b) {
                   m.mutable_set_parameter()->set_key(b.key);
                   m.mutable_set_parameter()->set_value(b.value);
                 },
                 [&](const GetConfig&) { m.mutable_get_config(); },
                 [&](const StartRecording& b) { m.mutable_start_recording()->set_path(b.path); },
                 [&](const StopRecording&) { m.mutable_stop_recording(); },
                 [&](const Ping& b) { m.mutable_ping()->set_send_time(b.send_time); },
                 [&](const Heartbeat& b) { toPb(b, m.mutable_heartbeat()); },
             },
             c.body);
  return m.SerializeAsString();
}

core::Result<Command> decodeCommand(std::string_view bytes) {
  heed::v1::Command m;
  if (auto st = detail::parseBytes(m, bytes, "Command"); !st) return st.error();
  if (m.protocol_version() != kProtocolVersion)
    return core::makeError("Command: protocol version " + std::to_string(m.protocol_version()) +
                           " is not supported (this build speaks " +
                           std::to_string(kProtocolVersion) + ")");
  Command c;
  c.id = m.id();
  c.client = m.client();
  using B = heed::v1::Command;
  switch (m.body_case()) {
    case B::kStartSkill: {
      StartSkill s{m.start_skill().name(), {}};
      for (const auto& [k, v] : m.start_skill().parameters()) s.parameters[k] = v;
      c.body = std::move(s);
      break;
    }
    case B::kStopSkill:
      c.body = StopSkill{m.stop_skill().name()};
      break;
    case B::kEmergencyStop:
      c.body = EmergencyStop{m.emergency_stop().engage()};
      break;
    case B::kSetFuzzySystem:
      c.body = SetFuzzySystem{m.set_fuzzy_system().system(), m.set_fuzzy_system().fll()};
      break;
    case B::kSetTerm: {
      const auto& p = m.set_term();
      c.body =
          SetTerm{p.system(), p.variable(), p.term(),
                  std::vector<double>(p.parameters().begin(), p.parameters().end()), p.formula()};
      break;
    }
    case B::kSetParameter:
      c.body = SetParameter{m.set_parameter().key(), m.set_parameter().value()};
      break;
    case B::kGetConfig:
      c.body = GetConfig{};
      break;
    case B::kStartRecording:
      c.body = StartRecording{m.start_recording().path()};
      break;
    case B::kStopRecording:
      c.body = StopRecording{};
      break;
    case B::kPing:
      c.body = Ping{m.ping().send_time()};
      break;
    case B::kHeartbeat:
      c.body = fromPb(m.heartbeat());
      break;
    default:
      return core::makeError("Command " + std::to_string(m.id()) + " has no body");
  }
  return c;
}

namespace {

void toPb(const ParameterInfo& p, heed::v1::ParameterInfo* m) {
  m->set_key(p.key);
  m->set_type(p.type);
  m->set_min(p.min);
  m->set_max(p.max);
  m->set_unit(p.unit);
  m->set_help(p.help);
  m->set_value(p.value);
}

ParameterInfo fromPb(const heed::v1::ParameterInfo& m) {
  return {m.key(), m.type(), m.min(), m.max(), m.unit(), m.help(), m.value()};
}

void configToPb(const Config& c, heed::v1::Config* m) {
  for (const auto& s : c.systems) {
    auto* p = m->add_systems();
    p->set_name(s.name);
    p->set_fll(s.fll);
    p->set_version(s.version);
  }
  for (const auto& [k, v] : c.parameters) (*m->mutable_parameters())[k] = v;
  detail::toPb(c.camera, m->mutable_camera());
  for (const auto& p : c.parameter_info) toPb(p, m->add_parameter_info());
  for (const auto& s : c.sonar_poses) {
    auto* p = m->add_sonar_poses();
    p->set_x(s.x);
    p->set_y(s.y);
    p->set_z(s.z);
    p->set_angle(s.angle);
  }
  for (const auto& s : c.skills) {
    auto* p = m->add_skills();
    p->set_name(s.name);
    for (const auto& q : s.parameters) toPb(q, p->add_parameters());
  }
  m->set_robot(c.robot);
}

Config configFromPb(const heed::v1::Config& m) {
  Config c;
  for (const auto& s : m.systems()) c.systems.push_back({s.name(), s.fll(), s.version()});
  for (const auto& [k, v] : m.parameters()) c.parameters[k] = v;
  c.camera = detail::fromPb(m.camera());
  for (const auto& p : m.parameter_info()) c.parameter_info.push_back(fromPb(p));
  for (const auto& s : m.sonar_poses()) c.sonar_poses.push_back({s.x(), s.y(), s.z(), s.angle()});
  for (const auto& s : m.skills()) {
    SkillInfo info{s.name(), {}};
    for (const auto& q : s.parameters()) info.parameters.push_back(fromPb(q));
    c.skills.push_back(std::move(info));
  }
  c.robot = m.robot();
  return c;
}

}  // namespace

std::string encodeReply(const Reply& r) {
  heed::v1::Reply m;
  m.set_protocol_version(kProtocolVersion);
  m.set_id(r.id);
  m.set_code(static_cast<heed::v1::ErrorCode>(r.code == ErrorCode::Timeout
                                                  ? static_cast<int>(ErrorCode::Unknown)
                                                  : static_cast<int>(r.code)));
  m.set_message(r.message);
  m.set_system_version(r.system_version);
  if (r.config) {
    configToPb(*r.config, m.mutable_config());
  } else if (r.pong) {
    auto* p = m.mutable_pong();
    p->set_echo_send_time(r.pong->echo_send_time);
    p->set_receive_time(r.pong->receive_time);
    p->set_send_time(r.pong->send_time);
  } else if (r.heartbeat) {
    toPb(*r.heartbeat, m.mutable_heartbeat());
  }
  return m.SerializeAsString();
}

core::Result<Reply> decodeReply(std::string_view bytes) {
  heed::v1::Reply m;
  if (auto st = detail::parseBytes(m, bytes, "Reply"); !st) return st.error();
  if (m.protocol_version() != kProtocolVersion)
    return core::makeError("Reply: protocol version " + std::to_string(m.protocol_version()) +
                           " is not supported (this build speaks " +
                           std::to_string(kProtocolVersion) + ")");
  Reply r;
  r.id = m.id();
  const int code = m.code();
  r.code = code >= 0 && code <= 9 ? static_cast<ErrorCode>(code) : ErrorCode::Unknown;
  r.message = m.message();
  r.system_version = m.system_version();
  if (m.has_config()) {
    r.config = configFromPb(m.config());
  } else if (m.has_pong()) {
    r.pong = Pong{m.pong().echo_send_time(), m.pong().receive_time(), m.pong().send_time()};
  } else if (m.has_heartbeat()) {
    r.heartbeat = fromPb(m.heartbeat());
  }
  return r;
}

}  // namespace heed::net
