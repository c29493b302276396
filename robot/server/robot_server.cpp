#include "robot/server/robot_server.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "robot/server/robot_server_impl.h"

namespace heed::robot {

core::Status RobotServerOptions::validate() const {
  if (!(control_rate > 0 && control_rate <= 200))
    return core::makeError("control_rate must be in (0, 200] Hz");
  if (!(watchdog_timeout >= 0.05 && watchdog_timeout <= 10))
    return core::makeError("watchdog_timeout must be in [0.05, 10] s");
  if (align_fll.empty())
    return core::makeError("align_fll: the Align Robot To PTU rule base is not set");
  for (double r :
       {rates.perception, rates.maps, rates.image, rates.faces, rates.state, rates.stats})
    if (!(r >= 0 && r <= 100)) return core::makeError("stream rates must be in [0, 100] Hz");
  return perception.validate();
}

RobotServer::RobotServer() : impl_(std::make_unique<Impl>()) {}

RobotServer::~RobotServer() {
  stop();
  impl_->commands.reset();  // no command may run while the agents go away
  if (impl_->streams) (void)impl_->streams->stopRecording();
}

core::Result<std::unique_ptr<RobotServer>> RobotServer::create(RobotDevices devices,
                                                               RobotServerOptions options) {
  if (!devices.platform || !devices.ptu || !devices.camera)
    return core::makeError("robot server: a platform, a PTU and a camera are needed");
  options.perception.mount = devices.mount;
  if (auto st = options.validate(); !st) return core::makeError("robot server: " + st.message());
  std::unique_ptr<RobotServer> s(new RobotServer());
  s->impl_->devices = std::move(devices);
  s->impl_->options = std::move(options);
  if (auto st = s->impl_->build(); !st) return st.error();
  return s;
}

core::Status RobotServer::Impl::build() {
  gate = std::make_unique<SafetyGate>(*devices.platform, *devices.ptu, options.watchdog_timeout);
  auto align_sys = core::fuzzy::FuzzySystem::fromFile(options.align_fll);
  if (!align_sys) return core::makeError("Align Robot To PTU rule base: " + align_sys.message());
  align_system.emplace(std::move(*align_sys));
  auto pipeline = core::PerceptionPipeline::create(options.perception);
  if (!pipeline) return core::makeError("perception: " + pipeline.message());
  pdetector =
      std::make_unique<PDetectorTracker>(devices.camera, std::move(*pipeline), devices.camera_rate);
  pdetector->setObserver(
      [this](const core::SensorFrame& f, const core::PerceptionResult& r) { onFrame(f, r); });
  const double rate = options.control_rate;
  FixateGeometry geo;
  geo.mount = devices.mount;
  if (devices.intrinsics.fy > 0)
    geo.half_vfov = std::atan(0.5 * devices.intrinsics.height / devices.intrinsics.fy);
  auto al = AlignRobotToPtu::create(gate->platform(), gate->ptu(), *align_system, rate);
  if (!al) return al.error();
  align = std::move(*al);
  inspect = std::make_unique<InspectAround>(gate->ptu(), rate);
  fixate = std::make_unique<FixatePoint>(gate->ptu(), gate->platform(), geo, rate);
  approach = std::make_unique<ApproachTarget>(gate->platform(), rate);
  look = std::make_unique<LookForPerson>(rate);
  face = std::make_unique<FacePerson>(rate);
  follow = std::make_unique<FollowPerson>(rate);
  interact = std::make_unique<Interact>(rate);
  monitor = std::make_unique<EventMonitor>([this](const AgentMessage& m) { onAgentEvent(m); });
  // Stepping order: perception first, then whoever reads it, then what drives the hardware,
  // so that a frame's decisions reach the PTU and the wheels within the same step.
  agents = {pdetector.get(), monitor.get(), look.get(),   face.get(),  follow.get(),
            interact.get(),  inspect.get(), fixate.get(), align.get(), approach.get()};
  skills = {look.get(), face.get(), follow.get(), interact.get()};
  behaviours = {inspect.get(), fixate.get(), align.get(), approach.get()};
  for (Agent* a : agents) {
    if (auto st = facilitator.registerAgent(*a); !st) return st;
    stepped.add(*a);
  }
  std::unique_ptr<net::TelemetryPublisher> publisher;
  if (options.network) {
    net::TelemetryPublisherOptions po;
    po.endpoint = options.telemetry_endpoint;
    po.security = options.security;
    auto p = net::TelemetryPublisher::create(po);
    if (!p) return core::makeError("telemetry: " + p.message());
    publisher = std::move(*p);
  }
  streams = std::make_unique<TelemetryStreams>(std::move(publisher));
  streams->setRates(options.rates);
  if (options.network) {
    net::CommandServerOptions co;
    co.endpoint = options.command_endpoint;
    co.security = options.security;
    auto c = net::CommandServer::create(
        co, [this](const net::Command& cmd) { return handle(cmd); }, streams->publisher());
    if (!c) return core::makeError("commands: " + c.message());
    commands = std::move(*c);
  }
  if (!options.record_path.empty())
    if (auto st = streams->startRecording(options.record_path, devices.run_metadata); !st)
      return st;
  buildParameters();
  return {};
}

void RobotServer::Impl::onFrame(const core::SensorFrame& f, const core::PerceptionResult& r) {
  gate->report("perception", clock ? clock() : r.stamp);
  std::function<void(const core::SensorFrame&, const core::PerceptionResult&)> obs;
  {
    std::lock_guard lk(mu);
    frame_ms.push_back(r.timings.total);
    frame_stamps.push_back(r.stamp);
    while (frame_ms.size() > 60) {
      frame_ms.pop_front();
      frame_stamps.pop_front();
    }
    obs = perception_observer;
  }
  if (obs) obs(f, r);
  streams->frame(f, r);
  for (const auto& e : r.events) {
    if (e.type == core::TrackEventType::PersonTracked) continue;
    net::EventMessage m;
    m.stamp = e.stamp;
    m.source = "tracker";
    m.type = core::toString(e.type);
    m.track_id = e.track_id;
    m.text = m.type + " " + std::to_string(e.track_id);
    emit(m);
  }
}

void RobotServer::Impl::emit(const net::EventMessage& e) {
  std::function<void(const net::EventMessage&)> obs;
  {
    std::lock_guard lk(mu);
    obs = event_observer;
  }
  streams->event(e);
  if (obs) obs(e);
}

void RobotServer::Impl::onAgentEvent(const AgentMessage& m) {
  net::EventMessage e;
  e.stamp = m.stamp;
  e.source = m.sender;
  e.type = m.text("type");
  e.text = m.text("text");
  e.track_id = static_cast<int>(m.number("track_id", -1));
  for (const auto& [k, v] : m.texts) e.data[k] = v;
  {
    std::lock_guard lk(mu);
    const bool ended = e.type == "SkillSucceeded" || e.type == "SkillFailed" ||
                       e.type == "SkillStopped" || e.type == "SkillPreempted";
    if (ended && m.sender == active_skill) active_skill.clear();
  }
  emit(e);
}

net::RobotState RobotServer::Impl::state(double now) const {
  net::RobotState s;
  s.stamp = now;
  if (auto o = devices.platform->odometry(); o.ok()) {
    s.pose = o->pose;
    s.linear_velocity = o->v;
    s.angular_velocity = o->omega;
  }
  if (auto sc = devices.platform->sonars(); sc.ok()) s.sonar = sc->ranges;
  if (auto p = devices.ptu->state(); p.ok()) s.ptu = p->angles;
  s.ptu_limits = devices.ptu->limits();
  {
    std::lock_guard lk(mu);
    s.active_skill = active_skill;
  }
  for (const Skill* k : skills) s.behaviours.push_back({k->name(), k->statusText()});
  for (const Behaviour* b : behaviours) s.behaviours.push_back({b->name(), b->state()});
  s.emergency_stop = gate->engaged();
  return s;
}

void RobotServer::Impl::publishPeriodic(double now) {
  gate->report("control", now);
  const std::string stalled = gate->check(now);
  (void)stalled;
  streams->state(state(now));
  double rate = 0, p50 = 0, p95 = 0;
  {
    std::lock_guard lk(mu);
    last_now = now;
    if (frame_stamps.size() >= 2 && frame_stamps.back() > frame_stamps.front())
      rate = (frame_stamps.size() - 1) / (frame_stamps.back() - frame_stamps.front());
    std::vector<double> v(frame_ms.begin(), frame_ms.end());
    if (!v.empty()) {
      std::sort(v.begin(), v.end());
      p50 = v[v.size() / 2];
      p95 = v[std::min(v.size() - 1, static_cast<size_t>(std::ceil(0.95 * v.size())) - 1)];
    }
  }
  streams->stats(now, rate, p50, p95);
  if (auto failure = streams->newRecordingFailure()) {  // told once per recording
    net::EventMessage e;
    e.stamp = now;
    e.source = "server";
    e.type = "RecordingFailed";
    e.text = *failure;
    emit(e);
    streams->log(now, net::LogLevel::Error, *failure);
  }
}

Skill* RobotServer::Impl::findSkill(const std::string& name) const {
  auto norm = [](const std::string& s) {
    std::string out;
    for (char c : s)
      if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(c));
    return out;
  };
  for (Skill* k : skills)
    if (norm(k->name()) == norm(name)) return k;
  return nullptr;
}

