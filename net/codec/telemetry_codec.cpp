#include "net/codec/telemetry_codec.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/wire_format_lite.h>

#include "heed/v1/telemetry.pb.h"
#include "net/detail/pb_common.h"

namespace heed::net {

using detail::fromPb;
using detail::toPb;

namespace {
// Any heed.v1 telemetry message parsed as "just field 1": the rest is skipped.
class HeaderOnly {
 public:
  bool ParseFromArray(const void* data, int size) {
    // Walk top-level fields and parse field 1 (a Header) wherever it occurs (merging).
    google::protobuf::io::CodedInputStream in(static_cast<const uint8_t*>(data), size);
    while (true) {
      const uint32_t tag = in.ReadTag();
      if (tag == 0) return in.ConsumedEntireMessage();
      if (tag == ((1u << 3) | 2u)) {
        uint32_t len = 0;
        if (!in.ReadVarint32(&len) || len > static_cast<uint32_t>(size)) return false;
        auto limit = in.PushLimit(static_cast<int>(len));
        heed::v1::Header part;
        if (!part.MergeFromCodedStream(&in) || !in.ConsumedEntireMessage()) return false;
        in.PopLimit(limit);
        header_.MergeFrom(part);
      } else if (!google::protobuf::internal::WireFormatLite::SkipField(&in, tag)) {
        return false;
      }
    }
  }
  bool has_header() const { return true; }
  const heed::v1::Header& header() const { return header_; }

