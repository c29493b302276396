#pragma once
// RobotServer's insides, shared by its .cpp files (construction and loops, command handling,
// parameters). Not part of the public interface.
#include <atomic>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include "core/fuzzy/fuzzy_system.h"
#include "net/transport/command_server.h"
#include "robot/agents/agent_runner.h"
#include "robot/agents/facilitator.h"
#include "robot/behaviours/align_robot_to_ptu.h"
#include "robot/behaviours/approach_target.h"
#include "robot/behaviours/fixate_point.h"
#include "robot/behaviours/inspect_around.h"
#include "robot/behaviours/pdetector_tracker.h"
#include "robot/server/parameter_registry.h"
#include "robot/server/robot_server.h"
#include "robot/server/safety_gate.h"
#include "robot/skills/face_person.h"
#include "robot/skills/follow_person.h"
#include "robot/skills/interact.h"
#include "robot/skills/look_for_person.h"

namespace heed::robot {

// Hears every Event an agent sends and passes it on to the streams and the observers.
class EventMonitor final : public Agent {
 public:
  using Sink = std::function<void(const AgentMessage&)>;
  explicit EventMonitor(Sink sink)
      : Agent("EventMonitor", {"events"}, 15, 256), sink_(std::move(sink)) {}

 private:
  void handle(const AgentMessage& m) override {
    if (m.type == msg::kEvent) sink_(m);
  }
  void tick(double) override {}
  Sink sink_;
};

struct RobotServer::Impl {
  RobotDevices devices;
  RobotServerOptions options;
  std::unique_ptr<SafetyGate> gate;
  std::optional<core::fuzzy::FuzzySystem> align_system;
  Facilitator facilitator;
  std::unique_ptr<PDetectorTracker> pdetector;
  std::unique_ptr<InspectAround> inspect;
  std::unique_ptr<FixatePoint> fixate;
  std::unique_ptr<AlignRobotToPtu> align;
  std::unique_ptr<ApproachTarget> approach;
  std::unique_ptr<LookForPerson> look;
  std::unique_ptr<FacePerson> face;
  std::unique_ptr<FollowPerson> follow;
  std::unique_ptr<Interact> interact;
  std::unique_ptr<EventMonitor> monitor;
  std::vector<Agent*> agents;  // registration (and stepping) order
  std::vector<Skill*> skills;
  std::vector<Behaviour*> behaviours;
  SteppedRunner stepped;
  std::unique_ptr<ThreadedRunner> threaded;
  std::thread supervisor;
  std::atomic<bool> stopping{false};
  std::unique_ptr<TelemetryStreams> streams;
  std::unique_ptr<net::CommandServer> commands;
  ParameterRegistry params;

  mutable std::mutex mu;  // guards what follows
  std::string active_skill;
  std::function<void(const core::SensorFrame&, const core::PerceptionResult&)> perception_observer;
  std::function<void(const net::EventMessage&)> event_observer;
  std::deque<double> frame_ms;      // recent perception wall times
  std::deque<double> frame_stamps;  // their stamps (rate)
  double last_now = 0;
  std::function<double()> clock;  // the watchdog's time: last step's, or the threaded clock

  core::Status build();
  void addFaceScheduleParameters();
  void buildParameters();
  void onFrame(const core::SensorFrame& f, const core::PerceptionResult& r);
  void onAgentEvent(const AgentMessage& m);
  void emit(const net::EventMessage& e);
  void publishPeriodic(double now);
  net::RobotState state(double now) const;
  Skill* findSkill(const std::string& name) const;

  // Commands (command_handling.cpp).
  net::Reply handle(const net::Command& c);
  net::Reply startSkill(std::uint64_t id, const net::StartSkill& s);
  net::Reply stopSkill(std::uint64_t id, const net::StopSkill& s);
  net::Reply emergencyStop(std::uint64_t id, const net::EmergencyStop& e);
  net::Reply setTerm(std::uint64_t id, const net::SetTerm& t);
  net::Reply setSystem(std::uint64_t id, const net::SetFuzzySystem& s);
  net::Reply editSystem(std::uint64_t id, const std::string& name,
                        const std::function<core::Status(core::fuzzy::FuzzySystem&)>& edit,
                        const std::string& done);
  net::Reply getConfig(std::uint64_t id) const;
  core::fuzzy::FuzzySystem* system(const std::string& name);
  void haltActive(const std::string& reason, double now);
  std::string activeSkillName() const;
};

}  // namespace heed::robot
