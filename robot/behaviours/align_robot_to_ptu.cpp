#include "robot/behaviours/align_robot_to_ptu.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace heed::robot {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

core::Status checkController(const core::fuzzy::Engine& e, const PlatformLimits& lim) {
  if (e.inputIndex("PanError") != 0 || e.outputIndex("TurnRate") != 0 || e.inputCount() != 1 ||
      e.outputCount() != 1)
    return core::makeError(
        "the align controller needs one input PanError and one output "
        "TurnRate");
  // Largest rate it can command: the output at the ends of the input range.
  core::fuzzy::Workspace ws(e);
  double out = 0;
  double peak = 0;
  for (double pan : {-139.0, 139.0}) {
    const double in = pan;
    e.evaluate(std::span<const double>(&in, 1), std::span<double>(&out, 1), ws);
    peak = std::max(peak, std::abs(out));
  }
  if (peak * kDeg > lim.max_omega + 1e-3)
    return core::makeError("the align controller saturates at " + std::to_string(peak) +
                           " deg/s, above the platform's turn-rate limit of " +
                           std::to_string(lim.max_omega / kDeg) + " deg/s");
  return {};
}
}  // namespace

core::Result<std::unique_ptr<AlignRobotToPtu>> AlignRobotToPtu::create(
    RobotPlatform& platform, const Ptu& ptu, core::fuzzy::FuzzySystem& system, double rate_hz) {
  if (auto st = checkController(*system.snapshot(), platform.limits()); !st)
    return core::makeError("Align Robot To PTU: " + st.message());
  return std::unique_ptr<AlignRobotToPtu>(new AlignRobotToPtu(platform, ptu, system, rate_hz));
}

AlignRobotToPtu::AlignRobotToPtu(RobotPlatform& platform, const Ptu& ptu,
                                 core::fuzzy::FuzzySystem& system, double rate_hz)
    : Behaviour("AlignRobotToPtu", {"behaviour.align_robot_to_ptu"}, rate_hz),
      platform_(platform),
      ptu_(ptu),
      system_(system) {}

double AlignRobotToPtu::turnRate(double pan_error) const {
  auto engine = system_.snapshot();
  thread_local core::fuzzy::Workspace ws;
  ws.prepare(*engine);
  const double in = pan_error / kDeg;
  double out = 0;
  engine->evaluate(std::span<const double>(&in, 1), std::span<double>(&out, 1), ws);
  return out * kDeg;
}

bool AlignRobotToPtu::onActivate(const AgentMessage&, double) { return true; }

void AlignRobotToPtu::onDeactivate() { (void)platform_.setVelocity(0, 0); }

void AlignRobotToPtu::onTick(double) {
  auto s = ptu_.state();
  if (!s) return fail(s.message());
  const double w = std::clamp(turnRate(s->angles.pan), -platform_.limits().max_omega,
                              platform_.limits().max_omega);
  (void)platform_.setVelocity(0, w);  // refused only while the E-stop holds the platform
}

}  // namespace heed::robot