void RobotServer::step(double now) {
  impl_->stepped.step(now);
  impl_->publishPeriodic(now);
}

void RobotServer::start(std::function<double()> clock) {
  if (impl_->threaded) return;
  impl_->threaded = std::make_unique<ThreadedRunner>(clock);
  impl_->clock = clock;
  for (Agent* a : impl_->agents) impl_->threaded->add(*a);
  impl_->threaded->start();
  impl_->stopping = false;
  impl_->supervisor = std::thread([this, clock] {
    while (!impl_->stopping) {
      impl_->publishPeriodic(clock());
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
}

void RobotServer::stop() {
  impl_->stopping = true;
  if (impl_->supervisor.joinable()) impl_->supervisor.join();
  if (impl_->threaded) impl_->threaded->stop();
  impl_->threaded.reset();
  impl_->clock = nullptr;
}

net::Reply RobotServer::handle(const net::Command& c) { return impl_->handle(c); }

void RobotServer::onPerception(
    std::function<void(const core::SensorFrame&, const core::PerceptionResult&)> f) {
  std::lock_guard lk(impl_->mu);
  impl_->perception_observer = std::move(f);
}

void RobotServer::onEvent(std::function<void(const net::EventMessage&)> f) {
  std::lock_guard lk(impl_->mu);
  impl_->event_observer = std::move(f);
}

std::string RobotServer::telemetryEndpoint() const { return impl_->streams->endpoint(); }
std::string RobotServer::commandEndpoint() const {
  return impl_->commands ? impl_->commands->endpoint() : std::string();
}
const RobotDevices& RobotServer::devices() const { return impl_->devices; }
Skill* RobotServer::skill(const std::string& name) { return impl_->findSkill(name); }
std::string RobotServer::activeSkill() const {
  std::lock_guard lk(impl_->mu);
  return impl_->active_skill;
}
net::RobotState RobotServer::robotState(double now) const { return impl_->state(now); }
SafetyGate& RobotServer::safety() { return *impl_->gate; }
Facilitator& RobotServer::facilitator() { return impl_->facilitator; }
ParameterRegistry& RobotServer::parameters() { return impl_->params; }
TelemetryStreams& RobotServer::streams() { return *impl_->streams; }

std::vector<std::string> RobotServer::degraded() const {
  std::vector<std::string> out;
  if (const std::string e = impl_->pdetector->lastError(); !e.empty())
    out.push_back("perception: " + e);
  if (const std::string r = impl_->gate->reason(); !r.empty()) out.push_back(r);
  for (const Agent* a : impl_->agents)
    if (const auto c = a->counters(); c.errors > 0)
      out.push_back(a->name() + ": " + std::to_string(c.errors) + " errors, last: " + c.last_error);
  if (impl_->devices.read_only) out.push_back("replay: the platform and the PTU do not move");
  if (const std::string r = impl_->streams->recordingError(); !r.empty()) out.push_back(r);
  return out;
}

}  // namespace heed::robot