 private:
  heed::v1::Header header_;
};
}  // namespace

core::Result<MessageInfo> peekHeader(std::string_view bytes) {
  HeaderOnly h;
  // Any version: the header is how a client learns that the publisher speaks another one
  // (the body decoders refuse it).
  if (auto st = detail::parseBytes(h, bytes, "telemetry header"); !st) return st.error();
  return detail::toInfo(h.header());
}

std::string encodeRobotState(const RobotState& s) {
  heed::v1::RobotState m;
  detail::fillHeader(m.mutable_header(), s.stamp, -1, "odom");
  toPb(s.pose, m.mutable_pose());
  m.set_linear_velocity(s.linear_velocity);
  m.set_angular_velocity(s.angular_velocity);
  m.mutable_sonar()->Add(s.sonar.begin(), s.sonar.end());
  toPb(s.ptu, m.mutable_ptu());
  auto* l = m.mutable_ptu_limits();
  l->set_pan_min(s.ptu_limits.pan_min);
  l->set_pan_max(s.ptu_limits.pan_max);
  l->set_tilt_min(s.ptu_limits.tilt_min);
  l->set_tilt_max(s.ptu_limits.tilt_max);
  m.set_active_skill(s.active_skill);
  for (const auto& b : s.behaviours) {
    auto* p = m.add_behaviours();
    p->set_name(b.name);
    p->set_state(b.state);
  }
  m.set_emergency_stop(s.emergency_stop);
  return m.SerializeAsString();
}

core::Result<RobotState> decodeRobotState(std::string_view bytes) {
  heed::v1::RobotState m;
  if (auto st = detail::parse(m, bytes, "RobotState"); !st) return st.error();
  RobotState s;
  s.stamp = m.header().stamp();
  s.pose = fromPb(m.pose());
  s.linear_velocity = m.linear_velocity();
  s.angular_velocity = m.angular_velocity();
  s.sonar.assign(m.sonar().begin(), m.sonar().end());
  s.ptu = fromPb(m.ptu());
  if (m.has_ptu_limits()) {
    const auto& l = m.ptu_limits();
    s.ptu_limits = {l.pan_min(), l.pan_max(), l.tilt_min(), l.tilt_max()};
  }
  s.active_skill = m.active_skill();
  for (const auto& b : m.behaviours()) s.behaviours.push_back({b.name(), b.state()});
  s.emergency_stop = m.emergency_stop();
  return s;
}

std::string encodeEvent(const EventMessage& e) {
  heed::v1::Event m;
  detail::fillHeader(m.mutable_header(), e.stamp, -1, nullptr);
  m.set_source(e.source);
  m.set_type(e.type);
  m.set_text(e.text);
  m.set_track_id(e.track_id);
  for (const auto& [k, v] : e.data) (*m.mutable_data())[k] = v;
  return m.SerializeAsString();
}

core::Result<EventMessage> decodeEvent(std::string_view bytes) {
  heed::v1::Event m;
  if (auto st = detail::parse(m, bytes, "Event"); !st) return st.error();
  EventMessage e;
  e.stamp = m.header().stamp();
  e.source = m.source();
  e.type = m.type();
  e.text = m.text();
  e.track_id = m.track_id();
  for (const auto& [k, v] : m.data()) e.data[k] = v;
  return e;
}

std::string encodeLog(const LogMessage& l) {
  heed::v1::Log m;
  detail::fillHeader(m.mutable_header(), l.stamp, -1, nullptr);
  m.set_level(static_cast<heed::v1::Log::Level>(static_cast<int>(l.level)));
  m.set_message(l.message);
  m.set_name(l.name);
  m.set_file(l.file);
  m.set_line(l.line);
  return m.SerializeAsString();
}

core::Result<LogMessage> decodeLog(std::string_view bytes) {
  heed::v1::Log m;
  if (auto st = detail::parse(m, bytes, "Log"); !st) return st.error();
  if (m.level() < 0 || m.level() > 5) return core::makeError("Log: unknown level");
  LogMessage l;
  l.stamp = m.header().stamp();
  l.level = static_cast<LogLevel>(m.level());
  l.message = m.message();
  l.name = m.name();
  l.file = m.file();
  l.line = m.line();
  return l;
}

std::string encodeHeartbeat(const Heartbeat& h, double stamp) {
  heed::v1::Heartbeat m;
  detail::fillHeader(m.mutable_header(), stamp, -1, nullptr);
  m.set_sender(h.sender);
  m.set_send_time(h.send_time);
  m.set_echo_send_time(h.echo_send_time);
  m.set_echo_receive_time(h.echo_receive_time);
  return m.SerializeAsString();
}

core::Result<Heartbeat> decodeHeartbeat(std::string_view bytes) {
  heed::v1::Heartbeat m;
  if (auto st = detail::parse(m, bytes, "Heartbeat"); !st) return st.error();
  return Heartbeat{m.sender(), m.send_time(), m.echo_send_time(), m.echo_receive_time()};
}

std::string encodeStats(const Stats& s) {
  heed::v1::Stats m;
  detail::fillHeader(m.mutable_header(), s.stamp, -1, nullptr);
  for (const auto& x : s.streams) {
    auto* p = m.add_streams();
    p->set_topic(x.topic);
    p->set_rate(x.rate);
    p->set_bandwidth(x.bandwidth);
    p->set_sent(x.sent);
    p->set_dropped(x.dropped);
    p->set_sequence_gaps(x.sequence_gaps);
    p->set_latency_p50(x.latency_p50);
    p->set_latency_p95(x.latency_p95);
  }
  m.set_perception_rate(s.perception_rate);
  m.set_perception_p50(s.perception_p50);
  m.set_perception_p95(s.perception_p95);
  m.set_recorder_dropped(s.recorder_dropped);
  m.set_malformed(s.malformed);
  return m.SerializeAsString();
}

core::Result<Stats> decodeStats(std::string_view bytes) {
  heed::v1::Stats m;
  if (auto st = detail::parse(m, bytes, "Stats"); !st) return st.error();
  Stats s;
  s.stamp = m.header().stamp();
  for (const auto& p : m.streams())
    s.streams.push_back({p.topic(), p.rate(), p.bandwidth(), p.sent(), p.dropped(),
                         p.sequence_gaps(), p.latency_p50(), p.latency_p95()});
  s.perception_rate = m.perception_rate();
  s.perception_p50 = m.perception_p50();
  s.perception_p95 = m.perception_p95();
  s.recorder_dropped = m.recorder_dropped();
  s.malformed = m.malformed();
  return s;
}

std::string encodeCommandNotice(const CommandNotice& n) {
  heed::v1::CommandNotice m;
  detail::fillHeader(m.mutable_header(), n.stamp, -1, nullptr);
  m.set_client(n.client);
  m.set_command_id(n.command_id);
  m.set_command(n.command);
  m.set_code(n.code);
  m.set_message(n.message);
  return m.SerializeAsString();
}

core::Result<CommandNotice> decodeCommandNotice(std::string_view bytes) {
  heed::v1::CommandNotice m;
  if (auto st = detail::parse(m, bytes, "CommandNotice"); !st) return st.error();
  return CommandNotice{m.header().stamp(), m.client(), m.command_id(),
                       m.command(),        m.code(),   m.message()};
}

}  // namespace heed::net
