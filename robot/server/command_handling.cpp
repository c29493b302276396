// RobotServer's command handling: every command a console may send, each refused with a
// reason a user can act on. Runs on the command server's thread; agents are reached only by
// messages, fuzzy systems through their thread-safe edit API.
#include <cmath>
#include <variant>

#include "robot/server/robot_server_impl.h"

namespace heed::robot {

namespace {
template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;

net::Reply ok(std::uint64_t id, std::string text) {
  net::Reply r = net::Reply::success(id);
  r.message = std::move(text);
  return r;
}
}  // namespace

net::Reply RobotServer::Impl::handle(const net::Command& c) {
  const std::uint64_t id = c.id;
  return std::visit(
      Overload{
          [&](const net::StartSkill& s) { return startSkill(id, s); },
          [&](const net::StopSkill& s) { return stopSkill(id, s); },
          [&](const net::EmergencyStop& e) { return emergencyStop(id, e); },
          [&](const net::SetFuzzySystem& s) { return setSystem(id, s); },
          [&](const net::SetTerm& t) { return setTerm(id, t); },
          [&](const net::SetParameter& p) {
            if (auto st = params.set(p.key, p.value); !st)
              return net::Reply::failure(id, net::ErrorCode::InvalidArgument, st.message());
            return ok(id, p.key + " = " + p.value);
          },
          [&](const net::GetConfig&) { return getConfig(id); },
          [&](const net::StartRecording& r) {
            if (auto st = streams->startRecording(r.path, devices.run_metadata); !st)
              return net::Reply::failure(id, net::ErrorCode::InvalidArgument, st.message());
            return ok(id, "recording to " + r.path);
          },
          [&](const net::StopRecording&) {
            const std::string path = streams->recordingPath();
            if (path.empty())
              return net::Reply::failure(id, net::ErrorCode::NotFound, "not recording");
            if (auto st = streams->stopRecording(); !st)
              return net::Reply::failure(id, net::ErrorCode::Internal, st.message());
            return ok(id, "recording closed: " + path);
          },
          [&](const net::Ping&) { return net::Reply::success(id); },
          [&](const net::Heartbeat&) { return net::Reply::success(id); },
      },
      c.body);
}

void RobotServer::Impl::haltActive(const std::string& reason, double now) {
  std::string name;
  {
    std::lock_guard lk(mu);
    name = active_skill;
    active_skill.clear();
  }
  if (Skill* k = name.empty() ? nullptr : findSkill(name)) {
    AgentMessage stop;
    stop.type = "Stop";
    stop.sender = "server";
    stop.stamp = now;
    stop.texts = {{"force", "1"}, {"reason", reason}};
    k->post(stop);
  }
}

net::Reply RobotServer::Impl::startSkill(std::uint64_t id, const net::StartSkill& s) {
  if (gate->engaged())
    return net::Reply::failure(
        id, net::ErrorCode::Busy,
        "emergency stop engaged (" + gate->reason() + "): release it before starting a skill");
  Skill* k = findSkill(s.name);
  if (!k) {
    std::string names;
    for (const Skill* q : skills) names += (names.empty() ? "" : ", ") + q->name();
    return net::Reply::failure(id, net::ErrorCode::NotFound,
                               "no skill '" + s.name + "' (skills: " + names + ")");
  }
  auto args = k->validate(s.parameters);
  if (!args) return net::Reply::failure(id, net::ErrorCode::InvalidArgument, args.message());
  double now;
  {
    std::lock_guard lk(mu);
    now = last_now;
  }
  if (activeSkillName() != k->name()) haltActive("preempted", now);
  AgentMessage start;
  start.type = "Start";
  start.sender = "server";
  start.stamp = now;
  start.texts = s.parameters;
  if (!k->post(start))
    return net::Reply::failure(id, net::ErrorCode::Busy,
                               k->name() + " is not taking messages (inbox full)");
  {
    std::lock_guard lk(mu);
    active_skill = k->name();
  }
  return ok(id, k->name() + " started");
}

std::string RobotServer::Impl::activeSkillName() const {
  std::lock_guard lk(mu);
  return active_skill;
}

net::Reply RobotServer::Impl::stopSkill(std::uint64_t id, const net::StopSkill& s) {
  const std::string active = activeSkillName();
  if (!s.name.empty()) {
    Skill* k = findSkill(s.name);
    if (!k) return net::Reply::failure(id, net::ErrorCode::NotFound, "no skill '" + s.name + "'");
    if (k->name() != active)
      return net::Reply::failure(
          id, net::ErrorCode::NotFound,
          k->name() + " is not running" + (active.empty() ? "" : " (" + active + " is)"));
  }
  if (active.empty())
    return net::Reply::failure(id, net::ErrorCode::NotFound, "no skill is running");
  double now;
  {
    std::lock_guard lk(mu);
    now = last_now;
  }
  haltActive("stopped by " + std::string("the operator"), now);
  return ok(id, active + " stopped");
}

net::Reply RobotServer::Impl::emergencyStop(std::uint64_t id, const net::EmergencyStop& e) {
  double now;
  {
    std::lock_guard lk(mu);
    now = last_now;
  }
  net::EventMessage ev;
  ev.stamp = now;
  ev.source = "safety";
  if (e.engage) {
    const core::Status st = gate->engage("emergency stop by command");
    haltActive("emergency stop", now);
    ev.type = "EmergencyStopEngaged";
    ev.text = "emergency stop engaged" + (st.ok() ? std::string() : ": " + st.message());
    emit(ev);
    if (!st) return net::Reply::failure(id, net::ErrorCode::Internal, st.message());
    return ok(id,
              "emergency stop engaged: platform braking, PTU held, skills refused until released");
  }
  if (!gate->engaged()) return ok(id, "emergency stop was not engaged");
  gate->release();
  ev.type = "EmergencyStopReleased";
  ev.text = "emergency stop released";
  emit(ev);
  return ok(id, "emergency stop released");
}

core::fuzzy::FuzzySystem* RobotServer::Impl::system(const std::string& name) {
  if (name == "interest") {
    core::InterestEstimator* ie = pdetector->interest();
    return ie ? &ie->system() : nullptr;
  }
  if (name == "align" || name == "align_robot_to_ptu") return &*align_system;
  return nullptr;
}

net::Reply RobotServer::Impl::editSystem(
    std::uint64_t id, const std::string& name,
    const std::function<core::Status(core::fuzzy::FuzzySystem&)>& edit, const std::string& done) {
  core::fuzzy::FuzzySystem* sys = system(name);
  if (!sys)
    return net::Reply::failure(id, net::ErrorCode::NotFound,
                               "no fuzzy system '" + name + "' (systems: interest, align)");
  if (auto st = edit(*sys); !st)
    return net::Reply::failure(id, net::ErrorCode::InvalidArgument,
                               name + ": " + st.message() + " — the system is unchanged");
  net::Reply r = ok(id, name + " " + done + "; version " + std::to_string(sys->version()));
  r.system_version = sys->version();
  return r;
}

net::Reply RobotServer::Impl::setTerm(std::uint64_t id, const net::SetTerm& t) {
  return editSystem(
      id, t.system,
      [&](core::fuzzy::FuzzySystem& s) {
        if (!t.formula.empty()) {
          if (!t.parameters.empty()) {
            return core::Status(core::makeError("a Function term takes a formula, not parameters"));
          }
          return s.setFunction(t.variable, t.term, t.formula);
        }
        return s.setTerm(t.variable, t.term, t.parameters);
      },
      t.variable + "." + t.term + " set");
}

net::Reply RobotServer::Impl::setSystem(std::uint64_t id, const net::SetFuzzySystem& s) {
  return editSystem(
      id, s.system, [&](core::fuzzy::FuzzySystem& sys) { return sys.loadFll(s.fll); }, "replaced");
}

net::Reply RobotServer::Impl::getConfig(std::uint64_t id) const {
  net::Reply r = net::Reply::success(id);
  net::Config c;
  auto* self = const_cast<Impl*>(this);
  for (const char* name : {"interest", "align"})
    if (core::fuzzy::FuzzySystem* sys = self->system(name))
      c.systems.push_back({name, sys->exportFll(), sys->version()});
  c.parameters = params.values();
  c.parameter_info = params.describe();
  c.camera = devices.intrinsics;
  for (const auto& p : devices.platform->sonarPoses())
    c.sonar_poses.push_back({p.x, p.y, p.z, p.angle});
  for (const Skill* k : skills) {
    net::SkillInfo info{k->name(), {}};
    for (const auto& p : k->parameters())
      info.parameters.push_back(
          {p.name, "double", p.min, p.max, p.unit, p.help, std::to_string(p.value)});
    c.skills.push_back(std::move(info));
  }
  c.robot = devices.description;
  r.config = std::move(c);
  return r;
}

}  // namespace heed::robot
